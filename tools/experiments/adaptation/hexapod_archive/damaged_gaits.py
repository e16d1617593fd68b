"""The hexapod without its left middle leg: what every gait the builder saw does on it.

`simulate`: every gait of the builder's archive (`libraries/hexapod_boknn.archive.json`; the
library's 12 gaits are 12 of its entries) from the settled rest state, in the open (the goal
scenario's world without its obstacles), for `N_PRIMITIVES` primitives of 1 s, once on the
damaged robot (the damage file's `damage` only: the moderate draws' friction, strength, mass,
noise and start error left out) and once on the intact robot, with the scenario's CPG start.
One row per gait and robot in `gaits.csv` (resumable: rows already there are kept).

`starts`: the library's gaits and the fastest stable archive gait of each damaged yaw range
again on the damaged robot from four other CPG starts (`starts.csv`).

`summarise`: the figures of README.md from gaits.csv and starts.csv (printed as markdown).

`goal`: the damaged robot on `scenarios/hexapod/goal.yaml` with the library, as the adaptation
study ran it (`replan`, 0.1 m clearance, the damage file with its moderate draws): per draw,
where it went (tipped? path length, heading turned, net progress), in `goal_runs_ADAPT.csv`.

`oracle`: an upper bound on what a correction of the expectations can buy. The lattice policy
(`policy`, 0.1 m clearance) computed over the damaged robot's *true* steady motions (from
gaits.csv, not learnt) of either the library's 12 gaits or the fastest damaged-stable archive
gait of each damaged yaw bin, executed on the damaged robot (the damage file's moderate draws,
or its damage only) with a 40 s allowance; `oracle_runs.csv`.
"""

from __future__ import annotations

import argparse
import csv
import dataclasses
import math
import sys
import warnings
from pathlib import Path

import numpy as np

from gaitplan import api
from gaitplan.library import load_archive, load_library
from gaitplan.plan import PlanningWorld, load_problem, load_scenario
from gaitplan.plan.disturbance import Disturbance, draw_disturbance, load_disturbance
from gaitplan.plan.execute import RobotRun

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[3]
SCENARIO = ROOT / "scenarios/hexapod/goal.yaml"
LIBRARY = ROOT / "libraries/hexapod_boknn.json"
ARCHIVE = ROOT / "libraries/hexapod_boknn.archive.json"
DAMAGE = ROOT / "tools/experiments/adaptation/damage/hexapod_leg_removed.yaml"
N_PRIMITIVES = 5  # the first from rest; the steady figures average primitives 2-5 (4 s)
STEADY = slice(1, N_PRIMITIVES)
OTHER_STARTS = (1, 2, 3, 4)  # CPG starts from these seeds (`starts`); gaits.csv: the scenario's
FIELDS = ["row", "eval_index", "library_bin", "robot", "tipped"] + [
    f"{q}{k}" for k in range(1, N_PRIMITIVES + 1) for q in ("dx", "dy", "dth")
]


def _world(cpg_seed: int | None = None):
    """The open world (the goal scenario without obstacles; CPG start drawn from `cpg_seed`,
    default the scenario's seed) and the damage-only draw."""
    scenario = dataclasses.replace(load_scenario(SCENARIO), obstacles=())
    problem = load_problem(scenario)
    world = PlanningWorld(problem, seed=cpg_seed)
    d = load_disturbance(DAMAGE)
    only = Disturbance(name="leg-removed-only", damage=d.damage, source=d.source)
    draw = draw_disturbance(only, 0, 0, len(world.spec.actuators), world.model.nbody)
    return world, draw


def _primitives(world, draw, params) -> tuple[list[tuple[float, float, float]], bool]:
    """Per primitive (dx m, dy m, dθ rad) in its start frame, and whether the body tipped."""
    run = RobotRun(world, draw)
    motion = []
    for _ in range(N_PRIMITIVES):
        before = run.true_pose()
        run.run(np.asarray(params), 1.0)
        r = before.relative(run.true_pose())
        motion.append((r.x, r.y, r.theta))
    return motion, run.tipped


