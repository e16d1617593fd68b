"""A hostile user's corpus: every bad input is one line on stderr and exit 1, quickly, no traceback,
and no input file is touched. Exit 2 stays reserved for "no plan / goal missed"."""

from __future__ import annotations

import hashlib
import json
import os
import re
import signal
from pathlib import Path

import pytest
import yaml
from click.testing import CliRunner

from gaitplan.cli import main

ROOT = Path(__file__).resolve().parents[1]
SECONDS_PER_CASE = 20
# copies of the shipped scenario and library, so a broken promise cannot damage the repository
SCENARIO = "{d}/goal8.yaml"
LIBRARY = "{d}/snake7_boknn.json"


@pytest.fixture(scope="module")
def files(tmp_path_factory):
    """Hostile files, by name."""
    d = tmp_path_factory.mktemp("hostile")
    (d / "snake7_boknn.json").write_bytes((ROOT / "libraries" / "snake7_boknn.json").read_bytes())
    scenario = (ROOT / "scenarios" / "goal8.yaml").read_text()
    (d / "goal8.yaml").write_text(
        scenario.replace("../libraries/snake7_boknn.json", "snake7_boknn.json")
    )
    (d / "utf16.yaml").write_bytes("name: goal8\n".encode("utf-16"))
    (d / "latin1.yaml").write_bytes(b"name: caf\xe9\n")
    (d / "deep.json").write_text("[" * 100_000 + "]" * 100_000)
    (d / "deep.yaml").write_text("a: " + "[" * 5000 + "]" * 5000 + "\n")
    (d / "bomb.yaml").write_text(
        "a: &a [x, x, x, x, x, x, x, x, x]\nb: &b [*a, *a, *a, *a, *a, *a, *a, *a, *a]\n"
        "c: &c [*b, *b, *b, *b, *b, *b, *b, *b, *b]\nd: [*c, *c, *c, *c, *c, *c, *c, *c, *c]\n"
    )
    (d / "dupkeys.yaml").write_text((d / "goal8.yaml").read_text() + "seed: 3\nseed: 4\n")
    (d / "empty.json").write_text("")
    (d / "list.yaml").write_text("- 1\n- 2\n")
    text = (d / "goal8.yaml").read_text()
    (d / "escape.yaml").write_text(text.replace("name: goal8", "name: ../../../etc/x"))
    (d / "nul.yaml").write_text(text.replace("name: goal8", 'name: "a\\0b"'))
    (d / "long.yaml").write_text(text.replace("name: goal8", "name: " + "n" * 5000))
    lib = (d / "snake7_boknn.json").read_text()
    (d / "v-true.json").write_text(re.sub(r'"schema_version": \d', '"schema_version": true', lib))
    (d / "v-float.json").write_text(re.sub(r'"schema_version": \d', '"schema_version": 1.0', lib))
    v2 = json.loads(lib)
    v1 = {k: v for k, v in v2.items() if k != "switch"} | {"schema_version": 1}
    (d / "v1.json").write_text(json.dumps(v1))
    v2["switch"]["transitions"].pop()
    (d / "bad-switch.json").write_text(json.dumps(v2))
    os.mkfifo(d / "fifo")
    (d / "a-file").write_text("x")
    (d / "dir").mkdir()
    (d / "loop1").symlink_to(d / "loop2")
    (d / "loop2").symlink_to(d / "loop1")
    (d / "not-rrd.rrd").write_text("hello")
    worlds = {
        "w-gravity": "gravity: -1.62\n",
        "w-friction": "friction: {sliding: -0.2}\n",
        "w-amplitude": "terrain: {amplitude_m: -0.05, wavelength_m: 1.0}\n",
        "w-wavelength": "terrain: {amplitude_m: 0.05, wavelength_m: 0}\n",
        "w-preset": "gravity: jupiter\n",
        "w-key": "gravity: moon\nsky: blue\n",
    }
    for name, text in worlds.items():
        (d / f"{name}.yaml").write_text(text)
    (d / "moon.yaml").write_text((d / "goal8.yaml").read_text() + "world: moon\n")
    _robot_files(d)
    (d / "garbage").mkdir()
    (d / "garbage" / "run.json").write_text("{{{ not json")
    many = [
        {"type": "cylinder", "x": 5.0, "y": i / 1000, "radius": 0.1, "height": 0.3}
        for i in range(2001)
    ]
    scenario = yaml.safe_load((d / "goal8.yaml").read_text())
    (d / "crowded.yaml").write_text(yaml.safe_dump({**scenario, "obstacles": many}))
    return d


