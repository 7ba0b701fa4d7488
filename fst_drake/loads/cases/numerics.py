"""The numerics the quasi-static methods share: a damped Newton solver with a finite-difference Jacobian."""

from __future__ import annotations

import numpy as np


def newton(
    f,
    x0: np.ndarray,
    steps: np.ndarray,
    tol: float,
    max_iter: int = 30,
    max_step: np.ndarray | None = None,
    stall_iter: int | None = None,
    stall_rtol: float = 1e-3,
    stall_floor: float = 0.0,
) -> tuple[np.ndarray, np.ndarray]:
    """Newton's method with a forward-difference Jacobian (columns by ``steps``) and a step cap.

    It stops at ``tol`` (the worst residual), after ``max_iter`` iterations, or, given
    ``stall_iter``, when the worst residual is still above ``stall_floor`` and the last
    ``stall_iter`` iterations together cut the residual's norm by less than ``stall_rtol`` of
    it: a problem with no root (a steady turn beyond the tires' grip) stalls on a plateau, and
    further iterations only cost time (each is a Jacobian of ``len(x0)`` evaluations). Below
    the floor (an answer the caller would accept) it iterates on as without the check."""
    x = np.array(x0, float)
    r = f(x)
    norms = [float(np.linalg.norm(r))]
    for _ in range(max_iter):
        if np.max(np.abs(r)) < tol:
            break
        if (
            stall_iter is not None
            and len(norms) > stall_iter
            and np.max(np.abs(r)) > stall_floor
            and norms[-1] > (1.0 - stall_rtol) * norms[-1 - stall_iter]
        ):
            break
        J = np.empty((len(r), len(x)))
        for j in range(len(x)):
            xj = x.copy()
            xj[j] += steps[j]
            J[:, j] = (f(xj) - r) / steps[j]
        dx = np.linalg.lstsq(J, -r, rcond=None)[0]
        if max_step is not None:
            scale = np.max(np.abs(dx) / max_step)
            if scale > 1.0:
                dx /= scale
        # Backtrack on the residual norm.
        lam = 1.0
        for _ in range(8):
            x_new = x + lam * dx
            r_new = f(x_new)
            if np.linalg.norm(r_new) < np.linalg.norm(r) or lam < 0.05:
                break
            lam *= 0.5
        if np.linalg.norm(r_new) >= np.linalg.norm(r):
            # Near a fold (a tire at its peak) the Newton step fails: damped steps in the
            # unknowns' own scales (Levenberg-Marquardt) instead.
            Js = J * steps
            A, g = Js.T @ Js, Js.T @ r
            mu = 1e-6 * np.max(np.diag(A))
            for _ in range(12):
                d = -steps * np.linalg.solve(A + mu * np.diag(np.diag(A) + 1e-30), g)
                if max_step is not None:
                    d /= max(1.0, float(np.max(np.abs(d) / max_step)))
                x_new = x + d
                r_new = f(x_new)
                if np.linalg.norm(r_new) < np.linalg.norm(r):
                    break
                mu *= 10.0
        x, r = x_new, r_new
        norms.append(float(np.linalg.norm(r)))
    return x, r
