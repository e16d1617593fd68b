"""The planning problem in OMPL's types, and its propagator and validity checker wired in.

State = compound of SE(2) (the scenario's bounds) and a 1-D real "key" into the run's
`PropagationLog` (subspace weight 0, so it never enters distances). Control = a 1-D real on
[-0.5, N-0.5] rounded to a gait index (the 2.0.1 wheel has no DiscreteControlSpace binding),
applied for exactly one primitive (propagation step = primitive, min = max = 1 step), so every
tree edge is one gait primitive, like the A*'s edges. A propagation from key k continues record
k (see `PropagationLog`). The validity checker rejects a state whose record's edge was invalid
(collided, tipped, left the bounds, diverged) and any pose that is not free (`ValidityChecker`).

No callback holds an OMPL object (a callback closing over `si` makes a reference cycle nanobind
reports as leaks at exit).
"""

from __future__ import annotations

import math

from ompl import base as ob
from ompl import control as oc
from ompl import util as ou

from gaitplan.geometry import SE2
from gaitplan.plan.propagation_log import PropagationLog

KEY_MAX = 1e9  # bounds of the key subspace; far above any reachable propagation count


def gait_index(u: float, n_gaits: int) -> int:
    """Round a real control on [-0.5, n-0.5] to the nearest gait index in 0..n-1 (halves up)."""
    return min(n_gaits - 1, max(0, int(math.floor(u + 0.5))))


def write_state(state, pose: SE2, key: int) -> None:
    state[0].setX(pose.x)
    state[0].setY(pose.y)
    state[0].setYaw(pose.theta)
    state[1][0] = float(key)


def state_key(state) -> int:
    return int(round(state[1][0]))


_OMPL_SEEDED: list[int] = []  # OMPL's seed is process-global and can be set only once


def seed_ompl(seed: int) -> None:
    """Seed OMPL's global RNG before it first generates a seed; later calls cannot reseed it.

    So the first OMPL solve in a process (every `gaitplan solve`) is reproducible from `seed`;
    further solves in the same process draw on the continuing OMPL seed sequence (sst excepted:
    it samples with its own numpy Generator from `seed`).
    """
    if not _OMPL_SEEDED:
        ou.RNG.setSeed(int(seed) + 1)  # OMPL refuses seed 0
        _OMPL_SEEDED.append(int(seed))


def make_setup(log: PropagationLog) -> tuple[oc.SimpleSetup, ob.CompoundStateSpace]:
    """SimpleSetup over the log's problem with propagator, validity checker and start state."""
    problem = log.problem
    bounds, controls, validity = problem.scenario.bounds, problem.controls, problem.validity
    space = ob.CompoundStateSpace()
    se2 = ob.SE2StateSpace()
    xy = ob.RealVectorBounds(2)
    xy.setLow(0, bounds.xmin)
    xy.setHigh(0, bounds.xmax)
    xy.setLow(1, bounds.ymin)
    xy.setHigh(1, bounds.ymax)
    se2.setBounds(xy)
    keys = ob.RealVectorStateSpace(1)
    kb = ob.RealVectorBounds(1)
    kb.setLow(0.0)
    kb.setHigh(KEY_MAX)
    keys.setBounds(kb)
    space.addSubspace(se2, 1.0)
    space.addSubspace(keys, 0.0)
    space.registerDefaultProjection(ob.SubspaceProjectionEvaluator(space, 0))  # KPIECE1, EST
    cspace = oc.RealVectorControlSpace(space, 1)
    cb = ob.RealVectorBounds(1)
    cb.setLow(-0.5)
    cb.setHigh(len(controls) - 0.5)
    cspace.setBounds(cb)
    ss = oc.SimpleSetup(cspace)
    si = ss.getSpaceInformation()
    n_gaits = len(controls)

    def propagate(start, control, duration_s, result) -> None:
        rec = log.propagate(state_key(start), gait_index(control[0], n_gaits))
        write_state(result, rec.pose, rec.key)

    def is_valid(state) -> bool:
        rec = log.record(state_key(state))
        if rec is not None and not rec.valid:
            return False
        return validity.is_free(state[0].getX(), state[0].getY())

    ss.setStatePropagator(propagate)
    ss.setStateValidityChecker(is_valid)
    si.setPropagationStepSize(controls.duration_s)
    si.setMinMaxControlDuration(1, 1)
    start = space.allocState()
    write_state(start, log.records[0].pose, 0)
    ss.setStartState(start)
    return ss, space
