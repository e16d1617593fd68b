"""World descriptions: validated, hashed by content, applied to a robot's MJCF through MjSpec."""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

from gaitplan.errors import InputError
from gaitplan.worlds import load_world, world_from_dict

ROUGH = {
    "gravity": "mars",
    "friction": {"sliding": 0.5},
    "terrain": {"amplitude_m": 0.05, "wavelength_m": 1.0, "size_m": 10.0},
}


@pytest.mark.parametrize(
    "raw, fragment",
    [
        ({"gravity": -1.0}, "gravity"),
        ({"gravity": "jupiter"}, "gravity"),
        ({"friction": {"sliding": -0.1}}, "friction.sliding must be >= 0, got -0.1"),
        (
            {"terrain": {"amplitude_m": -0.1, "wavelength_m": 1.0}},
            "terrain.amplitude_m must be >= 0",
        ),
        (
            {"terrain": {"amplitude_m": 0.1, "wavelength_m": 0.0}},
            "terrain.wavelength_m must be > 0",
        ),
        ({"terrain": {"amplitude_m": 0.1, "wavelength_m": 0.05}}, "at least twice"),
        ({"colour": "red"}, "colour is not a known key"),
        ("moon", "must be a mapping"),
    ],
)
def test_bad_worlds_are_one_line_input_errors(raw, fragment):
    with pytest.raises(InputError) as exc:
        world_from_dict(raw, "w.yaml")
    assert fragment in str(exc.value) and "\n" not in str(exc.value)
    assert str(exc.value).startswith("w.yaml: ")


def test_unknown_preset_is_refused():
    with pytest.raises(InputError, match="neither a preset"):
        load_world("jupiter")


def test_earth_leaves_the_mjcf_alone_and_moon_sets_gravity(snake7):
    earth, moon = load_world("earth"), load_world("moon")
    assert earth.is_default and not moon.is_default
    spec = mujoco.MjSpec.from_string(snake7.mjcf_text())
    earth.apply(spec)
    assert spec.to_xml() == mujoco.MjSpec.from_string(snake7.mjcf_text()).to_xml()
    moon.apply(spec)
    assert np.allclose(spec.compile().opt.gravity, [0, 0, -1.62])
    assert earth.world_hash() != moon.world_hash()
    assert world_from_dict({"gravity": 1.62}).world_hash() == moon.world_hash()


def test_terrain_is_seeded_bounded_and_becomes_the_floor(snake7):
    world = world_from_dict(ROUGH)
    heights = world.terrain.heights_m()
    assert np.abs(heights).max() == pytest.approx(0.05)
    assert np.array_equal(heights, world_from_dict(ROUGH).terrain.heights_m())
    other = dict(ROUGH, terrain=dict(ROUGH["terrain"], seed=1))
    assert not np.array_equal(heights, world_from_dict(other).terrain.heights_m())
    spec = mujoco.MjSpec.from_string(snake7.mjcf_text())
    world.apply(spec)
    model = spec.compile()
    floor = model.geom("floor")
    assert floor.type[0] == mujoco.mjtGeom.mjGEOM_HFIELD and model.nhfield == 1
    assert np.allclose(floor.friction, [0.5, 0.005, 0.0001]) and floor.priority[0] == 1
