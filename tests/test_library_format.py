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
        Gait(2, tuple(snake7.default_params), 0.6, -50.0, t, 3),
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
        (lambda d: d.pop("bin_edges_deg_s"), "missing key bin_edges_deg_s"),
        (lambda d: d.update(colour="red"), "unexpected key colour"),
        (
            lambda d: d["gaits"][0].update(forward_velocity_m_s="fast"),
            "gaits[0].forward_velocity_m_s must be a number",
        ),
        (
            lambda d: d["gaits"][1]["transition"].update(cov=[[1, 2]]),
            "gaits[1].transition.cov must be a 3x3",
        ),
        (lambda d: d["gaits"][0].update(bin=99), "gaits[0].bin must be an integer < 15"),
        (lambda d: d.update(robot="snake9"), "robot 'snake9' is not a registered robot"),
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
    with pytest.raises(LibraryFormatError, match="NaN is not allowed"):
        load_library(write(tmp_path, None, text.replace("0.66", "NaN")))
    with pytest.raises(LibraryFormatError, match="not valid JSON.*truncated"):
        load_library(write(tmp_path, None, text[: len(text) // 2]))
    with pytest.raises(LibraryFormatError, match="no such library file"):
        load_library(tmp_path / "missing.json")
