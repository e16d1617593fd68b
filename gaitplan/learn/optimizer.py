"""The ask/tell interface every library-search method implements, and the base of its knobs.

A method is an `Optimizer` subclass with a `name`, a one-line `summary` and its own `Options`
(a `MethodOptions` dataclass declared in its module, holding only the knobs it reads);
`gaitplan.learn.registry` collects the methods of the modules it lists, and the CLI's choices,
help and ``--method-options`` come from there.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, fields
from typing import ClassVar, Self

import numpy as np

from gaitplan import checks
from gaitplan.errors import InputError
from gaitplan.evaluate.outcome import GaitOutcome
from gaitplan.files import short
from gaitplan.learn.channels import Channels
from gaitplan.learn.space import UnitBox
from gaitplan.robots.spec import RobotSpec

__all__ = ["MethodOptions", "Optimizer"]

MAX_OPTION = 1e9  # a knob's largest value: counts of candidates or points held in memory


@dataclass(frozen=True)
class MethodOptions:
    """The knobs of one method, declared in its module as a frozen dataclass of this base
    (defaults: what the shipped libraries used; a method without knobs uses the base). The
    options are part of a run's identity: stored with it (`as_record`), read back on resume
    (`from_record`), and given by name from the CLI and the API (`parse`)."""

    # knobs stored under another name by earlier versions (one flat bag of every method's)
    stored_as: ClassVar[Mapping[str, str]] = {}

    @classmethod
    def names(cls) -> tuple[str, ...]:
        return tuple(f.name for f in fields(cls))

    def as_record(self) -> dict[str, object]:
        return {name: getattr(self, name) for name in self.names()}

    @classmethod
    def from_record(cls, record: Mapping[str, object]) -> Self:
        """The options stored with a run. Stores made before each method had its own options
        hold every method's knobs in one bag: this method's are taken (by their old name,
        `stored_as`, where it changed), the others never reached it."""
        old = {new: old for old, new in cls.stored_as.items()}
        return cls(
            **{
                name: record[key]
                for name in cls.names()
                for key in (name, old.get(name))
                if key in record
            }
        )

    @classmethod
    def parse(cls, values: Mapping[str, object], method: str) -> Self:
        """Options of method `method` from ``{name: number}`` (the CLI's NAME=VALUE list;
        unset knobs keep their defaults): InputError (parameter ``method_options``) for a
        name the method does not declare or a value that is not a finite number >= 0 (an
        integer for an integer knob)."""
        defaults = cls()
        chosen = {}
        for name, value in values.items():
            if name not in cls.names():
                raise InputError(
                    f"method_options: {name!r} is not an option of method {method}; "
                    f"it has {cls.describe() or 'none'}",
                    parameter="method_options",
                )
            default = getattr(defaults, name)
            try:
                number = checks.finite(value, name, low=0.0, high=MAX_OPTION)
            except InputError as exc:
                raise InputError(f"method_options: {exc}", parameter="method_options") from None
            if isinstance(default, int) and number != int(number):
                raise InputError(
                    f"method_options: {name} must be an integer, got {short(value)}",
                    parameter="method_options",
                )
            chosen[name] = int(number) if isinstance(default, int) else number
        return cls(**chosen)

    def require(self, name: str, holds: bool, expected: str) -> None:
        """For a subclass's ``__post_init__``: InputError unless knob `name` `holds`."""
        if not holds:
            raise InputError(
                f"method_options: {name} must be {expected}, got {getattr(self, name)!r}",
                parameter="method_options",
            )

    @classmethod
    def describe(cls) -> str:
        """The knobs with their defaults: ``n_neighbors=5, kappa=1, ...`` (empty: none)."""
        return ", ".join(f"{k}={v:g}" for k, v in cls().as_record().items())


class Optimizer:
    """Base of the ask/tell optimisers: the unit box and the N + 1 channels every method
    publishes to."""

    name = ""
    summary = ""  # one line for the CLI's help
    Options: ClassVar[type[MethodOptions]] = MethodOptions  # the knobs it reads

    def __init__(self, spec: RobotSpec, options: MethodOptions | None = None, seed: int = 0):
        """`options` are the method's own (`Options`; None: the defaults). `seed` is the
        run's seed: methods with internal random state (pyribs' emitters) seed it from
        this, so their state is a function of (seed, the tells)."""
        if options is not None and type(options) is not self.Options:
            raise InputError(
                f"options of method {self.name} must be {self.Options.__name__}, "
                f"got {type(options).__name__}"
            )
        self.spec = spec
        self.options = self.Options() if options is None else options
        self.seed = seed
        self.box = UnitBox.for_robot(spec)
        self.channels = Channels(spec.n_bins, self.box.dim, spec.n_speed_bins)

    @property
    def n_nodes(self) -> int:
        return self.spec.n_bins

    def ask(self, node: int, rng: np.random.Generator) -> np.ndarray:
        """Parameters ``(n_params,)`` node `node` wants evaluated next."""
        return self.box.from_unit(self._ask_unit(node, rng))

    def tell(self, params: np.ndarray, outcome: GaitOutcome) -> int:
        """Publish one finished evaluation; returns its channel."""
        return self.channels.publish(self.box.to_unit(params), outcome)

    def _ask_unit(self, node: int, rng: np.random.Generator) -> np.ndarray:
        raise NotImplementedError
