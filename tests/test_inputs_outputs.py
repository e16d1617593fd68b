"""Issue 35: every file a command reads is an input no output may replace; no write follows a
link; outputs never land on a command's other outputs; a robot file imports no module; the work a
file may ask for is bounded. Each refusal is one line on stderr, exit 1, before any work, with
every file in the folder unchanged."""

from __future__ import annotations

import hashlib
import os
from pathlib import Path

import pytest
import yaml
from click.testing import CliRunner

from gaitplan.cli import main
from gaitplan.errors import InputError
from gaitplan.robots.file import load_robot_file

ROOT = Path(__file__).resolve().parents[1]
SNAKE = ROOT / "gaitplan" / "robots" / "snake7.yaml"


def fast_robot(folder: Path, **changes) -> Path:
    """A copy of snake7 with short evaluations whose MJCF (M.xml) includes parts/snake.xml
    (named after its folder: a process registers one robot per name)."""
    raw = yaml.safe_load(SNAKE.read_text())
    name = "snake-" + hashlib.sha256(str(folder).encode()).hexdigest()[:12]
    raw.update(name=name, mjcf="M.xml", settle_duration_s=0.2, measure_duration_s=1.0)
    raw.update(primitive_duration_s=0.5, short_primitive_durations_s=[0.24], rest_settle_s=0.1)
    raw.update(changes)
    (folder / "parts").mkdir(exist_ok=True)
    (folder / "parts" / "snake.xml").write_text((SNAKE.parent / "snake7.xml").read_text())
    (folder / "M.xml").write_text('<mujoco>\n  <include file="parts/snake.xml"/>\n</mujoco>\n')
    path = folder / "R.yaml"
    path.write_text(yaml.safe_dump(raw))
    return path


@pytest.fixture()
def folder(tmp_path):
    """A robot file, its MJCF and include, a world file, a scenario using both, a library."""
    fast_robot(tmp_path)
    (tmp_path / "W.yaml").write_text("gravity: earth\nfriction: {sliding: 0.8}\n")
    (tmp_path / "L.json").write_bytes((ROOT / "libraries" / "snake7_boknn.json").read_bytes())
    scenario = (ROOT / "scenarios" / "goal8.yaml").read_text()
    scenario = scenario.replace("../libraries/snake7_boknn.json", "L.json")
    (tmp_path / "S.yaml").write_text(scenario + "world: W.yaml\n")
    (tmp_path / "SR.yaml").write_text(scenario.replace("robot: snake7", "robot: R.yaml"))
    return tmp_path


def _digests(folder: Path) -> dict[str, str]:
    return {
        str(p.relative_to(folder)): hashlib.sha256(p.read_bytes()).hexdigest()
        for p in sorted(folder.rglob("*"))
        if p.is_file() and not p.is_symlink()
    }


def _refused(folder: Path, argv: list[str], fragment: str) -> None:
    before = _digests(folder)
    entries = sorted(p.name for p in folder.iterdir())
    cwd = os.getcwd()
    os.chdir(folder)
    try:
        result = CliRunner().invoke(main, argv)
    finally:
        os.chdir(cwd)
    lines = result.stderr.strip().splitlines()
    assert result.exit_code == 1, (result.exit_code, result.output, result.exception)
    assert len(lines) == 1 and lines[0].startswith("error: "), lines
    assert fragment in lines[0], lines[0]
    assert _digests(folder) == before
    assert sorted(p.name for p in folder.iterdir()) == entries  # nothing new: no run dir


BUILD = ["build-library", "--robot", "R.yaml", "--method", "mc", "--budget", "2", "--quiet"]

