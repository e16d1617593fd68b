from __future__ import annotations

import math

import numpy as np

from gaitplan.geometry import SE2, relative_pose, wrap_angle


def test_wrap_angle_range():
    for a in (-10.0, -math.pi, 0.0, math.pi, 7.0):
        w = wrap_angle(a)
        assert -math.pi <= w < math.pi
        assert math.isclose(math.cos(w), math.cos(a), abs_tol=1e-12)


def test_compose_inverse_relative_roundtrip():
    a = SE2(1.0, -2.0, 0.7)
    b = SE2(-0.5, 3.0, -2.9)
    rel = a.relative(b)
    back = a.compose(rel)
    assert np.allclose(back.as_array(), b.as_array())
    ident = a.compose(a.inverse())
    assert np.allclose(ident.as_array(), [0, 0, 0], atol=1e-12)


def test_compose_moves_along_heading():
    p = SE2(0.0, 0.0, math.pi / 2).compose(SE2(1.0, 0.0, 0.0))
    assert np.allclose(p.as_array(), [0.0, 1.0, math.pi / 2])


def test_relative_pose_matches_value_type():
    start = np.array([[1.0, 2.0, 0.3], [0.0, 0.0, -1.0]])
    end = np.array([[2.0, 2.5, 1.0], [-1.0, 1.0, 2.5]])
    rel = relative_pose(start, end)
    for s, e, r in zip(start, end, rel):
        assert np.allclose(SE2.from_array(s).relative(SE2.from_array(e)).as_array(), r)


def test_exp_log_roundtrip_and_arc_ends():
    from gaitplan.geometry import arc_points, se2_exp, se2_log

    for d in (SE2(0.6, 0.1, 0.4), SE2(0.5, 0.0, 0.0), SE2(0.1, -0.3, -2.5)):
        assert np.allclose(se2_exp(se2_log(d)).as_array(), d.as_array())
        start = SE2(1.0, 2.0, 0.5)
        pts = arc_points(start, d)
        assert np.allclose(pts[0], [1.0, 2.0])
        assert np.allclose(pts[-1], start.compose(d).as_array()[:2])


def test_many_arcs_at_once_are_each_arc_alone():
    from gaitplan.geometry import arc_points, arcs_points

    start = SE2(1.0, -2.0, 2.8)
    deltas = np.array([[0.6, 0.1, 0.4], [0.5, 0.0, 0.0], [0.1, -0.3, -2.5], [0.3, 0.2, 1e-12]])
    many = arcs_points(start, deltas, 16)
    assert many.shape == (4, 16, 2)
    for d, arc in zip(deltas, many):
        np.testing.assert_array_equal(arc, arc_points(start, SE2(*d), 16))
