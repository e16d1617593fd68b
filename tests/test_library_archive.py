"""The builder's archive beside a library: a real build writes every evaluated gait, the
library's gaits appear in it with the same numbers, and a bad archive file is one line."""

from __future__ import annotations

import json
import os
from pathlib import Path

import pytest
from click.testing import CliRunner

from gaitplan import LibraryFormatError
from gaitplan.cli import main
from gaitplan.library import load_library
from gaitplan.library.archive import load_archive

BUDGET = 16


@pytest.fixture(scope="module")
def build(tmp_path_factory):
    """A 16-evaluation BOkNN build of snake7 (one worker, no switch table) with --archive-out."""
    d = tmp_path_factory.mktemp("archive")
    args = ["build-library", "--robot", "snake7", "--method", "boknn", "--budget", str(BUDGET),
            "--workers", "1", "--seed", "1", "--no-switches", "--quiet", "--run-dir",
            str(d / "run"), "--out", str(d / "lib.json"), "--archive-out", str(d / "archive.json")]  # fmt: skip
    result = CliRunner().invoke(main, args)
    assert result.exit_code == 0, result.output
    assert f"wrote the archive of every evaluated gait to {d / 'archive.json'}" in result.output
    return d


@pytest.mark.slow
def test_a_build_archives_every_evaluation_and_its_library_gaits(build, snake7):
    archive = load_archive(build / "archive.json", snake7)
    library = load_library(build / "lib.json", snake7)
    assert len(archive) == BUDGET and sorted(archive.eval_index) == list(range(BUDGET))
    assert archive.provenance.method == "boknn" and archive.provenance.evaluations_used == BUDGET
    assert archive.params().shape == (BUDGET, snake7.n_params)
    assert archive.motion().shape == (BUDGET, 3)
    rows = archive.rows_of(library)
    assert len(library.gaits) >= 2 and len(rows) == len(library.gaits)
    for row, gait in zip(rows, library.gaits):
        seen = archive.outcomes[row]
        assert seen.transition == gait.transition  # dx m, dy m, dθ rad and cov, to the bit
        assert seen.bin == gait.bin and seen.stable
        # the library's gait is the fastest stable gait the archive holds in its bin
        rivals = [o for o in archive.outcomes if o.stable and o.bin == gait.bin]
        assert gait.forward_velocity_m_s == max(o.forward_velocity_m_s for o in rivals)
    discarded = [o for o in archive.outcomes if not o.stable or o.bin is None]
    assert discarded  # the archive keeps what the library left out
    for o in archive.outcomes:  # stability as the robot defines it
        if o.stable:
            assert o.forward_velocity_m_s >= snake7.stability.min_forward_velocity_m_s
            assert snake7.bin_of(o.yaw_rate_deg_s) == o.bin


@pytest.mark.slow
def test_export_from_the_run_dir_gives_the_same_archive(build, tmp_path):
    out = tmp_path / "again.json"
    result = CliRunner().invoke(
        main, ["library", "export-archive", str(build / "run"), "--out", str(out)]
    )
    assert result.exit_code == 0, result.output
    assert f"wrote {out}: {BUDGET} evaluated gaits" in result.output
    exported, written = load_archive(out), load_archive(build / "archive.json")
    assert (exported.eval_index, exported.outcomes) == (written.eval_index, written.outcomes)
    assert exported.robot == written.robot and exported.model_hash == written.model_hash
    assert not list(tmp_path.glob(".*tmp*"))  # the atomic write left no temp file


@pytest.mark.slow
def test_a_resumed_build_writes_the_same_archive(build, tmp_path):
    """A finished run resumed with --archive-out replays its store: the same archive, and its
    library's gaits unchanged."""
    before = load_library(build / "lib.json")
    result = CliRunner().invoke(
        main,
        ["build-library", "--resume", str(build / "run"), "--no-switches", "--quiet",
         "--archive-out", str(tmp_path / "resumed.json")],
    )  # fmt: skip
    assert result.exit_code == 0, result.output
    resumed, first = load_archive(tmp_path / "resumed.json"), load_archive(build / "archive.json")
    assert (resumed.eval_index, resumed.outcomes) == (first.eval_index, first.outcomes)
    assert resumed.provenance.wall_time_s >= first.provenance.wall_time_s  # the session adds
    assert load_library(build / "lib.json").gaits == before.gaits


def test_an_archive_of_no_gaits_round_trips(tmp_path, snake7):
    from gaitplan.library import GaitArchive, Provenance

    empty = GaitArchive.for_robot(snake7, [], [], Provenance("mc", 0, 5, 0, 0.0, "0.1.0"), None)
    empty.save(tmp_path / "empty.json")
    loaded = load_archive(tmp_path / "empty.json")
    assert loaded == empty and loaded.params().shape == (0, snake7.n_params)
    assert loaded.motion().shape == (0, 3) and len(loaded) == 0


@pytest.mark.slow
@pytest.mark.parametrize(
    "target, fragment",
    [
        ("lib.json", "--out {d}/lib.json: is an input or another output of this command"),
        ("run/run.sqlite", "is an input"),
        ("run", "expected a regular file to write, got a directory"),
    ],
)
def test_export_never_writes_over_the_run(build, target, fragment):
    before = _contents(build)
    result = CliRunner().invoke(
        main, ["library", "export-archive", str(build / "run"), "--out", str(build / target)]
    )
    assert result.exit_code == 1
    line = result.output.strip()
    assert "\n" not in line and line.startswith("error: ")
    assert fragment.format(d=build) in line
    assert _contents(build) == before


