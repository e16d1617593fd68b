"""Checks for the numbers and names a caller passes in, shared by the Python API and the CLI.

Each raises `InputError` carrying the parameter's name (the CLI prints it as its flag), with one
line saying what was expected: ``time_limit_s must be a finite number in (0, 604800], got nan``.
The upper limits are what this toolkit can use, stated so a typo cannot ask for terabytes.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence

from gaitplan.errors import InputError
from gaitplan.files import short

__all__ = [
    "MAX_BUDGET",
    "MAX_COUNT",
    "MAX_SEED",
    "MAX_TIME_LIMIT_S",
    "MAX_WORKERS",
    "count",
    "finite",
    "names",
    "one_of",
    "seed",
]

MAX_SEED = 2**63 - 1  # numpy's and SQLite's integers
MAX_BUDGET = 10_000_000  # evaluations: about 10 days of snake7 on 2 cores
MAX_WORKERS = 1024
MAX_COUNT = 100_000  # controls, runs, trials: each is an object held in memory
MAX_TIME_LIMIT_S = 7 * 24 * 3600.0


def finite(
    value: object,
    parameter: str,
    *,
    low: float | None = None,
    high: float | None = None,
    low_open: bool = False,
) -> float:
    """`value` as a float that is finite and within [low, high] (or (low, high] if `low_open`)."""
    try:
        number = float(value)  # type: ignore[arg-type]
    except (TypeError, ValueError):
        number = math.nan
    if isinstance(value, bool):
        number = math.nan
    too_low = low is not None and (number <= low if low_open else number < low)
    too_high = high is not None and number > high
    if not math.isfinite(number) or too_low or too_high:
        left = "(" if low_open else "["
        span = f" in {left}{low:g}, {high:g}]" if low is not None and high is not None else ""
        raise InputError(
            f"{parameter} must be a finite number{span}, got {short(value)}", parameter=parameter
        )
    return number


def count(value: object, parameter: str, *, low: int = 1, high: int = MAX_COUNT) -> int:
    """`value` as an integer within [low, high]."""
    if isinstance(value, bool) or not isinstance(value, int) or not low <= value <= high:
        raise InputError(
            f"{parameter} must be an integer in [{low}, {high}], got {short(value)}",
            parameter=parameter,
        )
    return value


def seed(value: object, parameter: str = "seed") -> int:
    """A seed: an integer in [0, 2^63 - 1]."""
    return count(value, parameter, low=0, high=MAX_SEED)


def one_of(value: object, parameter: str, options: Iterable[str]) -> str:
    """`value` if it is one of `options`."""
    options = list(options)
    if value not in options:
        raise InputError(
            f"{parameter} {short(value)} is unknown; expected one of {', '.join(options)}",
            parameter=parameter,
        )
    return value  # type: ignore[return-value]


def names(value: str | Sequence[str], parameter: str) -> list[str]:
    """A non-empty list of names from a list or a comma list (``"mc,boknn"``); no repeats."""
    items = value.split(",") if isinstance(value, str) else list(value)
    items = [str(item).strip() for item in items]
    if not items or any(not item for item in items):
        raise InputError(
            f"{parameter} must be a non-empty comma list without empty items, got {short(value)}",
            parameter=parameter,
        )
    if len(set(items)) != len(items):
        raise InputError(f"{parameter} names an item twice: {short(value)}", parameter=parameter)
    return items