def simulate(out: Path) -> None:
    spec = api.load_robot(ROOT / "scenarios/hexapod/robot.yaml")
    archive = load_archive(ARCHIVE, spec)
    library_rows = dict(zip(archive.rows_of(load_library(LIBRARY, spec)), range(12)))
    bins = {row: load_library(LIBRARY, spec).gaits[i].bin for row, i in library_rows.items()}
    done = set()
    if out.exists():
        with out.open() as f:
            done = {(int(r["row"]), r["robot"]) for r in csv.DictReader(f)}
    world, draw = _world()
    new = not out.exists()
    with out.open("a", newline="") as f:
        writer = csv.writer(f)
        if new:
            writer.writerow(FIELDS)
        order = sorted(range(len(archive)), key=lambda k: (k not in bins, k))  # library first
        for n, k in enumerate(order):
            for robot, d in (("damaged", draw), ("intact", None)):
                if (k, robot) in done:
                    continue
                with warnings.catch_warnings():
                    warnings.simplefilter("ignore")
                    motion, tipped = _primitives(world, d, archive.outcomes[k].params)
                flat = [f"{v:.5f}" for m in motion for v in m]
                writer.writerow(
                    [k, archive.eval_index[k], bins.get(k, ""), robot, int(tipped), *flat]
                )
            if n % 100 == 0:
                f.flush()
                print(f"{n}/{len(archive)}", file=sys.stderr, flush=True)


@dataclasses.dataclass
class Measured:
    """One gait on one robot: steady forward speed (m/s), yaw rate (deg/s), the largest
    departure of a 2 s window's yaw rate from it (deg/s), tipped, and stable by the robot's own
    test (not tipped, ≥ min forward velocity, window departure ≤ the allowed deviation)."""

    forward_m_s: float
    yaw_deg_s: float
    spread_deg_s: float
    tipped: bool
    stable: bool
    swing_rad: float  # largest departure of one primitive's dθ from the steady mean


def measured(row: dict, spec) -> Measured:
    p = np.array([[float(row[f"{q}{k}"]) for q in ("dx", "dy", "dth")] for k in range(1, N_PRIMITIVES + 1)])  # fmt: skip
    steady = p[STEADY]
    forward, yaw = steady[:, 0].mean(), math.degrees(steady[:, 2].mean())
    windows = [math.degrees(steady[i : i + 2, 2].mean()) for i in range(0, len(steady), 2)]
    spread = max(abs(w - yaw) for w in windows)
    tipped = row["tipped"] == "1"
    s = spec.stability
    stable = (
        not tipped
        and bool(np.isfinite(p).all())
        and forward >= s.min_forward_velocity_m_s
        and spread <= s.max_yaw_rate_deviation_deg_s
    )
    swing = float(np.abs(steady[:, 2] - steady[:, 2].mean()).max())
    return Measured(float(forward), float(yaw), float(spread), tipped, stable, swing)


def _load(data: Path):
    spec = api.load_robot(ROOT / "scenarios/hexapod/robot.yaml")
    archive = load_archive(ARCHIVE, spec)
    library = load_library(LIBRARY, spec)
    with data.open() as f:
        got = {(int(r["row"]), r["robot"]): measured(r, spec) for r in csv.DictReader(f)}
    both = sorted(k for k, robot in got if robot == "damaged" and (k, "intact") in got)
    return spec, archive, library, got, both


