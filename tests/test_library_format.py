from __future__ import annotations

import dataclasses
import json

import pytest

from gaitplan import LibraryFormatError
from gaitplan.evaluate import Transition
from gaitplan.library import Gait, GaitLibrary, Provenance, SwitchTable, load_library


@pytest.fixture()
def library(snake7):
    t = Transition(0.5, 0.01, -0.2, 1.0, ((1e-4, 0, 0), (0, 1e-4, 0), (0, 0, 1e-3)))
    gaits = [
        Gait(7, tuple(snake7.default_params), 0.66, -0.2, t, 12),
        Gait(2, tuple(snake7.default_params), 0.6, -60.0, t, 3),
    ]
    prov = Provenance("mc", 0, 10, 10, 1.5, "0.1.0")
    return GaitLibrary.for_robot(snake7, gaits, prov)


def test_roundtrip_and_sorted_bins(tmp_path, library, snake7):
    path = tmp_path / "lib.json"
    library.save(path)
    loaded = load_library(path, snake7)
    assert loaded == library
    assert [g.bin for g in loaded.gaits] == [2, 7]
    assert not list(tmp_path.glob(".*tmp"))  # the atomic write left no temp file


def write(tmp_path, payload, text=None):
    path = tmp_path / "bad.json"
    path.write_text(text if text is not None else json.dumps(payload))
    return path


@pytest.mark.parametrize(
    "mutate, fragment",
    [
        (lambda d: d.update(schema_version=5), "schema_version must be 1, 2, 3 or 4"),
        (lambda d: d.update(schema_version=2), "switch is missing (schema_version 2 has one)"),
        (
            lambda d: d.update(model_hash="0123456789abcdef"),
            "model_hash 0123456789abcdef does not match",
        ),
        (lambda d: d.pop("bin_edges_deg_s"), "bin_edges_deg_s is missing"),
        (lambda d: d.update(colour="red"), "colour is not a known key"),
        (
            lambda d: d["gaits"][0].update(forward_velocity_m_s="fast"),
            "gaits[0].forward_velocity_m_s must be a finite number",
        ),
        (
            lambda d: d["gaits"][1]["transition"].update(cov=[[1, 2]]),
            "gaits[1].transition.cov[0] must have 3 items, got 2",
        ),
        (lambda d: d["gaits"][0].update(bin=99), "gaits[0].bin must be an integer < 15"),
        (lambda d: d.update(robot="snake9"), "robot 'snake9' is not a registered robot"),
        (lambda d: d.update(schema_version=True), "schema_version must be 1, 2, 3 or 4"),
        (lambda d: d.update(schema_version=1.0), "schema_version must be 1, 2, 3 or 4"),
        (
            lambda d: d["param_bounds"][0].__setitem__(0, -9.0),
            "param_bounds must be the snake7 bounds",
        ),
        (
            lambda d: d["gaits"][0].update(yaw_rate_deg_s=0.0),
            "gaits[0].yaw_rate_deg_s must be in its bin",
        ),
        (
            lambda d: d["gaits"][0]["transition"].update(dx_m=1e308),
            "gaits[0].transition moves 1e+308 m in 1 s",
        ),
        (
            lambda d: d["gaits"][0]["transition"].update(cov=[[1, 0, 0], [0, -1, 0], [0, 0, 1]]),
            "gaits[0].transition cov must be positive semi-definite",
        ),
        (
            lambda d: d["gaits"][0]["transition"].update(cov=[[1, 0.5, 0], [0, 1, 0], [0, 0, 1]]),
            "gaits[0].transition cov must be symmetric",
        ),
        (
            lambda d: d["gaits"][0]["transition"].update(duration_s=2.0),
            "gaits[0].transition.duration_s must be primitive_duration_s 1",
        ),
        (lambda d: d["provenance"].update(seed=-1), "provenance.seed must be >= 0, got -1"),
    ],
)
def test_malformed_libraries_are_rejected_by_field(tmp_path, library, mutate, fragment):
    d = library.to_dict()
    mutate(d)
    with pytest.raises(LibraryFormatError) as err:
        load_library(write(tmp_path, d))
    assert fragment in str(err.value)
    assert "\n" not in str(err.value)