INPUT_AS_OUTPUT = [  # every input kind, aimed at by an output of the commands that read it
    ("build-out-world", [*BUILD, "--world", "W.yaml", "--out", "W.yaml"], "--out W.yaml"),
    ("build-out-robot", [*BUILD, "--out", "R.yaml"], "--out R.yaml"),
    ("build-out-mjcf", [*BUILD, "--out", "M.xml"], "--out M.xml"),
    ("build-out-include", [*BUILD, "--out", "parts/snake.xml"], "--out parts/snake.xml"),
    ("build-archive-robot", [*BUILD, "--archive-out", "R.yaml"], "--archive-out R.yaml"),
    ("build-archive-mjcf", [*BUILD, "--archive-out", "M.xml"], "--archive-out M.xml"),
    (
        "build-archive-run",
        [*BUILD, "--run-dir", "run", "--archive-out", "run/best_per_bin.csv"],
        "--archive-out run/best_per_bin.csv",
    ),
    (
        "switches-out-robot",
        ["library", "add-switches", "L.json", "--robot", "R.yaml", "--out", "R.yaml"],
        "--out R.yaml",
    ),
    (
        "switches-out-include",
        ["library", "add-switches", "L.json", "--robot", "R.yaml", "--out", "parts/snake.xml"],
        "--out parts/snake.xml",
    ),
    ("solve-out-world", ["solve", "S.yaml", "--out", "W.yaml"], "--out W.yaml"),
    ("solve-rrd-world", ["solve", "S.yaml", "--rrd", "W.yaml"], "--rrd W.yaml"),
    ("solve-out-robot", ["solve", "SR.yaml", "--out", "R.yaml"], "--out R.yaml"),
    ("solve-rrd-mjcf", ["solve", "SR.yaml", "--rrd", "M.xml"], "--rrd M.xml"),
    ("solve-out-library", ["solve", "S.yaml", "--out", "L.json"], "--out L.json"),
    ("solve-rrd-scenario", ["solve", "S.yaml", "--rrd", "S.yaml"], "--rrd S.yaml"),
    (
        "mprim-out-library",
        ["export-mprim", "L.json", "--resolution", "0.05", "--angles", "8", "--out", "L.json"],
        "--out L.json",
    ),
    (
        "sample-out-robot",  # the robot file as a member of the output folder
        ["sample", "--robot", "parts/../R.yaml", "-n", "2", "--out", "parts/.."],
        "is an input",
    ),
]


@pytest.mark.parametrize(
    "argv, fragment", [c[1:] for c in INPUT_AS_OUTPUT], ids=[c[0] for c in INPUT_AS_OUTPUT]
)
def test_no_output_replaces_an_input(folder, argv, fragment):
    if argv[0] == "sample":  # a folder whose summary.md is the robot file (a hard link)
        os.link(folder / "R.yaml", folder / "summary.md")
    _refused(folder, argv, fragment)


OUTPUT_ON_OUTPUT = ["run.sqlite", "run.sqlite-wal", "run.lock", "best_per_bin.csv"]


@pytest.mark.parametrize("member", OUTPUT_ON_OUTPUT)
def test_the_library_is_not_written_over_the_run_directory_s_own_files(folder, member):
    _refused(folder, [*BUILD, "--run-dir", "run", "--out", f"run/{member}"], f"--out run/{member}")


def test_a_symlinked_lock_is_refused_and_its_target_kept(folder):
    victim = folder / "victim.txt"
    victim.write_text("precious\n")
    (folder / "run").mkdir()
    (folder / "run" / "run.lock").symlink_to(victim)
    _refused(folder, [*BUILD, "--run-dir", "run"], "symbolic link")
    assert victim.read_text() == "precious\n" and os.listdir(folder / "run") == ["run.lock"]


@pytest.mark.slow
def test_symlinked_sample_outputs_are_replaced_never_followed(folder):
    victim = folder / "victim.txt"
    victim.write_text("precious\n")
    (folder / "s").mkdir()
    for name in ("summary.md", "summary.json", "scatter.png"):
        (folder / "s" / name).symlink_to(victim)
    cwd = os.getcwd()
    os.chdir(folder)
    try:
        result = CliRunner().invoke(
            main, ["sample", "--robot", "R.yaml", "-n", "2", "--workers", "1", "--out", "s"]
        )
    finally:
        os.chdir(cwd)
    assert result.exit_code == 0, result.output
    assert victim.read_text() == "precious\n"
    for name in ("summary.md", "summary.json", "scatter.png"):
        assert not (folder / "s" / name).is_symlink() and (folder / "s" / name).stat().st_size
    assert "MUJOCO_LOG.TXT" not in os.listdir(folder)


@pytest.mark.parametrize("name", ["samples.csv", "summary.json", "run.json"])
def test_a_fifo_in_an_output_folder_is_refused_without_blocking(folder, name):
    (folder / "s").mkdir()
    os.mkfifo(folder / "s" / name)
    _refused(folder, ["sample", "--robot", "R.yaml", "-n", "2", "--out", "s"], "FIFO")


# ---------------------------------------------------------------- mjcf.package