def _contents(folder):
    """Every file's bytes but the run's lock (whose text names the process holding it)."""
    return {p: p.read_bytes() for p in folder.rglob("*") if p.is_file() and p.name != "run.lock"}


def test_archive_out_over_the_library_is_refused_before_any_work(tmp_path):
    args = ["build-library", "--robot", "snake7", "--method", "mc", "--budget", "2", "--quiet",
            "--run-dir", str(tmp_path / "run"), "--out", str(tmp_path / "lib.json"),
            "--archive-out", str(tmp_path / "lib.json")]  # fmt: skip
    result = CliRunner().invoke(main, args)
    assert result.exit_code == 1
    assert result.output.strip() == (
        f"error: --archive-out {tmp_path / 'lib.json'}: is an input or another output of this "
        "command"
    )
    assert os.listdir(tmp_path) == []  # no run directory, no library


def test_export_of_a_folder_without_a_run_is_one_line(tmp_path):
    result = CliRunner().invoke(
        main, ["library", "export-archive", str(tmp_path), "--out", str(tmp_path / "a.json")]
    )
    assert result.exit_code == 1
    assert result.output.strip() == (
        f"error: RUN_DIR {tmp_path}: no build run in it (no run.sqlite)"
    )
    assert os.listdir(tmp_path) == []


def _mutations():
    def cov(d, k, value):
        d["gaits"]["cov"][k] = value

    return [
        (lambda d: d.update(archive_schema_version=2), "archive_schema_version must be 1, got 2"),
        (lambda d: d.update(archive_schema_version="1"), "archive_schema_version must be 1"),
        (lambda d: d["gaits"].pop("dx_m"), "gaits.dx_m is missing"),
        (lambda d: d["gaits"]["dy_m"].pop(), f"gaits.dy_m must be {BUDGET} entries (n_gaits)"),
        (lambda d: d.update(n_gaits=3), "gaits.eval_index must be 3 entries (n_gaits), got 16"),
        (
            lambda d: d["gaits"]["params"][3].__setitem__(0, 9.0),
            "gaits.params[3] (nu) must be within [0.3, 2]",
        ),
        (lambda d: d["gaits"]["params"][2].pop(), "gaits.params[2] must be a list of 9 numbers"),
        (lambda d: d["gaits"]["stable"].__setitem__(0, 1), "gaits.stable[0] must be true or false"),
        (
            lambda d: d["gaits"]["dtheta_rad"].__setitem__(4, "left"),
            "gaits.dtheta_rad[4] must be a finite number",
        ),
        (
            lambda d: d["gaits"]["dx_m"].__setitem__(5, 500.0),
            "gaits.dx_m[5] must be at most 100 m/s",
        ),
        (lambda d: cov(d, 6, [[1, 2, 0], [0, 1, 0], [0, 0, 1]]), "gaits.cov[6] must be symmetric"),
        (
            lambda d: cov(d, 7, [[-1, 0, 0], [0, 1, 0], [0, 0, 1]]),
            "gaits.cov[7] must be positive semi-definite",
        ),
        (lambda d: cov(d, 1, [[1, 0], [0, 1]]), "gaits.cov[1][0] must have 3 items, got 2"),
        (
            lambda d: d["gaits"]["eval_index"].__setitem__(1, 0),
            "gaits.eval_index holds an index twice",
        ),
        (
            lambda d: d.update(model_hash="0123456789abcdef"),
            "model_hash 0123456789abcdef does not match",
        ),
        (
            lambda d: d["provenance"].update(evaluations_used=3),
            "provenance.evaluations_used must be n_gaits 16, got 3",
        ),
        (lambda d: d.update(colour="red"), "colour is not a known key"),
        (lambda d: d.update(schema_version=3), "schema_version is not a known key"),
    ]


@pytest.mark.slow
@pytest.mark.parametrize("mutate, fragment", _mutations())
def test_a_bad_archive_is_one_line_naming_the_file_and_key(build, tmp_path, mutate, fragment):
    d = json.loads((build / "archive.json").read_text())
    mutate(d)
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(d))
    with pytest.raises(LibraryFormatError) as err:
        load_archive(path)
    message = str(err.value)
    assert "\n" not in message and message.startswith(f"{path}: ")
    assert fragment in message


@pytest.mark.slow
def test_a_wrong_bin_truncated_file_or_nan_is_refused(build, tmp_path, snake7):
    text = (build / "archive.json").read_text()
    d = json.loads(text)
    k = next(k for k, b in enumerate(d["gaits"]["bin"]) if b is not None)
    d["gaits"]["bin"][k] = (d["gaits"]["bin"][k] + 3) % snake7.n_bins
    cases = {
        "bin.json": (json.dumps(d), f"gaits.bin[{k}] must be null or the cell of its yaw rate"),
        "cut.json": (text[: len(text) // 2], "not valid JSON"),
        "nan.json": (text.replace('"dx_m":[', '"dx_m":[NaN,', 1), "NaN"),
        "lib.json": (Path("libraries/snake7_boknn.json").read_text(), "a gait library"),
    }
    for name, (content, fragment) in cases.items():
        (tmp_path / name).write_text(content)
        with pytest.raises(LibraryFormatError) as err:
            load_archive(tmp_path / name)
        assert "\n" not in str(err.value) and fragment in str(err.value), str(err.value)


@pytest.mark.slow
def test_a_library_of_another_run_is_not_in_the_archive(build, snake7):
    archive = load_archive(build / "archive.json")
    shipped = load_library("libraries/snake7_boknn.json", snake7)
    with pytest.raises(LibraryFormatError, match="gait of bin .* is not in the archive"):
        archive.rows_of(shipped)
