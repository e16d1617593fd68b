"""Every library-building method by name, collected from the modules that declare them.

A method module declares its `Optimizer` subclasses in ``DECLARED_METHODS``, each with its
`name`, one-line `summary` and own `Options` (the knobs it reads); `METHOD_MODULES` lists the
built-in modules in the order the CLI shows them, and `register_method` adds one from outside
(a plugin, a study's variant, a test). The CLI's choices, its help and the checks of
``--method-options`` come from here; none of the modules imports pyribs before a method of
it is made.
"""

from __future__ import annotations

import importlib
from collections.abc import Mapping

from gaitplan.errors import InputError
from gaitplan.learn.optimizer import MethodOptions, Optimizer
from gaitplan.robots.spec import RobotSpec

__all__ = [
    "METHODS",
    "METHOD_MODULES",
    "check_method",
    "get_method",
    "make_method",
    "method_help",
    "method_options",
    "method_options_help",
    "register_method",
]

METHOD_MODULES = (
    "gaitplan.learn.methods",
    "gaitplan.learn.qd",
    "gaitplan.learn.cma_mae",
    "gaitplan.learn.bop_elites",
    "gaitplan.learn.gp_elites",
)

METHODS: dict[str, type[Optimizer]] = {}
"""Every method by name: its optimiser class ``(spec, options, seed) -> Optimizer``."""


def register_method(method: type[Optimizer]) -> None:
    """Add `method` (an `Optimizer` subclass with a `name`, a `summary` and its `Options`)."""
    if not (isinstance(method, type) and issubclass(method, Optimizer)) or not method.name:
        raise InputError(f"a method must be a named Optimizer subclass, got {method!r}")
    if not issubclass(method.Options, MethodOptions):
        raise InputError(f"method {method.name}: its Options must be a MethodOptions dataclass")
    METHODS[method.name] = method


for _module in METHOD_MODULES:
    for _method in importlib.import_module(_module).DECLARED_METHODS:
        register_method(_method)


def check_method(name: str, parameter: str = "method") -> None:
    """InputError (naming `parameter`) unless `name` is one of `METHODS`."""
    if name not in METHODS:
        raise InputError(
            f"{parameter} {name!r} is unknown; expected one of {', '.join(METHODS)}",
            parameter=parameter,
        )


def get_method(name: str) -> type[Optimizer]:
    check_method(name)
    return METHODS[name]


def method_options(name: str, values: Mapping[str, object] | None) -> MethodOptions:
    """Method `name`'s options from ``{knob: number}`` (None or empty: its defaults), checked
    against what it declares (`MethodOptions.parse`)."""
    return get_method(name).Options.parse(values or {}, name)


def make_method(
    name: str, spec: RobotSpec, options: MethodOptions | None = None, seed: int = 0
) -> Optimizer:
    """A fresh optimiser for method `name` (one of `METHODS`) of a run with `seed`."""
    return get_method(name)(spec, options, seed)


def method_help() -> str:
    """The methods as CLI help text: ``name: summary``, semicolon separated."""
    return "; ".join(f"{m.name}: {m.summary}" for m in METHODS.values())


def method_options_help() -> str:
    """Each method's knobs with their defaults, for the CLI's ``--method-options`` help (the
    methods without knobs are left out)."""
    return "; ".join(
        f"{m.name}: {m.Options.describe()}" for m in METHODS.values() if m.Options.names()
    )