def _library_table(archive, library, got) -> None:
    print("## The library's 12 gaits\n")
    print(
        "| bin | expected dx m/s, dθ deg/s | intact from rest v, yaw | damaged v, yaw "
        "| damaged tipped / stable | swing rad intact / damaged |\n|---|---|---|---|---|---|"
    )
    measured_ = []
    for g, k in zip(library.gaits, archive.rows_of(library)):
        i, d = got.get((k, "intact")), got.get((k, "damaged"))
        if i is None or d is None:
            continue
        measured_.append(d)
        t = g.transition
        print(
            f"| {g.bin} | {t.dx_m:.3f}, {math.degrees(t.dtheta_rad):+.1f} "
            f"| {i.forward_m_s:.3f}, {i.yaw_deg_s:+.1f} | {d.forward_m_s:.3f}, {d.yaw_deg_s:+.1f} "
            f"| {'yes' if d.tipped else 'no'} / {'yes' if d.stable else 'no'} "
            f"| {i.swing_rad:.2f} / {d.swing_rad:.2f} |"
        )
    if measured_:
        yaws = [m.yaw_deg_s for m in measured_]
        n_stable = sum(m.stable for m in measured_)
        print(
            f"\nDamaged, the library's gaits turn at {min(yaws):+.1f} … {max(yaws):+.1f} deg/s; "
            f"{n_stable} of {len(measured_)} stable by the robot's test.\n"
        )


def _yaw_ranges(spec) -> list[tuple[str, float, float]]:
    """(name, low, high) deg/s: the robot's bins and the two ranges outside them."""
    e = spec.yaw_rate_bin_edges_deg_s
    inner = [(str(b), e[b], e[b + 1]) for b in range(spec.n_bins)]
    return [("outside", -math.inf, e[0]), *inner, ("outside", e[-1], math.inf)]


def _best_in(got, rows, lo: float, hi: float) -> list[int]:
    """`rows` stable on the damaged robot with a damaged yaw rate in [lo, hi), fastest first."""
    inside = [k for k in rows if got[(k, "damaged")].stable and lo <= got[(k, "damaged")].yaw_deg_s < hi]  # fmt: skip
    return sorted(inside, key=lambda k: -got[(k, "damaged")].forward_m_s)


def _per_bin(spec, archive, library, got, both) -> None:
    print("## Best damaged forward speed per yaw bin (stable on the damaged robot)\n")
    print(
        "| damaged yaw bin (deg/s) | library: gaits, best v m/s | archive: gaits, best v m/s "
        "(eval), swing | that gait intact: v m/s, yaw deg/s |\n|---|---|---|---|"
    )
    library_rows = set(archive.rows_of(library))
    for name, lo, hi in _yaw_ranges(spec):
        inside = _best_in(got, both, lo, hi)
        lib = [k for k in inside if k in library_rows]
        lib_text = f"{len(lib)}, {got[(lib[0], 'damaged')].forward_m_s:.3f}" if lib else "0, -"
        arc_text, intact = "0, -", "-"
        if inside:
            k, o = inside[0], archive.outcomes[inside[0]]
            v = got[(k, "damaged")].forward_m_s
            arc_text = f"{len(inside)}, {v:.3f} ({archive.eval_index[k]})"
            note = "" if o.stable else " (unstable)"
            intact = f"{o.forward_velocity_m_s:.3f}, {o.yaw_rate_deg_s:+.1f}{note}"
            arc_text += f", swing {got[(k, 'damaged')].swing_rad:.2f} rad"
        print(f"| {name} [{lo:g}, {hi:g}) | {lib_text} | {arc_text} | {intact} |")


