"""The quasi-static methods' Newton solver: it finds a root, and gives up quickly where there is none."""

from __future__ import annotations

import numpy as np

from fst_drake.loads.cases.numerics import newton


def _counted(f):
    calls = [0]

    def g(x):
        calls[0] += 1
        return f(x)

    return g, calls


def test_it_finds_the_root_of_a_nonlinear_system():
    # x^2 + y^2 = 4 and x = y: the root (sqrt 2, sqrt 2) from (1, 0.5).
    f, _ = _counted(lambda x: np.array([x[0] ** 2 + x[1] ** 2 - 4.0, x[0] - x[1]]))
    x, r = newton(f, np.array([1.0, 0.5]), np.full(2, 1e-7), tol=1e-10)
    np.testing.assert_allclose(x, [np.sqrt(2.0)] * 2, rtol=1e-8)
    assert np.max(np.abs(r)) < 1e-10


def test_a_system_with_no_root_stops_on_its_plateau():
    # x^2 + 1 = 0 has no real root: the residual's least value is 1 (at x = 0). The solver
    # reaches it and stops within the stall window, not after max_iter iterations.
    f, calls = _counted(lambda x: np.array([x[0] ** 2 + 1.0, 0.1 * x[1] - 0.3]))
    x, r = newton(f, np.array([2.0, 0.0]), np.full(2, 1e-7), tol=1e-6, max_iter=500, stall_iter=6)
    assert abs(x[1] - 3.0) < 1e-6  # the part that has a root is solved
    assert np.max(np.abs(r)) > 0.99  # and the part that has none is not pretended to be
    assert calls[0] < 200, calls[0]


def test_without_the_stall_check_it_iterates_to_max_iter():
    f, calls = _counted(lambda x: np.array([x[0] ** 2 + 1.0]))
    newton(f, np.array([2.0]), np.full(1, 1e-7), tol=1e-6, max_iter=50)
    assert calls[0] >= 2 * 50  # a Jacobian column and a step each iteration