def _robot_files(d: Path) -> None:
    """Hostile robot files (issue 35): work beyond the bounds, modules named as packages,
    non-finite expressions, huge integers."""
    snake = yaml.safe_load((ROOT / "gaitplan" / "robots" / "snake7.yaml").read_text())
    snake.update(name="hostile-snake", mjcf=str(ROOT / "gaitplan" / "robots" / "snake7.xml"))
    network = {
        "kind": "phase-oscillator-network",
        "network": {
            "oscillators": [{"name": "o", "frequency_hz": "nu", "amplitude": 0.5}],
            "outputs": [{"actuator": f"j{k}", "oscillator": "o"} for k in range(1, 7)],
        },
    }
    many = {**network, "network": {**network["network"], "oscillators": [
        {"name": f"o{i}", "frequency_hz": 1.0, "amplitude": 0.5} for i in range(1000)
    ] + [{"name": "o", "frequency_hz": 1.0, "amplitude": 0.5}]}}  # fmt: skip

    def expression(text: str) -> dict:
        oscillator = {"name": "o", "frequency_hz": text, "amplitude": 0.5}
        return {**network, "network": {**network["network"], "oscillators": [oscillator]}}

    robots = {
        "r-timestep": {"model_edits": {"timestep_s": 1e-12}},
        "r-rest-settle": {"rest_settle_s": 3600.0},
        "r-starts": {"n_starts": 100, "settle_duration_s": 3600.0},
        "r-samples": {"settle_duration_s": 2.01},
        "r-measure": {"measure_duration_s": 0.04},
        "r-package-this": {"mjcf": {"package": "this", "resource": "x.xml"}},
        "r-package-os": {"mjcf": {"package": "os", "resource": "x.xml"}},
        "r-package-dotted": {"mjcf": {"package": "os.path", "resource": "x.xml"}},
        "r-oscillators": {"cpg": many},
        "r-nan": {"cpg": expression("nu * 1e999")},
        "r-power": {"cpg": expression("9 ** 9 ** 9")},
        "r-digits": {"cpg": expression("1" + "0" * 400)},
        "r-torque": {"drive": {"kind": "pd-on-torque-motors", "kp_N_m_rad": 1.0,
                               "kd_N_m_s_rad": 0.1, "torque_limit_N_m": 1e-300}},
    }  # fmt: skip
    for name, changes in robots.items():
        (d / f"{name}.yaml").write_text(yaml.safe_dump({**snake, **changes}))
    text = yaml.safe_dump(snake).replace("n_starts: 1", "n_starts: " + "9" * 5000)
    (d / "r-big-int.yaml").write_text(
        text if "n_starts" in text else text + "n_starts: " + "9" * 5000 + "\n"
    )


_LONG_JOBS = (
    (
        "compare",
        ["compare", "--methods", "mc", "--trials", "1", "--budget", "25", "--out", "{d}/c"],
    ),
    ("sample", ["sample", "--robot", "snake7", "-n", "4", "--out", "{d}/s"]),
    (
        "benchmark",
        ["benchmark", "{d}/goal8.yaml", "--control-sets", "random-cpg", "--out", "{d}/b"],
    ),
)