def _overall(archive, got, both) -> None:
    dmg = [got[(k, "damaged")] for k in both]
    itc = [got[(k, "intact")] for k in both]
    yaw = np.array([m.yaw_deg_s for m in dmg])
    shift = yaw - np.array([m.yaw_deg_s for m in itc])
    ratio = np.array(
        [d.forward_m_s / i.forward_m_s for d, i in zip(dmg, itc) if i.forward_m_s > 0.1]
    )
    straight = [(got[(k, "damaged")].forward_m_s, k) for k in both
                if got[(k, "damaged")].stable and abs(got[(k, "damaged")].yaw_deg_s) < 7.5]  # fmt: skip
    pct = lambda a, f="+.2f": f"10–90 % {np.percentile(a, 10):{f}} … {np.percentile(a, 90):{f}}"  # noqa: E731
    print("\n## All simulated archive gaits\n")
    print(
        f"- damaged: {sum(m.stable for m in dmg)} stable, {sum(m.tipped for m in dmg)} tipped; "
        f"intact (the same protocol): {sum(m.stable for m in itc)} stable, "
        f"{sum(m.tipped for m in itc)} tipped"
    )
    print(
        f"- damaged yaw rate: median {np.median(yaw):+.1f} deg/s, {int((yaw > 0).sum())} of "
        f"{len(yaw)} turn left; intact median {np.median([m.yaw_deg_s for m in itc]):+.1f}"
    )
    print(f"- yaw shift (damaged − intact), deg/s: median {np.median(shift):+.1f}, {pct(shift)}")
    print(f"- damaged / intact forward speed (intact > 0.1 m/s): median {np.median(ratio):.2f}, {pct(ratio, '.2f')}")  # fmt: skip
    text = f"- stable on the damaged robot within ±7.5 deg/s of straight: {len(straight)}"
    if straight:
        v, k = max(straight)
        text += f", fastest {v:.3f} m/s (eval {archive.eval_index[k]})"
    print(text)


def summarise(data: Path) -> None:
    spec, archive, library, got, both = _load(data)
    print(f"{len(both)} of {len(archive)} archive gaits simulated on both robots\n")
    _library_table(archive, library, got)
    _per_bin(spec, archive, library, got, both)
    _overall(archive, got, both)
    _starts_table(spec, archive, library, got, data.with_name("starts.csv"))
    _goal_table(data.parent)


def _goal_table(folder: Path) -> None:
    """The goal runs (`goal`): per adaptation model, ranges over the draws."""
    files = sorted(folder.glob("goal_runs_*.csv"))
    if not files:
        return
    print("\n## The damaged hexapod on scenarios/hexapod/goal.yaml (replan, 0.1 m clearance)\n")
    print(
        "| adapt | reached / tipped / collided | run s | path m | net m | left turn rad "
        "| closest m | decisions with gait 0 |\n|---|---|---|---|---|---|---|---|"
    )
    span = lambda v, f=".2f": f"{min(v):{f}}–{max(v):{f}}"  # noqa: E731
    for path in files:
        with path.open() as f:
            rows = list(csv.DictReader(f))

        def col(key: str, rows=rows) -> list[float]:
            return [float(r[key]) for r in rows]

        gaits = [g for r in rows for g in r["gaits"].split()]
        flags = "/".join(str(int(sum(col(k)))) for k in ("reached_goal", "tipped", "collided"))
        print(
            f"| {rows[0]['adapt']} | {flags} of {len(rows)} | {span(col('duration_s'), '.0f')} "
            f"| {span(col('path_m'), '.1f')} | {span(col('net_m'), '.1f')} "
            f"| {span(col('heading_turned_rad'), '.1f')} | {span(col('min_distance_m'))} "
            f"| {gaits.count('0')} of {len(gaits)} |"
        )


