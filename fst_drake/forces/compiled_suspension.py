"""The coilovers, anti-roll bars and heave springs compiled with numba (the whole-car force system's fast path).

:func:`compile_suspension` gives a :class:`CompiledSuspension` whose
:meth:`~CompiledSuspension.evaluate` does exactly what
:meth:`fst_drake.forces.suspension.SuspensionModel.evaluate` does, in the same
order of operations (rocker kinematics, spring, damper curve, bump stop and
top-out, the rocker joint's damping already applied implicitly, the bars, the
heave springs), writing into a generalized-force array and a channel array the
caller owns. None without numba (``FST_DRAKE_NUMBA=0``): the Python model then.
The kernel is an ordinary module function, cached by numba beside this file's
``__pycache__`` (or wherever ``NUMBA_CACHE_DIR`` says) after the first compile.
"""

from __future__ import annotations

import math

import numpy as np

from fst_drake.tires.compiled import numba_available

__all__ = ["compile_suspension", "CompiledSuspension"]

# Per-corner float parameters (one row each): c0 c1 c2 (length^2 = c0 + c1 cos + c2 sin), spring
# rate, free length, bump-stop gap, stiffness and exponent, droop travel, design length, the rocker
# joint's damping, the ARB arm ratio.
_N_CORNER = 12
# Per heave spring: motion ratio, preload, rate, damping.
_N_HEAVE = 4


def _pwl(xs, ys, n, x):
    """PiecewiseLinear: y(x) through the first ``n`` points, linearly extrapolated past the ends."""
    # bisect_right(xs, x) - 1, clamped to [0, n - 2]
    lo, hi = 0, n
    while lo < hi:
        mid = (lo + hi) // 2
        if x < xs[mid]:
            hi = mid
        else:
            lo = mid + 1
    i = lo - 1
    i = min(max(i, 0), n - 2)
    t = (x - xs[i]) / (xs[i + 1] - xs[i])
    return ys[i] + t * (ys[i + 1] - ys[i])


def _kernel(x, tau, ch, IC, PC, BX, BY, BN, RX, RY, RN, arb, HI, HP):  # noqa: N803 (the arrays' short names)
    """The suspension at state ``x``: rocker torques added into ``tau``, channels into ``ch``."""
    n_corner = IC.shape[0]
    thetas = np.empty(n_corner)
    moves = np.empty((n_corner, 3))
    k = 0
    for j in range(n_corner):
        qi, vi, vdof = IC[j, 0], IC[j, 1], IC[j, 2]
        c0, c1, c2 = PC[j, 0], PC[j, 1], PC[j, 2]
        theta, omega = x[qi], x[vi]
        c, s = math.cos(theta), math.sin(theta)
        length = math.sqrt(c0 + c1 * c + c2 * s)
        dl = (c2 * c - c1 * s) / (2.0 * length)
        vel = dl * omega
        fs = max(0.0, PC[j, 3] * (PC[j, 4] - length))
        sp = -vel  # compression speed
        if sp >= 0.0:
            fd = _pwl(BX[j], BY[j], BN[j], sp)
        else:
            fd = -_pwl(RX[j], RY[j], RN[j], -sp)
        xc = PC[j, 9] - length  # compression from design
        fb = 0.0
        if xc > PC[j, 5]:
            fb = PC[j, 6] * (xc - PC[j, 5]) ** PC[j, 7]
        else:
            e = -xc - PC[j, 8]
            if e > 0.0:
                fb = -PC[j, 6] * e ** PC[j, 7]
        tau[vdof] += (fs + fd + fb) * dl + PC[j, 10] * omega
        ch[k] = length
        ch[k + 1] = vel
        ch[k + 2] = fs
        ch[k + 3] = fd
        ch[k + 4] = fb
        ch[k + 5] = theta
        k += 6
        thetas[j] = theta
        moves[j, 0] = PC[j, 9] - length
        moves[j, 1] = -vel
        moves[j, 2] = dl
    for b in range(2):
        il, ir = 2 * b, 2 * b + 1
        rl, rr = PC[il, 11], PC[ir, 11]
        torque = arb[b] * (rl * thetas[il] - rr * thetas[ir])
        tau[IC[il, 2]] -= torque * rl
        tau[IC[ir, 2]] += torque * rr
        ch[k] = -torque if rl < 0 else torque
        k += 1
    for h in range(HI.shape[0]):
        il, ir = HI[h, 0], HI[h, 1]
        r = HP[h, 0]
        x_h = r * 0.5 * (moves[il, 0] + moves[ir, 0])
        v_h = r * 0.5 * (moves[il, 1] + moves[ir, 1])
        f_spring = max(0.0, HP[h, 1] + HP[h, 2] * x_h)
        f_damper = HP[h, 3] * v_h
        f = f_spring + f_damper
        tau[IC[il, 2]] += f * r * 0.5 * moves[il, 2]
        tau[IC[ir, 2]] += f * r * 0.5 * moves[ir, 2]
        ch[k] = x_h
        ch[k + 1] = f_spring
        ch[k + 2] = f_damper
        k += 3