def _cases():
    """(id, argv with {d} for the hostile folder, expected fragment of the one-line message)."""
    s, lib = SCENARIO, LIBRARY
    return [
        # usage errors are input errors: exit 1, one line
        ("unknown-command", ["fly"], "no such command"),
        ("unknown-option", ["robots", "--colour"], "no such option"),
        ("extra-argument", ["evaluate", "--robot", "snake7", "extra"], "unexpected extra argument"),
        ("missing-argument", ["solve"], "missing argument"),
        # evaluate
        ("eval-robot", ["evaluate", "--robot", "snake9"], "snake9"),
        ("eval-robot-empty", ["evaluate", "--robot", ""], "robot"),
        # --robot PATH: a robot file that is not there, not a file, not YAML, not a robot file
        ("robot-file-missing", ["evaluate", "--robot", "{d}/none.yaml"], "no such file"),
        ("robot-file-dir", ["evaluate", "--robot", "{d}/dir/"], "directory"),
        ("robot-file-fifo", ["evaluate", "--robot", "{d}/fifo"], "FIFO"),
        ("robot-file-loop", ["evaluate", "--robot", "{d}/loop1"], "symbolic links"),
        ("robot-file-bomb", ["evaluate", "--robot", "{d}/bomb.yaml"], "alias"),
        ("robot-file-list", ["evaluate", "--robot", "{d}/list.yaml"], "mapping"),
        ("robot-file-scenario", ["evaluate", "--robot", s], "description is missing"),
        (
            "robot-file-utf16",
            ["sample", "--robot", "{d}/utf16.yaml", "-n", "5", "--out", "{d}/s"],
            "UTF-8",
        ),
        (
            "robot-file-build",
            ["build-library", "--robot", "{d}/deep.yaml", "--method", "mc", "--budget", "5"],
            "deep",
        ),
        ("show-robot-file", ["show", lib, "--robot", "{d}/none.yaml"], "no such file"),
        ("eval-params-text", ["evaluate", "--params", "nu=abc"], "--params"),
        ("eval-params-name", ["evaluate", "--params", "zz=1"], "zz"),
        ("eval-params-nan", ["evaluate", "--params", "nu=nan"], "finite"),
        ("eval-params-bounds", ["evaluate", "--params", "nu=1e300"], "nu"),
        ("eval-params-empty-item", ["evaluate", "--params", "nu=1,,"], "--params"),
        ("eval-seed-negative", ["evaluate", "--seed", "-1"], "--seed"),
        ("eval-seed-huge", ["evaluate", "--seed", str(2**63)], "--seed"),
        ("eval-seed-text", ["evaluate", "--seed", "abc"], "--seed"),
        # worlds (issue 19): every command that simulates takes --world
        ("world-preset", ["evaluate", "--world", "jupiter"], "neither a preset"),
        ("world-gravity", ["evaluate", "--world", "{d}/w-gravity.yaml"], "gravity must be"),
        ("world-friction", ["evaluate", "--world", "{d}/w-friction.yaml"], "friction.sliding"),
        ("world-amplitude", ["evaluate", "--world", "{d}/w-amplitude.yaml"], "amplitude_m"),
        ("world-wavelength", ["evaluate", "--world", "{d}/w-wavelength.yaml"], "wavelength_m"),
        ("world-file-preset", ["evaluate", "--world", "{d}/w-preset.yaml"], "gravity must be"),
        ("world-key", ["evaluate", "--world", "{d}/w-key.yaml"], "sky"),
        ("world-missing", ["evaluate", "--world", "{d}/missing.yaml"], "no such file"),
        (
            "world-sample",
            ["sample", "--robot", "snake7", "--world", "{d}/w-gravity.yaml", "--out", "{d}/s"],
            "gravity",
        ),
        ("world-scenario-mismatch", ["solve", "{d}/moon.yaml"], "--allow-world-mismatch"),
        # solve: paths
        ("solve-empty-path", ["solve", ""], "empty path"),
        ("solve-directory", ["solve", "{d}/dir"], "directory"),
        ("solve-missing", ["solve", "{d}/missing.yaml"], "no such file"),
        ("solve-fifo", ["solve", "{d}/fifo"], "FIFO"),
        ("solve-dev-zero", ["solve", "/dev/zero"], "device"),
        ("solve-symlink-loop", ["solve", "{d}/loop1"], "symbolic links"),
        ("solve-utf16", ["solve", "{d}/utf16.yaml"], "UTF-8"),
        ("solve-latin1", ["solve", "{d}/latin1.yaml"], "UTF-8"),
        ("solve-deep-yaml", ["solve", "{d}/deep.yaml"], "nested"),
        ("solve-alias-bomb", ["solve", "{d}/bomb.yaml"], "aliases"),
        ("solve-duplicate-keys", ["solve", "{d}/dupkeys.yaml"], "duplicate key"),
        ("solve-list", ["solve", "{d}/list.yaml"], "mapping"),
        ("solve-name-escape", ["solve", "{d}/escape.yaml"], "name"),
        ("solve-name-nul", ["solve", "{d}/nul.yaml"], "name"),
        ("solve-name-long", ["solve", "{d}/long.yaml"], "name"),
        # solve: numbers
        ("solve-time-nan", ["solve", s, "--time-limit", "nan"], "--time-limit"),
        ("solve-time-inf", ["solve", s, "--time-limit", "inf"], "--time-limit"),
        ("solve-time-huge", ["solve", s, "--time-limit", "1e308"], "--time-limit"),
        ("solve-time-zero", ["solve", s, "--time-limit", "0"], "--time-limit"),
        ("solve-weight-nan", ["solve", s, "--heuristic-weight", "nan"], "--heuristic-weight"),
        ("solve-heuristic-bogus", ["solve", s, "--heuristic", "manhattan"], "--heuristic"),
        ("solve-weight-small", ["solve", s, "--heuristic-weight", "0.5"], "--heuristic-weight"),
        ("solve-seed-huge", ["solve", s, "--seed", str(2**64)], "--seed"),
        (
            "solve-control-count",
            ["solve", s, "--control-set", "random-cpg", "--control-count", "99999999999"],
            "--control-count",
        ),
        ("solve-control-set-empty", ["solve", s, "--control-set", ""], "--control-set"),
        ("solve-control-set-bogus", ["solve", s, "--control-set", "bogus"], "--control-set"),
        ("solve-planner-empty", ["solve", s, "--planner", ""], "--planner"),
        ("solve-planner-bogus", ["solve", s, "--planner", "dijkstra"], "--planner"),
        ("solve-propagations", ["solve", s, "--max-propagations", "0"], "--max-propagations"),
        ("solve-propagation-kind", ["solve", s, "--propagation", "magic"], "--propagation"),
        # solve: outputs aimed at inputs or special files
        ("solve-out-is-library", ["solve", s, "--library", lib, "--out", lib], "input"),
        ("solve-rrd-is-library", ["solve", s, "--library", lib, "--rrd", lib], "input"),
        ("solve-out-is-scenario", ["solve", s, "--out", s], "input"),
        ("solve-out-is-rrd", ["solve", s, "--out", "{d}/x.json", "--rrd", "{d}/x.json"], "--rrd"),
        ("solve-out-fifo", ["solve", s, "--out", "{d}/fifo"], "FIFO"),
        ("solve-out-dev-null", ["solve", s, "--out", "/dev/null"], "device"),
        ("solve-out-directory", ["solve", s, "--out", "{d}/dir"], "directory"),
        ("solve-out-parent-file", ["solve", s, "--out", "{d}/a-file/x.json"], "not a directory"),
        ("solve-rrd-proc", ["solve", s, "--rrd", "/proc/gaitplan.rrd"], "--rrd"),
        ("solve-library-missing", ["solve", s, "--library", "{d}/missing.json"], "no such file"),
        ("solve-library-dir", ["solve", s, "--library", "{d}/dir"], "directory"),
        ("solve-library-empty", ["solve", s, "--library", "{d}/empty.json"], "JSON"),
        ("solve-library-deep", ["solve", s, "--library", "{d}/deep.json"], "nested"),
        ("solve-library-v-true", ["solve", s, "--library", "{d}/v-true.json"], "schema_version"),
        ("solve-library-v-float", ["solve", s, "--library", "{d}/v-float.json"], "schema_version"),
        # show
        ("show-missing", ["show", "{d}/missing.json"], "no such file"),
        ("show-fifo", ["show", "{d}/fifo"], "FIFO"),
        ("show-scenario", ["show", s], "JSON"),
        # export-mprim
        *[
            (f"mprim-{name}", ["export-mprim", lib, *args, "--out", "{d}/out.mprim"], message)
            for name, args, message in [
                ("resolution-zero", ["--resolution", "0", "--angles", "16"], "--resolution"),
                ("resolution-negative", ["--resolution", "-0.1", "--angles", "16"], "--resolution"),
                ("resolution-nan", ["--resolution", "nan", "--angles", "16"], "--resolution"),
                ("resolution-inf", ["--resolution", "inf", "--angles", "16"], "--resolution"),
                ("angles-zero", ["--angles", "0", "--resolution", "0.05"], "--angles"),
                ("angles-huge", ["--angles", "100000", "--resolution", "0.05"], "--angles"),
                ("angles-text", ["--angles", "many", "--resolution", "0.05"], "--angles"),
            ]
        ],
        (
            "mprim-out-is-library",
            ["export-mprim", lib, "--resolution", "0.05", "--angles", "8", "--out", lib],
            "input",
        ),
        (
            "mprim-library-missing",
            [
                "export-mprim",
                "{d}/missing.json",
                "--resolution",
                "0.05",
                "--angles",
                "8",
                "--out",
                "{d}/out.mprim",
            ],
            "no such file",
        ),
        (
            "mprim-library-v-true",
            [
                "export-mprim",
                "{d}/v-true.json",
                "--resolution",
                "0.05",
                "--angles",
                "8",
                "--out",
                "{d}/out.mprim",
            ],
            "schema_version",
        ),
        # --require-switches
        (
            "solve-require-switches",
            ["solve", s, "--library", "{d}/v1.json", "--require-switches"],
            "--require-switches",
        ),
        (
            "solve-require-switches-random",
            ["solve", s, "--control-set", "random-cpg", "--require-switches"],
            "--require-switches",
        ),
        (
            "bench-require-switches",
            [
                "benchmark",
                s,
                "--control-sets",
                "{d}/v1.json",
                "--out",
                "{d}/b",
                "--require-switches",
            ],
            "--require-switches",
        ),
        (
            "bench-require-switches-random",
            [
                "benchmark",
                s,
                "--control-sets",
                "random-torque",
                "--out",
                "{d}/b",
                "--require-switches",
            ],
            "--require-switches",
        ),
        # library add-switches
        *[
            (f"switches-{name}", ["library", "add-switches", *args], message)
            for name, args, message in [
                ("out-is-input", [lib, "--out", lib], "input"),
                ("missing", ["{d}/missing.json", "--out", "{d}/o.json"], "no such file"),
                ("v-true", ["{d}/v-true.json", "--out", "{d}/o.json"], "schema_version"),
                ("bad-table", ["{d}/bad-switch.json", "--out", "{d}/o.json"], "switch.transitions"),
                ("workers-zero", [lib, "--out", "{d}/o.json", "--workers", "0"], "--workers"),
                ("executor", [lib, "--out", "{d}/o.json", "--executor", "slurm"], "--executor"),
                ("out-dir", [lib, "--out", "{d}/dir"], "--out"),
                ("no-out", [lib], "--out"),
                ("robot", [lib, "--out", "{d}/o.json", "--robot", "snake9"], "snake9"),
            ]
        ],
        # view
        ("view-missing", ["view", "{d}/missing.rrd"], "no such file"),
        ("view-not-rrd-suffix", ["view", s], ".rrd"),
        ("view-not-rrd-content", ["view", "{d}/not-rrd.rrd"], "recording"),
        ("view-directory", ["view", "{d}/dir"], "directory"),
        # build-library
        ("build-method", ["build-library", "--method", "sgd", "--budget", "5"], "--method"),
        ("build-budget-zero", ["build-library", "--method", "mc", "--budget", "0"], "--budget"),
        (
            "build-budget-huge",
            ["build-library", "--method", "mc", "--budget", str(10**12)],
            "--budget",
        ),
        (
            "build-budget-float",
            ["build-library", "--method", "mc", "--budget", "1e308"],
            "--budget",
        ),
        (
            "build-workers-zero",
            ["build-library", "--method", "mc", "--budget", "5", "--workers", "0"],
            "--workers",
        ),
        (
            "build-workers-huge",
            ["build-library", "--method", "mc", "--budget", "5", "--workers", "100000"],
            "--workers",
        ),
        (
            "build-seed-negative",
            ["build-library", "--method", "mc", "--budget", "5", "--seed", "-1"],
            "--seed",
        ),
        ("build-resume-missing", ["build-library", "--resume", "{d}/missing"], "--resume"),
        ("build-resume-file", ["build-library", "--resume", "{d}/a-file"], "--resume"),
        (
            "build-run-dir-file",
            ["build-library", "--method", "mc", "--budget", "5", "--run-dir", "{d}/a-file"],
            "--run-dir",
        ),
        (
            "build-out-is-library",
            [
                "build-library",
                "--method",
                "mc",
                "--budget",
                "5",
                "--run-dir",
                "{d}/r1",
                "--out",
                "{d}/dir",
            ],
            "--out",
        ),
        (
            "build-executor",
            ["build-library", "--method", "mc", "--budget", "5", "--executor", "slurm"],
            "--executor",
        ),
        (
            "build-address-without-ray",
            ["build-library", "--method", "mc", "--budget", "5", "--address", "10.0.0.1:6379"],
            "--address",
        ),
        # --executor / --address on the long jobs (issue 22)
        *(
            (f"{name}-address-without-ray", [*argv, "--address", "10.0.0.1:6379"], "--address")
            for name, argv in _LONG_JOBS
        ),
        *(
            (
                f"{name}-address-unreachable",
                [*argv, "--executor", "ray", "--address", "127.0.0.1:1"],
                "no ray head reachable",
            )
            for name, argv in _LONG_JOBS
        ),
        *(
            (f"{name}-executor-bogus", [*argv, "--executor", "slurm"], "--executor")
            for name, argv in _LONG_JOBS
        ),
        (
            "build-robot",
            ["build-library", "--robot", "snake9", "--method", "mc", "--budget", "5"],
            "snake9",
        ),
        # compare
        (
            "compare-methods-empty",
            ["compare", "--robot", "snake7", "--budget", "50", "--methods", "", "--out", "{d}/c"],
            "--methods",
        ),
        (
            "compare-methods-bogus",
            [
                "compare",
                "--robot",
                "snake7",
                "--budget",
                "50",
                "--methods",
                "mc,sgd",
                "--out",
                "{d}/c",
            ],
            "sgd",
        ),
        (
            "compare-trials-zero",
            ["compare", "--robot", "snake7", "--budget", "50", "--trials", "0", "--out", "{d}/c"],
            "--trials",
        ),
        (
            "compare-first-trial-past-trials",
            [
                "compare",
                "--robot",
                "snake7",
                "--budget",
                "50",
                "--trials",
                "2",
                "--first-trial",
                "2",
                "--out",
                "{d}/c",
            ],
            "--first-trial",
        ),
        (
            "compare-budget-huge",
            ["compare", "--robot", "snake7", "--budget", str(10**12), "--out", "{d}/c"],
            "--budget",
        ),
        (
            "compare-out-file",
            [
                "compare",
                "--robot",
                "snake7",
                "--budget",
                "50",
                "--methods",
                "mc",
                "--out",
                "{d}/a-file",
            ],
            "--out",
        ),
        # sample
        ("sample-n-zero", ["sample", "--robot", "snake7", "-n", "0", "--out", "{d}/s"], "-n"),
        (
            "sample-n-huge",
            ["sample", "--robot", "snake7", "-n", str(10**12), "--out", "{d}/s"],
            "-n",
        ),
        ("sample-n-text", ["sample", "--robot", "snake7", "-n", "many", "--out", "{d}/s"], "-n"),
        (
            "sample-workers-zero",
            ["sample", "--robot", "snake7", "-n", "5", "--workers", "0", "--out", "{d}/s"],
            "--workers",
        ),
        (
            "sample-out-file",
            ["sample", "--robot", "snake7", "-n", "5", "--out", "{d}/a-file"],
            "--out",
        ),
        # benchmark
        (
            "bench-no-scenarios",
            ["benchmark", "--control-sets", lib, "--out", "{d}/b"],
            "missing argument",
        ),
        (
            "bench-sets-empty",
            ["benchmark", s, "--control-sets", "", "--out", "{d}/b"],
            "--control-sets",
        ),
        (
            "bench-planners-empty",
            ["benchmark", s, "--control-sets", lib, "--planners", "", "--out", "{d}/b"],
            "--planners",
        ),
        (
            "bench-planners-bogus",
            ["benchmark", s, "--control-sets", lib, "--planners", "x", "--out", "{d}/b"],
            "--planners",
        ),
        (
            "bench-runs-huge",
            [
                "benchmark",
                s,
                "--control-sets",
                "random-cpg",
                "--runs",
                str(10**9),
                "--out",
                "{d}/b",
            ],
            "--runs",
        ),
        (
            "bench-time-nan",
            ["benchmark", s, "--control-sets", lib, "--time-limit", "nan", "--out", "{d}/b"],
            "--time-limit",
        ),
        ("bench-out-file", ["benchmark", s, "--control-sets", lib, "--out", "{d}/a-file"], "--out"),
        (
            "bench-scenario-missing",
            ["benchmark", "{d}/missing.yaml", "--control-sets", lib, "--out", "{d}/b"],
            "no such file",
        ),
        *(  # mismatch: an Earth library in a benchmark on the Moon, refused before any run
            (
                f"bench-world-{name}",
                ["benchmark", s, "--control-sets", lib, "--world", world, "--out", "{d}/b"],
                fragment,
            )
            for name, world, fragment in (
                ("preset", "jupiter", "--world"),
                ("key", "{d}/w-key.yaml", "sky"),
                ("mismatch", "moon", "learned in world"),
            )
        ),  # fmt: skip
        # issue 35: robot files asking for unbounded work, naming modules, non-finite numbers
        *(
            (f"robot-{name}", ["evaluate", "--robot", f"{{d}}/r-{name}.yaml"], fragment)
            for name, fragment in (
                ("timestep", "over the limit of 100,000"),
                ("rest-settle", "rest_settle_s / the model's timestep"),
                ("starts", "over the limit of 100,000"),
                ("samples", "whole number of samples"),
                ("measure", "at least primitive_duration_s"),
                ("package-this", "mjcf.package 'this' is not importable"),
                ("package-os", "mjcf.package 'os' is not importable"),
                ("package-dotted", "mjcf.package 'os.path' is not importable"),
                ("oscillators", "at most 256 items"),
                ("nan", "constant must be a finite float"),
                ("power", "not a finite number"),
                ("digits", "constant must be a finite float"),
                ("torque", "is a position servo, not a torque motor"),
                ("big-int", "4300 digits"),
            )
        ),
        ("robot-passwd", ["evaluate", "--robot", "/etc/passwd"], "must be a mapping, got a str"),
        ("eval-params-twice", ["evaluate", "--params", "nu=1,nu=2"], "nu is given twice"),
        ("solve-obstacles", ["solve", "{d}/crowded.yaml"], "at most 2000 items"),
        (
            "sample-garbage-run-json",
            ["sample", "--robot", "snake7", "-n", "2", "--out", "{d}/garbage"],
            "not valid JSON",
        ),
        *(
            (
                f"mprim-resolution-{name}",
                [
                    "export-mprim",
                    lib,
                    "--resolution",
                    value,
                    "--angles",
                    "8",
                    "--out",
                    "{d}/o.mprim",
                ],
                "--resolution",
            )
            for name, value in (
                ("tiny", "1e-9"),
                ("denormal", "5e-324"),
                ("digits", "0.0123456789"),
            )
        ),
        *(
            (
                f"build-address-{name}",
                [
                    "build-library",
                    "--method",
                    "mc",
                    "--budget",
                    "5",
                    "--executor",
                    "ray",
                    "--address",
                    value,
                ],
                "--address must be auto, HOST:PORT",
            )
            for name, value in (("empty", ""), ("port-text", "localhost:abc"), ("port-zero", "h:0"))
        ),  # fmt: skip
        # after the build and compare cases, which pay for those commands' imports
        (
            "world-build",
            [
                "build-library",
                "--method",
                "mc",
                "--budget",
                "5",
                "--world",
                "{d}/w-key.yaml",
                "--run-dir",
                "{d}/run",
            ],
            "--world",
        ),
        (
            "world-compare",
            ["compare", "--budget", "25", "--world", "mercury", "--out", "{d}/c"],
            "--world",
        ),
    ]


