"""Registered robots: MJCF package data plus a `RobotSpec` each."""

from __future__ import annotations

from gaitplan.errors import InputError
from gaitplan.robots.snake7 import SNAKE7
from gaitplan.robots.spec import ParamSpec, RobotSpec, StabilitySpec
from gaitplan.robots.superball import SUPERBALL

ROBOTS: dict[str, RobotSpec] = {SNAKE7.name: SNAKE7, SUPERBALL.name: SUPERBALL}


def get_robot(name: str) -> RobotSpec:
    """The registered robot called `name`; InputError naming the choices otherwise."""
    try:
        return ROBOTS[name]
    except KeyError:
        raise InputError(
            f"unknown robot {name!r}; expected one of {', '.join(sorted(ROBOTS))}"
        ) from None


__all__ = ["ROBOTS", "ParamSpec", "RobotSpec", "StabilitySpec", "get_robot"]