@pytest.mark.parametrize(
    "package, fragment",
    [
        ("this", "is not importable"),
        ("os", "is not importable"),
        ("os.path", "is not importable"),
        ("marker_pkg", "is not importable"),  # on sys.path, but no installed distribution's
        ("gymnasium..envs", "not a Python package name"),
    ],
)
def test_mjcf_package_is_located_without_importing_it(
    tmp_path, monkeypatch, capfd, package, fragment
):
    pkg = tmp_path / "marker_pkg"
    pkg.mkdir()
    (pkg / "__init__.py").write_text(f"open({str(tmp_path / 'imported')!r}, 'w').close()\n")
    (pkg / "m.xml").write_text((SNAKE.parent / "snake7.xml").read_text())
    monkeypatch.syspath_prepend(str(tmp_path))
    path = fast_robot(tmp_path, mjcf={"package": package, "resource": "m.xml"})
    with pytest.raises(InputError, match=fragment) as exc:
        load_robot_file(path)
    assert "\n" not in str(exc.value)
    assert not (tmp_path / "imported").exists()
    assert capfd.readouterr().out == ""  # `this` would print the Zen of Python


def test_a_package_resource_may_not_leave_the_package(tmp_path):
    path = fast_robot(tmp_path, mjcf={"package": "gymnasium", "resource": "../yaml/__init__.py"})
    with pytest.raises(InputError, match="relative path inside the package"):
        load_robot_file(path)


# ---------------------------------------------------------------- MJCF includes and meshes


def test_an_mjcf_s_includes_and_meshes_resolve_relative_to_it_from_any_folder(
    tmp_path, monkeypatch
):
    robot = tmp_path / "robot"
    robot.mkdir()
    path = fast_robot(robot)
    obj = "v 0 0 0\nv 0.01 0 0\nv 0 0.01 0\nv 0 0 0.01\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n"
    (robot / "parts" / "tip.obj").write_text(obj)
    (robot / "M.xml").write_text(
        '<mujoco>\n  <compiler meshdir="parts"/>\n  <asset><mesh name="tip" file="tip.obj"/></asset>\n'
        '  <include file="parts/snake.xml"/>\n</mujoco>\n'
    )
    elsewhere = tmp_path / "elsewhere"
    (elsewhere / "parts").mkdir(parents=True)
    (elsewhere / "parts" / "snake.xml").write_text("<mujoco><worldbody/></mujoco>\n")  # a decoy
    monkeypatch.chdir(elsewhere)
    spec = load_robot_file(path)
    model = spec.load_model()
    assert model.nmesh == 1 and model.nu == 6  # the snake's own include, not the decoy
    from gaitplan.arguments import robot_files

    names = {p.name for p in robot_files(spec)}
    assert {"R.yaml", "M.xml", "snake.xml", "tip.obj"} <= names


# ---------------------------------------------------------------- bounds on the work a file asks


@pytest.mark.parametrize(
    "changes, fragment",
    [
        ({"model_edits": {"timestep_s": 1e-6}}, "over the limit of 100,000"),
        ({"n_starts": 100, "settle_duration_s": 3600.0}, "over the limit of 100,000"),
        ({"rest_settle_s": 3600.0}, "rest_settle_s / the model's timestep"),
        ({"settle_duration_s": 2.01}, "whole number of samples"),
        ({"measure_duration_s": 0.04}, "at least primitive_duration_s + 0.5 s"),
        ({"yaw_rate_bin_edges_deg_s": list(range(1001))}, "must have at most 1000 items"),
    ],
    ids=["timestep", "starts-x-settle", "rest-settle", "samples", "measure-short", "bins"],
)
def test_a_robot_file_s_work_is_bounded_and_the_bound_said(tmp_path, changes, fragment):
    with pytest.raises(InputError, match=fragment.replace("+", r"\+").replace(".", r"\.")):
        load_robot_file(fast_robot(tmp_path, **changes))


def _network(n_oscillators: int, n_couplings: int, frequency="nu") -> dict:
    names = [f"o{i}" for i in range(n_oscillators)]
    return {
        "kind": "phase-oscillator-network",
        "network": {
            "oscillators": [
                {"name": n, "frequency_hz": frequency, "amplitude": 0.5} for n in names
            ],
            "couplings": [
                {
                    "a": names[i % n_oscillators],
                    "b": names[(i + 1) % n_oscillators],
                    "phase_bias_rad": 0.5,
                }
                for i in range(n_couplings)
            ],
            "outputs": [
                {"actuator": f"j{k}", "oscillator": names[k % n_oscillators]} for k in range(1, 7)
            ],
        },
    }