def starts(data: Path, out: Path) -> None:
    """The library's gaits and each damaged-yaw range's fastest stable archive gait, damaged,
    from `OTHER_STARTS` other CPG starts (`starts.csv`, the columns of gaits.csv and `cpg_seed`)."""
    spec, archive, library, got, both = _load(data)
    chosen = list(archive.rows_of(library))
    for _, lo, hi in _yaw_ranges(spec):
        chosen += [k for k in _best_in(got, both, lo, hi)[:1] if k not in chosen]
    with out.open("w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow([*FIELDS, "cpg_seed"])
        for seed in OTHER_STARTS:
            world, draw = _world(seed)
            for k in chosen:
                with warnings.catch_warnings():
                    warnings.simplefilter("ignore")
                    motion, tipped = _primitives(world, draw, archive.outcomes[k].params)
                flat = [f"{v:.5f}" for m in motion for v in m]
                writer.writerow([k, archive.eval_index[k], "", "damaged", int(tipped), *flat, seed])
    print(f"wrote {out}: {len(chosen)} gaits × {len(OTHER_STARTS)} starts", file=sys.stderr)


def _starts_table(spec, archive, library, got, path: Path) -> None:
    if not path.exists():
        return
    with path.open() as f:
        rows = list(csv.DictReader(f))
    runs: dict[int, list[Measured]] = {}
    for r in rows:
        runs.setdefault(int(r["row"]), []).append(measured(r, spec))
    lib = dict(zip(archive.rows_of(library), (g.bin for g in library.gaits)))
    for name, keep in (("library", lambda k: k in lib), ("archive", lambda k: k not in lib)):
        ms = {k: [*v, got[(k, "damaged")]] for k, v in runs.items() if keep(k)}
        dv = max(np.ptp([m.forward_m_s for m in v]) for v in ms.values())
        dy = max(np.ptp([m.yaw_deg_s for m in v]) for v in ms.values())
        print(f"\n{name} gaits: over all 5 starts, speed within {dv:.3f} m/s, yaw rate within {dy:.1f} deg/s")  # fmt: skip
    print(f"\n## Other CPG starts (seeds {OTHER_STARTS[0]}–{OTHER_STARTS[-1]}; the tables above: the scenario's start)\n")  # fmt: skip
    print("| gait | damaged v m/s: this start / others min–max | yaw deg/s: this / others min–max | stable in |\n|---|---|---|---|")  # fmt: skip
    for k, ms in runs.items():
        m0 = got[(k, "damaged")]
        name = f"library bin {lib[k]}" if k in lib else f"archive eval {archive.eval_index[k]}"
        v = [m.forward_m_s for m in ms]
        y = [m.yaw_deg_s for m in ms]
        n = sum(m.stable for m in ms) + m0.stable
        print(
            f"| {name} | {m0.forward_m_s:.3f} / {min(v):.3f}–{max(v):.3f} | {m0.yaw_deg_s:+.1f} / "
            f"{min(y):+.1f}–{max(y):+.1f} | {n} of {len(ms) + 1} |"
        )


def goal(out: Path, draws: int, adapt: str) -> None:
    solution = api.solve(
        SCENARIO, execute="replan", disturb=DAMAGE, draws=draws, clearance_m=0.1, adapt=adapt
    )
    with out.open("w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(["adapt", "draw", "reached_goal", "tipped", "collided", "duration_s", "path_m",
                         "net_m", "heading_turned_rad", "final_x_m", "final_y_m",
                         "min_distance_m", "gaits"])  # fmt: skip
        for e in solution.result.executions:
            t = e.trajectory
            steps = np.diff(t[:, :2], axis=0)
            turned = float(np.sum(np.diff(np.unwrap(t[:, 2]))))
            gaits = " ".join(str(d.control) for d in e.decisions)
            writer.writerow([
                adapt, e.draw, int(e.reached_goal), int(e.tipped), int(e.collided),
                f"{e.time_s[-1]:.2f}", f"{np.hypot(*steps.T).sum():.3f}",
                f"{math.hypot(*(t[-1, :2] - t[0, :2])):.3f}", f"{turned:.3f}",
                f"{t[-1, 0]:.3f}", f"{t[-1, 1]:.3f}", f"{e.min_distance_m:.3f}", gaits,
            ])  # fmt: skip
    trace = out.with_name(out.stem.replace("goal_runs", "goal_trace") + ".csv")
    with trace.open("w", newline="") as f:  # the true pose every 0.5 s
        writer = csv.writer(f)
        writer.writerow(["adapt", "draw", "time_s", "x_m", "y_m", "heading_rad"])
        for e in solution.result.executions:
            for i in np.flatnonzero(np.isclose(np.mod(e.time_s + 1e-9, 0.5), 0, atol=1e-6)):
                x, y, th = e.trajectory[i]
                writer.writerow([adapt, e.draw, f"{e.time_s[i]:.2f}", f"{x:.3f}", f"{y:.3f}", f"{th:.3f}"])  # fmt: skip
    print(f"wrote {out} and {trace}: {len(solution.result.executions)} draws", file=sys.stderr)


