"""One validator for every input file: pydantic v2 models, each failure one line with its key path.

A file format is a `FileModel` subclass next to the dataclasses it produces (scenario in
`plan/scenario.py`, library in `library/format.py`). `validate` turns pydantic's first error into
``<source>: goal.radius must be > 0, got -1`` raised as the caller's error class.
"""

from __future__ import annotations

import typing
from typing import TypeVar

from pydantic import BaseModel, ConfigDict, ValidationError

from gaitplan.files import short

__all__ = ["FileModel", "validate"]


class FileModel(BaseModel):
    """Strict schema: no unknown keys, no coercion (``"1"`` is not 1, ``true`` is not 1), finite floats."""

    model_config = ConfigDict(extra="forbid", strict=True, frozen=True, allow_inf_nan=False)


M = TypeVar("M", bound=FileModel)


def validate(model: type[M], raw: object, source: str, error: type[Exception]) -> M:
    """`raw` (parsed YAML/JSON) as `model`, or `error("<source>: <key> <what was expected>")`."""
    try:
        return model.model_validate(raw)
    except ValidationError as exc:
        first = exc.errors(include_url=False)[0]
        raise error(f"{source}: {' '.join(_describe(model, first).split())}") from None


def _key(loc: tuple) -> str:
    text = ""
    for part in loc:
        if not isinstance(part, int):
            part = part if str(part).isprintable() else repr(part)  # a key may hold a newline
        text += f"[{part}]" if isinstance(part, int) else (f".{part}" if text else str(part))
    return text or "the top level"


def _fields_at(model: type[BaseModel], loc: tuple) -> list[str] | None:
    """The keys the model allows at `loc` (for 'expected one of'), or None if not a model there."""
    current: object = model
    for part in loc:
        while typing.get_origin(current) is not None and not (
            isinstance(current, type) and issubclass(current, BaseModel)
        ):
            args = [a for a in typing.get_args(current) if a is not type(None)]
            current = args[0] if args else None
        if isinstance(part, int):
            continue
        if not (isinstance(current, type) and issubclass(current, BaseModel)):
            return None
        field = current.model_fields.get(part)
        if field is None:
            return None
        current = field.annotation
    while typing.get_origin(current) is not None:
        args = [a for a in typing.get_args(current) if a is not type(None)]
        current = args[0] if args else None
    if isinstance(current, type) and issubclass(current, BaseModel):
        return sorted(f.alias or name for name, f in current.model_fields.items())
    return None


_EXPECTED = {
    "float_type": "must be a finite number",
    "float_parsing": "must be a finite number",
    "finite_number": "must be a finite number",
    "int_type": "must be an integer",
    "int_parsing": "must be an integer",
    "int_from_float": "must be an integer",
    "string_type": "must be a string",
    "bool_type": "must be true or false",
    "model_type": "must be a mapping",
    "dict_type": "must be a mapping",
    "model_attributes_type": "must be a mapping",
    "list_type": "must be a list",
    "string_too_short": "must be a non-empty string",
}
_BOUNDS = {
    "greater_than": ">",
    "greater_than_equal": ">=",
    "less_than": "<",
    "less_than_equal": "<=",
}


def _describe(model: type[BaseModel], err: dict) -> str:
    loc, kind, ctx = tuple(err["loc"]), err["type"], err.get("ctx") or {}
    key, got = _key(loc), short(err.get("input"))
    if not loc:  # the whole file: name its type, never quote it (--robot /etc/passwd)
        got = f"a {type(err.get('input')).__name__}"
    if kind == "missing":
        return f"{key} is missing"
    if kind == "extra_forbidden":
        allowed = _fields_at(model, loc[:-1])
        tail = f"; expected one of {allowed}" if allowed else ""
        return f"{key} is not a known key{tail}"
    if kind in _BOUNDS:
        (limit,) = ctx.values()
        shown = f"{limit:g}" if isinstance(limit, float) else limit
        return f"{key} must be {_BOUNDS[kind]} {shown}, got {got}"
    if kind in ("too_short", "too_long"):
        n_min, n_max = ctx.get("min_length"), ctx.get("max_length")
        if n_max is None or n_min == n_max:  # pydantic's too_short names only the minimum
            size = n_min
        elif not n_min:
            size = f"at most {n_max}"
        else:
            size = f"{n_min} to {n_max}"
        return f"{key} must have {size} items, got {ctx.get('actual_length')}"
    if kind == "string_too_long":
        return f"{key} must be at most {ctx.get('max_length')} characters"
    if kind == "literal_error":
        return f"{key} must be {ctx.get('expected')}, got {got}"
    if kind == "value_error":
        message = str(ctx.get("error", err["msg"]))
        return f"{key} {message}" if loc else message
    if kind in _EXPECTED:
        return f"{key} {_EXPECTED[kind]}, got {got}"
    return f"{key}: {err['msg']}, got {got}"
