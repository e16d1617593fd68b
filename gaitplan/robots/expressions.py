"""Arithmetic expressions of named CPG parameters, parsed with `ast` and never `eval`-ed.

A robot file writes amplitudes, offsets, frequencies and phase biases as expressions such as
``A_hip * (1 + steer)`` or ``-ankle_offset``. Allowed: numbers, parameter names, ``pi``,
``+ - * / **``, unary ``+ -`` and the functions ``sin cos abs sqrt min max``. Anything else
(attributes, subscripts, comparisons, other names or calls) is refused when the file is read.
Evaluation is vectorised: each name maps to a ``(B,)`` array and the result is ``(B,)``.
"""

from __future__ import annotations

import ast
import math
import operator
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass

import numpy as np

__all__ = ["Expression", "parse_expression"]

MAX_EXPRESSION_CHARS = 500

_BINARY: dict[type, Callable] = {
    ast.Add: operator.add,
    ast.Sub: operator.sub,
    ast.Mult: operator.mul,
    ast.Div: operator.truediv,
    ast.Pow: operator.pow,
}
_UNARY: dict[type, Callable] = {ast.UAdd: operator.pos, ast.USub: operator.neg}
_FUNCTIONS: dict[str, Callable] = {
    "sin": np.sin,
    "cos": np.cos,
    "abs": np.abs,
    "sqrt": np.sqrt,
    "min": np.minimum,
    "max": np.maximum,
}
_CONSTANTS = {"pi": math.pi}


@dataclass(frozen=True)
class Expression:
    """A parsed expression: its text (what the model hash sees) and its syntax tree."""

    text: str
    tree: ast.expr

    def evaluate(self, values: Mapping[str, np.ndarray], batch: int) -> np.ndarray:
        """The expression at each batch row ``(batch,)``; `values` maps names to ``(batch,)``."""
        with np.errstate(all="ignore"):
            result = _evaluate(self.tree, values)
        return np.broadcast_to(np.asarray(result, dtype=float), (batch,)).copy()

    def check_finite(self, values: Mapping[str, np.ndarray]) -> None:
        """ValueError unless the expression is finite at every row of `values` (names to
        ``(B,)`` arrays: a robot file checks its parameters' lows, defaults and highs)."""
        batch = len(next(iter(values.values()))) if values else 1
        result = self.evaluate(values, batch)
        if not np.all(np.isfinite(result)):
            raise ValueError(
                f"{self.text!r} is not a finite number at the parameters' bounds and defaults "
                f"(got {result[~np.isfinite(result)][0]})"
            )

    def __repr__(self) -> str:  # the hash and error messages show the text, not the tree
        return repr(self.text)


def parse_expression(text: object, names: Sequence[str]) -> Expression:
    """`text` (a number or a string) as an Expression of `names`; ValueError saying what is wrong."""
    if isinstance(text, bool):
        raise ValueError(f"must be a number or an expression, got {text!r}")
    if isinstance(text, int | float):
        text = repr(float(text))
    if not isinstance(text, str) or not text.strip():
        raise ValueError(f"must be a number or an expression, got {text!r}")
    if len(text) > MAX_EXPRESSION_CHARS:
        raise ValueError(f"expression is longer than {MAX_EXPRESSION_CHARS} characters")
    try:
        tree = ast.parse(text.strip(), mode="eval").body
    except SyntaxError:
        raise ValueError(f"is not an arithmetic expression: {text!r}") from None
    _check(tree, set(names), text)
    return Expression(text.strip(), tree)


def _check(node: ast.AST, names: set[str], text: str) -> None:
    if isinstance(node, ast.Constant):
        if isinstance(node.value, bool) or not isinstance(node.value, int | float):
            raise ValueError(f"{text!r}: only numbers may appear as constants")
        try:
            finite = math.isfinite(float(node.value))
        except OverflowError:  # an integer of hundreds of digits
            finite = False
        if not finite:
            raise ValueError(f"{text!r}: a constant must be a finite float (at most 1.8e308)")
        return
    if isinstance(node, ast.Name):
        if node.id not in names and node.id not in _CONSTANTS:
            known = ", ".join(sorted(names | set(_CONSTANTS)))
            raise ValueError(f"{text!r}: unknown name {node.id!r}; expected one of {known}")
        return
    if isinstance(node, ast.BinOp) and type(node.op) in _BINARY:
        _check(node.left, names, text)
        _check(node.right, names, text)
        return
    if isinstance(node, ast.UnaryOp) and type(node.op) in _UNARY:
        _check(node.operand, names, text)
        return
    if (
        isinstance(node, ast.Call)
        and isinstance(node.func, ast.Name)
        and node.func.id in _FUNCTIONS
        and not node.keywords
    ):
        arity = 2 if node.func.id in ("min", "max") else 1
        if len(node.args) != arity:
            raise ValueError(f"{text!r}: {node.func.id} takes {arity} argument(s)")
        for arg in node.args:
            _check(arg, names, text)
        return
    raise ValueError(
        f"{text!r}: only numbers, parameter names, pi, + - * / **, and "
        f"{', '.join(_FUNCTIONS)} are allowed"
    )


def _evaluate(node: ast.expr, values: Mapping[str, np.ndarray]):
    if isinstance(node, ast.Constant):
        return np.float64(node.value)  # numpy floats overflow to inf where Python's raise
    if isinstance(node, ast.Name):
        return values[node.id] if node.id in values else np.float64(_CONSTANTS[node.id])
    if isinstance(node, ast.BinOp):
        return _BINARY[type(node.op)](_evaluate(node.left, values), _evaluate(node.right, values))
    if isinstance(node, ast.UnaryOp):
        return _UNARY[type(node.op)](_evaluate(node.operand, values))
    assert isinstance(node, ast.Call) and isinstance(node.func, ast.Name)
    return _FUNCTIONS[node.func.id](*(_evaluate(a, values) for a in node.args))