ORACLE_ALLOWANCE_S = 40.0  # the study's is 26 s (2 x the 8 s plan + 10 primitives)


def oracle(data: Path, out: Path, draws: int) -> None:
    from gaitplan.plan.closed_loop import Experience, Prepared
    from gaitplan.plan.executors import _Policy, run_executor
    from gaitplan.plan.policy import LatticePolicy

    spec, archive, library, got, both = _load(data)
    scenario = load_scenario(SCENARIO)
    world = PlanningWorld(load_problem(scenario).with_clearance(0.1), seed=0)
    executed = PlanningWorld(load_problem(scenario), seed=0)
    gait_sets = _gait_sets(spec, archive, library, got, both)
    damage = load_disturbance(DAMAGE)
    cases = {
        "moderate+damage": (damage, draws),
        "damage-only": (
            Disturbance(name="damage-only", damage=damage.damage, source=damage.source),
            1,
        ),
    }
    with out.open("w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(["gaits", "disturbance", "draw", "n_gaits", "expected_s", "reached_goal",
                         "collided", "time_to_goal_s", "min_distance_m", "decisions"])  # fmt: skip
        for name, rows in gait_sets.items():
            true = _true_controls(data, world, archive, got, rows)
            policy = LatticePolicy.build(world.with_controls(true))
            _, expected_s = policy.decide(world.start_pose, None)
            for case, (disturbance, n) in cases.items():
                for k in range(n):
                    draw = draw_disturbance(disturbance, 0, k, len(spec.actuators), executed.model.nbody)  # fmt: skip
                    prepared = Prepared(
                        lambda p=policy: _Policy(p, Experience(p.predictor(), False)),
                        ORACLE_ALLOWANCE_S,
                        true,
                    )
                    with warnings.catch_warnings():
                        warnings.simplefilter("ignore")
                        e = run_executor("policy", prepared, executed, draw, scenario)
                    writer.writerow([name, case, k, len(rows), f"{expected_s:.2f}",
                                     int(e.reached_goal), int(e.collided),
                                     "" if e.time_to_goal_s is None else f"{e.time_to_goal_s:.2f}",
                                     f"{e.min_distance_m:.3f}", len(e.decisions)])  # fmt: skip
                    f.flush()
                    print(name, case, k, e.reached_goal, f"{e.min_distance_m:.2f}", file=sys.stderr)


def _gait_sets(spec, archive, library, got, both) -> dict[str, list[int]]:
    """The archive rows of the library's 12 gaits, and of the fastest damaged-stable archive
    gait of each damaged yaw bin."""
    return {
        "library": list(archive.rows_of(library)),
        "archive-best": sorted(
            best[0] for _, lo, hi in _yaw_ranges(spec) if (best := _best_in(got, both, lo, hi))
        ),
    }


def _true_controls(data: Path, world, archive, got, rows: list[int]):
    """`world`'s control set made of the archive gaits `rows`, each expected to move as it
    does on the damaged robot (its steady forward speed, mean dy and yaw rate of gaits.csv)."""
    from gaitplan.plan.controls import Control

    template = world.problem.controls.controls[0].transition
    controls = []
    for i, k in enumerate(rows):
        m = got[(k, "damaged")]
        dy = float(np.mean([float(v) for v in _column(data, k, "dy")]))
        t = dataclasses.replace(
            template, dx_m=m.forward_m_s, dy_m=dy, dtheta_rad=math.radians(m.yaw_deg_s)
        )
        controls.append(Control(i, f"row{k}", np.array(archive.outcomes[k].params), t))
    return dataclasses.replace(
        world.problem.controls, controls=tuple(controls), switch=None, from_rest=None
    )