def _digest(paths) -> dict[str, str]:
    return {p: hashlib.sha256(Path(p).read_bytes()).hexdigest() for p in paths}


class _Timeout(Exception):
    pass


def _alarm(signum, frame):
    raise _Timeout


@pytest.mark.slow
@pytest.mark.parametrize("argv, fragment", [c[1:] for c in _cases()], ids=[c[0] for c in _cases()])
def test_hostile_input_is_one_line_and_exit_1(files, argv, fragment):
    argv = [a.replace("{d}", str(files)) for a in argv]
    shipped = (ROOT / "libraries" / "snake7_boknn.json").read_bytes()
    (files / "snake7_boknn.json").write_bytes(shipped)  # fresh copy: one case cannot break the next
    inputs = [str(files / "goal8.yaml"), str(files / "snake7_boknn.json")]
    before = _digest(inputs)
    previous = signal.signal(signal.SIGALRM, _alarm)
    signal.alarm(SECONDS_PER_CASE)
    try:
        result = CliRunner().invoke(main, argv)
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, previous)
    assert not isinstance(result.exception, _Timeout), f"took over {SECONDS_PER_CASE} s"
    lines = result.stderr.strip().splitlines()
    assert result.exit_code == 1, (result.exit_code, result.output, result.exception)
    assert len(lines) == 1, lines
    assert lines[0].startswith("error: ") and "Traceback" not in result.output
    assert fragment.lower() in lines[0].lower(), lines[0]
    assert _digest(inputs) == before
    assert (files / "fifo").exists() and not (files / "fifo").is_file()


NO_RAY = """
import sys
sys.modules["ray"] = None  # `import ray` fails as on a machine without it
from gaitplan.cli import main
main(sys.argv[1:], prog_name="gaitplan")
"""


@pytest.mark.slow
@pytest.mark.parametrize("name, argv", _LONG_JOBS, ids=[n for n, _ in _LONG_JOBS])
def test_executor_ray_without_ray_is_one_line_and_exit_1(tmp_path, name, argv):
    import subprocess
    import sys

    (tmp_path / "goal8.yaml").write_text((ROOT / "scenarios" / "goal8.yaml").read_text())
    argv = [a.replace("{d}", str(tmp_path)) for a in argv] + ["--executor", "ray"]
    done = subprocess.run(
        [sys.executable, "-c", NO_RAY, *argv], capture_output=True, text=True, timeout=60
    )
    lines = done.stderr.strip().splitlines()
    assert done.returncode == 1, done.stderr
    assert len(lines) == 1 and lines[0].startswith("error: "), lines
    assert "needs Ray" in lines[0] and "--executor" in lines[0]
    assert not (tmp_path / name[0]).exists()  # refused before any output folder
