"""The words `gaitplan solve` prints about a solve: where the executed run ended, and where the
recording goes (so a second solve never replaces the first one's recording unannounced)."""

from __future__ import annotations

import math
from pathlib import Path

from gaitplan.plan.execute import Execution
from gaitplan.plan.result import PlanResult
from gaitplan.plan.scenario import Goal


def ending_text(execution: Execution, goal: Goal) -> str:
    """Where the executed run ended: inside the goal disc, or how far from its edge (m); both
    with the distance from the disc's centre."""
    x, y = execution.trajectory[-1, 0], execution.trajectory[-1, 1]
    centre_m = math.hypot(x - goal.x, y - goal.y)
    if execution.final_distance_m <= 0.0:
        return f"ended inside the goal disc, {centre_m:.2f} m from its centre"
    return (
        f"ended {execution.final_distance_m:.2f} m outside the goal disc "
        f"({centre_m:.2f} m from its centre, radius {goal.radius_m:g} m)"
    )


def default_recording_path(scenario_name: str, planner: str, library: str | None) -> Path:
    """``runs/<scenario>/<planner>.rrd``, or ``runs/<scenario>/<planner>-<library stem>.rrd`` when
    `library` (``--library``) replaces the scenario's, so solves with two libraries keep both."""
    stem = planner if library is None else f"{planner}-{Path(library).stem}"
    return Path("runs") / scenario_name / f"{stem}.rrd"


def recording_text(path: Path, existed: bool) -> str:
    """The summary's recording line: the path, and whether an earlier recording was replaced."""
    return f"recording: {path}" + (" (replaced the earlier recording there)" if existed else "")


def solve_text(result: PlanResult, goal: Goal) -> str:
    """`gaitplan solve`'s summary of a result: the search, the plan and its first execution,
    and how many disturbance draws reached the goal."""
    lines = [
        f"{result.scenario}: {result.planner} {result.status} | {result.nodes_expanded} nodes "
        f"expanded, {result.physics_propagations} physics propagations, "
        f"{result.wall_time_s:.1f} s planning"
    ]
    if result.clearance_m < result.requested_clearance_m and result.plan:
        lines.append(
            f"  planned {result.clearance_m:g} m clear of the obstacles: no plan kept "
            f"{result.requested_clearance_m:g} m"
        )
    if (ex := result.executed) is not None:
        lines.append(
            f"  plan: {len(result.plan)} gaits, {sum(d for _, d in result.plan):.1f} s | executed "
            f"({result.executor}): reached_goal={ex.reached_goal} collided={ex.collided}, "
            f"{ending_text(ex, goal)}"
        )
    if len(result.executions) > 1 or result.disturbance is not None:
        lines.append(
            f"  {result.draws_reached} of {len(result.executions)} draws of "
            f"{result.disturbance or 'none'} reached the goal ({result.executor})"
        )
    return "\n".join(lines)