@pytest.mark.parametrize(
    "cpg, fragment",
    [
        (_network(257, 0), "cpg.network.oscillators must have at most 256 items"),
        (_network(8, 4097), "cpg.network.couplings must have at most 4096 items"),
        (_network(8, 0, "1" + "0" * 400), "a constant must be a finite float"),
        (_network(8, 0, "9 ** 9 ** 9"), "not a finite number at the parameters' bounds"),
        (_network(8, 0, "1e999"), "a constant must be a finite float"),
        (_network(8, 0, "nu / (nu - 1)"), "not a finite number"),  # nu = 1 is the default
    ],
    ids=["oscillators", "couplings", "400-digits", "power-tower", "inf", "division-by-zero"],
)
def test_a_cpg_network_s_size_and_expressions_are_bounded(tmp_path, cpg, fragment):
    with pytest.raises(InputError, match=fragment.replace("*", r"\*")) as exc:
        load_robot_file(fast_robot(tmp_path, cpg=cpg))
    assert "\n" not in str(exc.value)


def test_huge_yaml_integers_and_files_are_one_line(tmp_path):
    from gaitplan.files import MAX_YAML_BYTES, load_yaml

    (tmp_path / "digits.yaml").write_text("seed: " + "9" * 5000 + "\n")
    (tmp_path / "big.yaml").write_text("edges: [" + ", ".join(["1"] * MAX_YAML_BYTES) + "]\n")
    for name, fragment in (("digits.yaml", "4300 digits"), ("big.yaml", "over the limit")):
        with pytest.raises(InputError, match=fragment):
            load_yaml(tmp_path / name)


def test_a_non_mapping_file_is_named_by_type_never_quoted(tmp_path):
    secret = tmp_path / "passwd"
    secret.write_text("root:x:0:0:root:/root:/bin/bash\n")
    with pytest.raises(InputError) as exc:
        load_robot_file(secret)
    assert "root:x" not in str(exc.value) and "must be a mapping, got a str" in str(exc.value)


# ---------------------------------------------------------------- MuJoCo's log


def test_mujoco_warnings_print_nothing_and_write_no_log(tmp_path, monkeypatch, capfd):
    import mujoco

    import gaitplan.worlds  # noqa: F401 - routes MuJoCo's warnings
    from gaitplan.mujoco_log import last_warning

    monkeypatch.chdir(tmp_path)
    model = mujoco.MjModel.from_xml_string(
        '<mujoco><worldbody><body><joint name="j"/><geom type="capsule" size=".1" '
        'fromto="0 0 0 1 0 0"/></body></worldbody><actuator><motor joint="j"/></actuator></mujoco>'
    )
    data = mujoco.MjData(model)
    data.ctrl[:] = 1e30  # MuJoCo warns: Nan, Inf or huge value in CTRL
    mujoco.mj_step(model, data)
    captured = capfd.readouterr()
    assert "WARNING" not in captured.out + captured.err
    assert os.listdir(tmp_path) == [] and "CTRL" in last_warning()


def test_a_bar_never_shown_prints_nothing(capfd):
    from gaitplan.cli_options import LazyProgress
    from gaitplan.learn.progress import RichProgress

    with LazyProgress(), RichProgress():
        pass
    assert capfd.readouterr().err == ""


def test_a_robot_without_a_floor_geom_runs_on_the_moon_and_is_refused_friction_at_the_door(
    folder,
):
    include = folder / "parts" / "snake.xml"
    include.write_text(include.read_text().replace('name="floor"', 'name="ground"'))
    cwd = os.getcwd()
    os.chdir(folder)
    try:
        moon = CliRunner().invoke(main, ["evaluate", "--robot", "R.yaml", "--world", "moon"])
    finally:
        os.chdir(cwd)
    assert moon.exit_code == 0 and "m/s" in moon.output, moon.output  # gravity needs no floor
    _refused(folder, [*BUILD, "--world", "W.yaml", "--run-dir", "run"], "no geom named 'floor'")


@pytest.mark.slow
def test_solve_replaces_a_symlinked_default_recording_never_its_target(folder):
    victim = folder / "victim.txt"
    victim.write_text("precious\n")
    (folder / "runs" / "goal8").mkdir(parents=True)
    (folder / "runs" / "goal8" / "astar.rrd").symlink_to(victim)
    earth = (folder / "S.yaml").read_text().replace("world: W.yaml\n", "")
    (folder / "S0.yaml").write_text(earth)
    cwd = os.getcwd()
    os.chdir(folder)
    try:
        result = CliRunner().invoke(main, ["solve", "S0.yaml", "--time-limit", "60"])
    finally:
        os.chdir(cwd)
    assert result.exit_code in (0, 2), result.output
    recording = folder / "runs" / "goal8" / "astar.rrd"
    assert not recording.is_symlink() and recording.read_bytes()[:4] == b"RRF2"
    assert victim.read_text() == "precious\n"
