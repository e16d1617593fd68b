"""What `gaitplan solve` reports: planner status and numbers next to the executed ground truth."""

from __future__ import annotations

from dataclasses import dataclass

from gaitplan.plan.execute import Execution


@dataclass(frozen=True)
class PlanResult:
    """What a solve reports: planner status (solved / failed / timeout), nodes expanded, physics
    propagations, simulated and wall time (s), the plan as (gait index, duration s) pairs, its
    waypoints (x m, y m, θ rad) and `executed`, the MuJoCo ground truth (None without a plan)."""

    scenario: str
    status: str  # solved | failed | timeout
    planner: str
    control_set: str
    nodes_expanded: int
    physics_propagations: int
    sim_time_s: float
    wall_time_s: float
    plan: tuple[tuple[int, float], ...]  # (gait index, duration_s)
    waypoints: tuple[tuple[float, float, float], ...]
    executed: Execution | None
    # library world vs scenario world, when solve was allowed to plan across them
    world_mismatch: dict | None = None
    # every execution, one per disturbance draw (`executed` is the first)
    executions: tuple[Execution, ...] = ()
    executor: str = "open-loop"
    disturbance: str | None = None  # the disturbance's name; None: the nominal model
    # what was changed so that the obstacles collide with every robot geom (PlanningWorld's)
    obstacle_contacts: str | None = None
    # how far (m) the plan keeps from the obstacles: the requested clearance, or less when no
    # plan kept it (`gaitplan.plan.solve.CLEARANCE_FALLBACKS`)
    clearance_m: float = 0.0
    requested_clearance_m: float = 0.0

    @property
    def reached_goal(self) -> bool:
        """Every execution reached the goal (and there was one)."""
        runs = self.executions or (() if self.executed is None else (self.executed,))
        return bool(runs) and all(e.reached_goal for e in runs)

    @property
    def draws_reached(self) -> int:
        return sum(e.reached_goal for e in self.executions)

    def to_dict(self) -> dict:
        executed = (
            self.executed.to_dict()
            if self.executed is not None
            else {
                "reached_goal": False,
                "collided": False,
                "final_distance_m": None,
                "trajectory": [],
            }
        )
        return {
            "scenario": self.scenario,
            "status": self.status,
            "planner": self.planner,
            "control_set": self.control_set,
            "nodes_expanded": self.nodes_expanded,
            "physics_propagations": self.physics_propagations,
            "sim_time_s": self.sim_time_s,
            "wall_time_s": self.wall_time_s,
            "plan": [{"gait": g, "duration_s": d} for g, d in self.plan],
            "waypoints": [list(w) for w in self.waypoints],
            "executed": executed,
            **({} if self.world_mismatch is None else {"world_mismatch": self.world_mismatch}),
            **(
                {}
                if self.obstacle_contacts is None
                else {"obstacle_contacts": self.obstacle_contacts}
            ),
            **(
                {}
                if self.requested_clearance_m == 0
                else {
                    "clearance_m": self.clearance_m,
                    "requested_clearance_m": self.requested_clearance_m,
                }
            ),
            **self._draws_dict(),
        }

    def _draws_dict(self) -> dict:
        if self.executor == "open-loop" and self.disturbance is None and len(self.executions) <= 1:
            return {}
        return {
            "executor": self.executor,
            "disturbance": self.disturbance,
            "draws": [
                {
                    "draw": k,
                    "reached_goal": e.reached_goal,
                    "collided": e.collided,
                    "tipped": e.tipped,
                    "time_to_goal_s": e.time_to_goal_s,
                    "min_distance_m": e.min_distance_m,
                    "replans": e.replans,
                    "decision_latency_s": [d.latency_s for d in e.decisions],
                }
                for k, e in enumerate(self.executions)
            ],
        }
