"""Ground truth: run a plan open-loop in MuJoCo from the start state and see what happens.

Independent of how the planner predicted the edges: a plain `mj_step` loop over the CPG's
setpoints, with the world's contact sensor (any body against the obstacles, the same definition
the physics rollouts use) deciding collisions, so an expected-propagation planner cannot grade
its own homework.

Each edge starts from the physics state alone, as the planner's rollouts do: the constraint
solver's warm start (`qacc_warmstart`, a solver cache that `STATE_SPEC` does not hold) is cleared
at every edge boundary. Carried over instead, it is a numerical perturbation that, on contact-rich
ground, moved the snake up to 2 m off a physics-checked plan
(tools/experiments/world_transfer/warmstart.py).
"""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np

from gaitplan.evaluate.simulator import STATE_SPEC
from gaitplan.plan.drive import actuator_values
from gaitplan.plan.world import PlanningWorld

SAMPLE_EVERY_STEPS = 4


@dataclass(frozen=True)
class Execution:
    """The MuJoCo ground truth of a plan run open-loop: goal reached, collided, tipped, final
    and closest distance to the goal disc (m), and the motion: `time_s` ``(n,)``, `trajectory`
    ``(n, 3)`` reference x m, y m, heading rad, `body_pos` ``(n, n_bodies, 3)`` m and
    `body_quat` ``(n, n_bodies, 4)`` wxyz of the bodies named in `body_names`."""

    reached_goal: bool
    collided: bool
    tipped: bool
    final_distance_m: float
    min_distance_m: float
    time_s: np.ndarray  # (n,)
    trajectory: np.ndarray  # (n, 3) reference x, y, heading
    body_names: tuple[str, ...]
    body_pos: np.ndarray  # (n, n_bodies, 3)
    body_quat: np.ndarray  # (n, n_bodies, 4) wxyz

    def to_dict(self) -> dict:
        """The outcome flags and distances, and the trajectory rounded to 10 µm / 10 µrad."""
        summary = ("reached_goal", "collided", "tipped", "final_distance_m", "min_distance_m")
        out = {name: getattr(self, name) for name in summary}
        out["trajectory"] = [[round(float(v), 5) for v in row] for row in self.trajectory]
        return out


def execute_plan(world: PlanningWorld, plan: list[tuple[int, float]]) -> Execution:
    """Apply (control index, duration_s) segments of the world's controls in order from the
    scenario's start."""
    model, sim, spec = world.model, world.simulator, world.spec
    controls = world.problem.controls
    data = mujoco.MjData(model)
    mujoco.mj_setState(model, data, world.start_state.physics, STATE_SPEC)
    mujoco.mj_forward(model, data)
    cpg_state = world.start_state.cpg.copy()
    bodies = tuple(spec.reference_bodies)
    body_ids = [model.body(b).id for b in bodies]
    actuators = [model.actuator(a).id for a in spec.actuators]
    goal = world.scenario.goal

    times, poses, pos, quat = [], [], [], []
    collided = tipped = False

    def sample() -> None:
        trace = sim.trace_of_state(_state(model, data))
        times.append(data.time)
        poses.append(
            [trace.reference_xy_m[0, 0, 0], trace.reference_xy_m[0, 0, 1], trace.heading_rad[0, 0]]
        )
        pos.append(data.xpos[body_ids].copy())
        quat.append(data.xquat[body_ids].copy())

    sample()
    step = 0
    for control_index, duration_s in plan:
        n = sim.steps(duration_s)
        params = controls.controls[control_index].params
        setpoints, cpg_ends = actuator_values(controls.drive, sim, cpg_state, params, n)
        cpg_state = cpg_ends[0]
        data.qacc_warmstart[:] = 0.0  # the planner's rollout of this edge starts from none
        for k in range(n):
            data.ctrl[actuators] = setpoints[0, k]
            mujoco.mj_step(model, data)
            step += 1
            collided |= sim.touches_obstacle(data)
            if step % SAMPLE_EVERY_STEPS == 0:
                sample()
        tipped |= bool(data.xmat[body_ids[0]][8] < spec.stability.min_up_z)
    trajectory = np.array(poses)
    distances = np.array([goal.distance_m(x, y) for x, y, _ in trajectory])
    return Execution(
        reached_goal=bool((distances <= 0.0).any()) and not collided,
        collided=collided,
        tipped=tipped,
        final_distance_m=float(distances[-1]),
        min_distance_m=float(distances.min()),
        time_s=np.array(times) - times[0],
        trajectory=trajectory,
        body_names=bodies,
        body_pos=np.array(pos),
        body_quat=np.array(quat),
    )


def _state(model, data) -> np.ndarray:
    out = np.empty(mujoco.mj_stateSize(model, STATE_SPEC))
    mujoco.mj_getState(model, data, out, STATE_SPEC)
    return out