def plans(data: Path, out: Path) -> None:
    """The informed A* from the start over the damaged robot's true steady motions (`oracle`'s
    two gait sets) and over the library's expectations, planned 0.2 m and 0.1 m clear: the
    plan's duration, nodes and wall time against the closed-loop allowance (2 × the library's
    plan + 10 primitives)."""
    import time

    from gaitplan.plan.planners import PlannerOptions, get_planner
    from gaitplan.plan.propagation import ExpectedPropagator

    spec, archive, library, got, both = _load(data)
    scenario = load_scenario(SCENARIO)
    with out.open("w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(
            ["clearance_m", "gaits", "status", "plan_s", "nodes", "wall_s", "gaits_run"]
        )
        for clearance in (0.2, 0.1):
            world = PlanningWorld(load_problem(scenario).with_clearance(clearance), seed=0)
            sets = {"library-expected": world.problem.controls} | {
                f"{name}-damaged": _true_controls(data, world, archive, got, rows)
                for name, rows in _gait_sets(spec, archive, library, got, both).items()
            }
            for name, controls in sets.items():
                planned = world.with_controls(controls)
                search = ExpectedPropagator(planned.problem, planned)
                t0 = time.perf_counter()
                outcome = get_planner("astar").plan(
                    search, PlannerOptions(time_limit_s=120, seed=0)
                )
                wall = time.perf_counter() - t0
                chain = [] if outcome.goal_node is None else outcome.tree.lineage(outcome.goal_node)
                plan_s = f"{chain[-1].g_s:.1f}" if chain else ""
                run = " ".join(str(n.control) for n in chain[1:])
                writer.writerow([clearance, name, outcome.status, plan_s, outcome.nodes_expanded, f"{wall:.2f}", run])  # fmt: skip
                print(
                    clearance,
                    name,
                    outcome.status,
                    plan_s,
                    outcome.nodes_expanded,
                    f"{wall:.2f}",
                    file=sys.stderr,
                )


def _column(data: Path, row: int, quantity: str) -> list[str]:
    """One archive row's damaged per-primitive `quantity` over the steady primitives 2-5."""
    with data.open() as f:
        r = next(r for r in csv.DictReader(f) if int(r["row"]) == row and r["robot"] == "damaged")
    return [r[f"{quantity}{k}"] for k in range(2, N_PRIMITIVES + 1)]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", required=True)
    sub.add_parser("simulate").add_argument("--out", type=Path, default=HERE / "gaits.csv")
    sub.add_parser("summarise").add_argument("--data", type=Path, default=HERE / "gaits.csv")
    st = sub.add_parser("starts")
    st.add_argument("--data", type=Path, default=HERE / "gaits.csv")
    st.add_argument("--out", type=Path, default=HERE / "starts.csv")
    g = sub.add_parser("goal")
    g.add_argument("--out", type=Path, default=None, help="[goal_runs_ADAPT.csv here]")
    g.add_argument("--draws", type=int, default=5)
    g.add_argument("--adapt", default="none", help="none, per-gait or gp")
    o = sub.add_parser("oracle")
    o.add_argument("--data", type=Path, default=HERE / "gaits.csv")
    o.add_argument("--out", type=Path, default=HERE / "oracle_runs.csv")
    o.add_argument("--draws", type=int, default=20)
    pl = sub.add_parser("plans")
    pl.add_argument("--data", type=Path, default=HERE / "gaits.csv")
    pl.add_argument("--out", type=Path, default=HERE / "perfect_plans.csv")
    args = parser.parse_args()
    if args.command == "simulate":
        simulate(args.out)
    elif args.command == "summarise":
        summarise(args.data)
    elif args.command == "oracle":
        oracle(args.data, args.out, args.draws)
    elif args.command == "plans":
        plans(args.data, args.out)
    elif args.command == "starts":
        starts(args.data, args.out)
    else:
        goal(args.out or HERE / f"goal_runs_{args.adapt}.csv", args.draws, args.adapt)


if __name__ == "__main__":
    main()