def test_nan_and_truncation_are_rejected(tmp_path, library):
    text = json.dumps(library.to_dict())
    with pytest.raises(LibraryFormatError, match="NaN is not a number JSON allows"):
        load_library(write(tmp_path, None, text.replace("0.66", "NaN")))
    with pytest.raises(LibraryFormatError, match="not valid JSON"):
        load_library(write(tmp_path, None, text[: len(text) // 2]))
    with pytest.raises(LibraryFormatError, match="no such file"):
        load_library(tmp_path / "missing.json")


@pytest.fixture()
def library_v2(library):
    t = Transition(0.4, -0.1, 0.3, 1.0, ((1e-3, 0, 0), (0, 2e-3, 0), (0, 0, 4e-2)))
    u = Transition(0.45, 0.05, -0.2, 1.0, ((2e-3, 1e-4, 0), (1e-4, 1e-3, 0), (0, 0, 3e-2)))
    table = SwitchTable(0, 1, 12, 48, 0, ((None, t), (u, None)))
    return dataclasses.replace(library, switch=table)


def test_v1_and_v2_round_trip(tmp_path, library, library_v2, snake7):
    library.save(tmp_path / "v1.json")
    library_v2.save(tmp_path / "v2.json")
    assert json.loads((tmp_path / "v1.json").read_text())["schema_version"] == 1
    assert "switch" not in json.loads((tmp_path / "v1.json").read_text())
    assert json.loads((tmp_path / "v2.json").read_text())["schema_version"] == 2
    v1, v2 = load_library(tmp_path / "v1.json"), load_library(tmp_path / "v2.json", snake7)
    assert v1 == library and v1.switch is None
    assert v2 == library_v2
    # i -> i is the gait's own steady transition; i -> j the table's
    assert v2.switch_transition(0, 0) == v2.gaits[0].transition
    assert v2.switch_transition(0, 1) == library_v2.switch.transitions[0][1]
    assert v1.switch_transition(0, 1) == v1.gaits[1].transition


def _rows(d):
    return d["switch"]["transitions"]


@pytest.mark.parametrize(
    "mutate, fragment",
    [
        (lambda d: d.update(schema_version=1), "switch is not part of schema_version 1"),
        (lambda d: _rows(d).pop(), "switch.transitions must be 2 rows, one per gait"),
        (lambda d: _rows(d)[1].append(None), "switch.transitions[1] must be 2 entries"),
        (lambda d: _rows(d).__setitem__(1, 7), "switch.transitions[1] must be a list"),
        (
            lambda d: _rows(d)[0].__setitem__(0, _rows(d)[1][0]),
            "switch.transitions[0][0] must be null",
        ),
        (lambda d: _rows(d)[0].__setitem__(1, None), "switch.transitions[0][1] must be an object"),
        (
            lambda d: _rows(d)[0][1].update(cov=[[1, 0, 0], [0, 1, 0], [0, 0, -1e-3]]),
            "switch.transitions[0][1] cov must be positive semi-definite",
        ),
        (
            lambda d: _rows(d)[0][1].update(cov=[[1, 0, 0], [0, 1, 0]]),
            "switch.transitions[0][1].cov must have 3 items, got 2",
        ),
        (
            lambda d: _rows(d)[1][0].update(dx_m="far"),
            "switch.transitions[1][0].dx_m must be a finite number",
        ),
        (
            lambda d: _rows(d)[1][0].update(duration_s=2.0),
            "switch.transitions[1][0].duration_s must be primitive_duration_s 1",
        ),
        (lambda d: d["switch"].update(n_starts=0), "switch.n_starts must be >= 1"),
        (lambda d: d["switch"].pop("seed"), "switch.seed is missing"),
        (lambda d: d["switch"].update(extra=1), "switch.extra is not a known key"),
        (lambda d: d.update(switch=[]), "switch must be a mapping"),
        (
            lambda d: d["gaits"].reverse(),
            "gaits must be sorted by bin in a schema_version 2 library",
        ),
    ],
)
def test_bad_switch_tables_are_refused_by_key(tmp_path, library_v2, mutate, fragment):
    d = library_v2.to_dict()
    mutate(d)
    with pytest.raises(LibraryFormatError) as err:
        load_library(write(tmp_path, d))
    assert fragment in str(err.value)
    assert "\n" not in str(err.value)


def test_non_finite_switch_entries_are_refused(tmp_path, library_v2):
    text = json.dumps(library_v2.to_dict()).replace("0.45", "Infinity")
    with pytest.raises(LibraryFormatError, match="Infinity is not a number JSON allows"):
        load_library(write(tmp_path, None, text))


@pytest.fixture()
def library_v3(library_v2):
    r0 = Transition(0.2, 0.0, -0.05, 1.0, ((1e-3, 0, 0), (0, 1e-3, 0), (0, 0, 1e-2)))
    r1 = Transition(0.25, 0.01, -0.01, 1.0, ((2e-3, 0, 0), (0, 1e-3, 0), (0, 0, 2e-2)))
    table = dataclasses.replace(library_v2.switch, from_rest=(r0, r1), n_rest_starts=8)
    return dataclasses.replace(library_v2, switch=table)


def test_v3_round_trips_and_v2_files_stay_v2(tmp_path, library_v2, library_v3, snake7):
    library_v3.save(tmp_path / "v3.json")
    raw = json.loads((tmp_path / "v3.json").read_text())
    assert raw["schema_version"] == 3 and raw["switch"]["n_rest_starts"] == 8
    assert len(raw["switch"]["from_rest"]) == 2
    v3 = load_library(tmp_path / "v3.json", snake7)
    assert v3 == library_v3 and v3.switch.from_rest[1] == library_v3.switch.from_rest[1]
    library_v2.save(tmp_path / "v2.json")
    raw2 = json.loads((tmp_path / "v2.json").read_text())
    assert raw2["schema_version"] == 2 and "from_rest" not in raw2["switch"]
    assert load_library(tmp_path / "v2.json").switch.from_rest is None


@pytest.mark.parametrize(
    "mutate, fragment",
    [
        (lambda d: d.update(schema_version=2), "switch.from_rest is not part of schema_version 2"),
        (lambda d: d["switch"].pop("from_rest"), "switch.from_rest is missing (schema_version 3 has it)"),
        (lambda d: d["switch"].pop("n_rest_starts"), "switch.n_rest_starts is missing"),
        (lambda d: d["switch"]["from_rest"].pop(), "switch.from_rest must be 2 entries, one per gait"),
        (lambda d: d["switch"].update(n_rest_starts=1), "switch.n_rest_starts must be >= 2"),
        (lambda d: d["switch"].update(from_rest=None), "switch.from_rest is missing"),
        (
            lambda d: d["switch"]["from_rest"][1].update(duration_s=2.0),
            "switch.from_rest[1].duration_s must be primitive_duration_s 1",
        ),
        (
            lambda d: d["switch"]["from_rest"][0].update(dy_m="left"),
            "switch.from_rest[0].dy_m must be a finite number",
        ),
        (lambda d: d.pop("switch"), "switch is missing (schema_version 3 has one)"),
    ],
)  # fmt: skip
def test_bad_from_rest_rows_are_refused_by_key(tmp_path, library_v3, mutate, fragment):
    d = library_v3.to_dict()
    mutate(d)
    with pytest.raises(LibraryFormatError) as err:
        load_library(write(tmp_path, d))
    assert fragment in str(err.value)
    assert "\n" not in str(err.value)
