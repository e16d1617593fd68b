from __future__ import annotations

import json

import pytest

from gaitplan import LibraryFormatError
from gaitplan.evaluate import Transition
from gaitplan.library import Gait, GaitLibrary, Provenance, load_library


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
        (lambda d: d.update(schema_version=2), "schema_version must be 1"),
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
        (lambda d: d.update(schema_version=True), "schema_version must be 1"),
        (lambda d: d.update(schema_version=1.0), "schema_version must be 1"),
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