_COMPILED = None


def _compiled_kernel():
    global _COMPILED
    if _COMPILED is None:
        from numba import njit

        # The kernel calls _pwl by its global name: compiled first, it is the compiled one it finds.
        globals()["_pwl"] = njit(cache=True)(_pwl)
        _COMPILED = njit(cache=True)(_kernel)
    return _COMPILED


class CompiledSuspension:
    """The compiled suspension of one car; :meth:`evaluate` adds its rocker torques and fills :attr:`channels`."""

    def __init__(self, kernel, arrays: tuple, n_channels: int):
        self._kernel = kernel
        self._arrays = arrays
        self.channels = np.zeros(n_channels)

    def evaluate(self, x: np.ndarray, tau: np.ndarray) -> None:
        self._kernel(x, tau, self.channels, *self._arrays)


def compile_suspension(model) -> CompiledSuspension | None:
    """The compiled twin of a :class:`~fst_drake.forces.suspension.SuspensionModel`, or None without numba."""
    if not numba_available():
        return None
    corners = model._corners
    n = len(corners)
    IC = np.array([[qi, vi, vdof] for qi, vi, vdof, *_ in corners], dtype=np.int64)  # noqa: N806
    PC = np.zeros((n, _N_CORNER))  # noqa: N806
    tables = []
    for j, (_, _, _, rk, co, c_joint) in enumerate(corners):
        PC[j] = (
            rk.c0,
            rk.c1,
            rk.c2,
            co.k,
            co.free,
            co.gap,
            co.k_stop,
            float(co.n_stop),
            co.droop,
            co.design_length,
            c_joint,
            rk.arb_ratio,
        )
        tables.append((co.bump, co.rebound))
    width = max(max(len(b.x), len(r.x)) for b, r in tables)

    def pack(which: int):
        X = np.zeros((n, width))  # noqa: N806
        Y = np.zeros((n, width))  # noqa: N806
        N = np.zeros(n, dtype=np.int64)  # noqa: N806
        for j, pair in enumerate(tables):
            t = pair[which]
            X[j, : len(t.x)], Y[j, : len(t.y)], N[j] = t.x, t.y, len(t.x)
        return X, Y, N

    BX, BY, BN = pack(0)  # noqa: N806
    RX, RY, RN = pack(1)  # noqa: N806
    arb = np.zeros(2)
    for k_bar, il, _ in model._arb:
        arb[il // 2] = k_bar
    assert [(il, ir) for _, il, ir in model._arb] == [(0, 1), (2, 3)]
    HI = np.array([[il, ir] for _, _, il, ir in model._heave], dtype=np.int64).reshape(-1, 2)  # noqa: N806
    HP = np.array(  # noqa: N806
        [[hs.motion_ratio, hs.preload, hs.rate, hs.damping] for _, hs, _, _ in model._heave], dtype=float
    ).reshape(-1, _N_HEAVE)
    arrays = (IC, PC, BX, BY, BN, RX, RY, RN, arb, HI, HP)
    compiled = CompiledSuspension(_compiled_kernel(), arrays, len(model.channel_names()))
    try:  # compile (or load) now: a failure keeps the Python model
        x = np.zeros(1 + int(IC[:, :2].max()))
        compiled.evaluate(x, np.zeros(1 + int(IC[:, 2].max())))
    except Exception:  # noqa: BLE001
        return None
    return compiled
