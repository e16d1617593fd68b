from __future__ import annotations

import numpy as np
import pytest

from gaitplan.robots.expressions import parse_expression


def test_expressions_evaluate_per_batch_row():
    e = parse_expression("A * (1 + s) - max(A, 0.5) + sin(pi / 2) ** 2", ["A", "s"])
    values = {"A": np.array([0.2, 1.0]), "s": np.array([0.5, -1.0])}
    np.testing.assert_allclose(e.evaluate(values, 2), [0.3 - 0.5 + 1.0, 0.0 - 1.0 + 1.0])
    assert parse_expression(2, []).evaluate({}, 3).tolist() == [2.0, 2.0, 2.0]


@pytest.mark.parametrize(
    "text",
    [
        "__import__('os')",
        "A.real",
        "A[0]",
        "A if A else 1",
        "A < 1",
        "lambda: 1",
        "'x'",
        "True",
        "open('f')",
        "min(A)",
        "(1).__class__",
    ],
)
def test_anything_but_arithmetic_is_refused(text):
    with pytest.raises(ValueError):
        parse_expression(text, ["A"])


def test_huge_powers_overflow_to_inf_instead_of_raising():
    assert np.isinf(parse_expression("10.0 ** 10000", []).evaluate({}, 1)).all()
