"""The quasi-steady-state point-mass lap: forward and backward passes on the line's curvature.

1. The corner limit at every point: the highest speed with ``v^2 |kappa| <=
   a_y,max(v)`` (found on the envelope's speed grid, then refined linearly),
   capped at the motors' top speed.
2. Forward pass: ``v[i+1]^2 = v[i]^2 + 2 ds a_x,drive(v[i], v[i]^2 kappa[i])``,
   never above the corner limit.
3. Backward pass: ``v[i]^2 = v[i+1]^2 + 2 ds a_x,brake(v[i+1], ...)``, never
   above the forward pass.

A closed line (a flying lap) starts both passes at its slowest corner, where
the speed is the corner limit whatever came before, and wraps round. An open
line starts at ``v_start`` (0: a standing start) at its first point and may
end at any speed. Times from ``dt = 2 ds / (v[i] + v[i+1])``.
"""

from __future__ import annotations

import dataclasses as dc

import numpy as np

from fst_drake.lapsim.envelope import Envelope


@dc.dataclass
class Profile:
    """Speed along the line and what it takes."""

    s: np.ndarray  # m
    v: np.ndarray  # m/s
    ax: np.ndarray  # m/s^2 (along the line)
    ay: np.ndarray  # m/s^2 (v^2 kappa, left positive)
    t: np.ndarray  # s, at each point from the first
    v_corner: np.ndarray  # the corner limit, m/s
    closed: bool
    lap_time: float  # s: first point to last (open), or once round (closed)

    def time_between(self, s0: float, s1: float) -> float:
        """Time from arc length s0 to s1 along the line, s (a closed lap: s1 <= s0 wraps once round)."""
        t0, t1 = float(np.interp(s0, self.s, self.t)), float(np.interp(s1, self.s, self.t))
        if self.closed and s1 <= s0:
            return self.lap_time - t0 + t1
        return t1 - t0


def corner_limit(kappa: np.ndarray, env: Envelope) -> np.ndarray:
    """Highest speed at each curvature with v^2 |kappa| <= a_y,max(v), m/s (and at most the top speed)."""
    k = np.abs(np.asarray(kappa, float))[:, None]
    v = env.v[None, :]
    margin = env.ay_max[None, :] - v * v * k  # >= 0 where the speed is held
    bad = margin < 0.0
    first_bad = np.where(bad.any(axis=1), bad.argmax(axis=1), len(env.v))
    out = np.full(len(k), float(env.v[-1]))
    i = first_bad[first_bad < len(env.v)]
    rows = np.flatnonzero(first_bad < len(env.v))
    # Linear refinement between the last good and the first bad grid speed.
    j0 = np.maximum(i - 1, 0)
    m0, m1 = margin[rows, j0], margin[rows, i]
    frac = np.where(m0 > m1, m0 / np.maximum(m0 - m1, 1e-12), 0.0)
    out[rows] = env.v[j0] + frac * (env.v[i] - env.v[j0])
    return np.minimum(out, env.v_max)


def solve(
    s: np.ndarray,
    kappa: np.ndarray,
    env: Envelope,
    closed: bool,
    v_start: float | None = 0.0,
    lap_length: float | None = None,
    v_end: float | None = None,
) -> Profile:
    """The QSS speed profile on points at arc lengths ``s`` with curvature ``kappa`` (see the module docstring).

    ``lap_length`` (closed lines) is the length round the loop, for the step
    from the last point back to the first (default: the mean spacing).
    """
    s = np.asarray(s, float)
    kappa = np.asarray(kappa, float)
    n = len(s)
    ds = np.diff(s)
    if closed:
        ds = np.append(ds, (lap_length - s[-1]) if lap_length else np.mean(ds))
    vc = corner_limit(kappa, env)
    start = int(np.argmin(vc)) if closed else 0
    order = (np.arange(n) + start) % n if closed else np.arange(n)
    # Walk in the order of the passes; step[k] is the distance from order[k] to order[k+1].
    step = ds[order] if closed else np.append(ds, 0.0)
    kk = kappa[order]
    lim = vc[order]
    v = lim.copy()
    v[0] = lim[0] if closed or v_start is None else min(v_start, lim[0])
    drive, brake = _scalar_limits(env)
    m = n if closed else n - 1
    for k in range(m):  # forward
        j = (k + 1) % n
        if j == 0:
            break
        vk = float(v[k])
        vn = vk * vk + 2.0 * step[k] * drive(vk, vk * vk * kk[k])
        v[j] = min(lim[j], vn**0.5 if vn > 0.0 else 0.0)
    if not closed and v_end is not None:
        v[-1] = min(v[-1], v_end)
    end = float(v[0] if closed else v[-1])
    for k in range(m - 1, -1, -1):  # backward
        j = (k + 1) % n
        vj = end if (closed and j == 0) else float(v[j])
        b = brake(vj, vj * vj * kk[j])
        v[k] = min(v[k], (vj * vj + 2.0 * step[k] * b) ** 0.5)
    # Back to the line's own order.
    out = np.empty(n)
    out[order] = v
    vn = np.roll(out, -1) if closed else np.append(out[1:], out[-1])
    dsn = ds if closed else np.append(ds, 0.0)
    with np.errstate(divide="ignore", invalid="ignore"):
        ax = np.where(dsn > 0, (vn * vn - out * out) / (2.0 * np.where(dsn > 0, dsn, 1.0)), 0.0)
    dt = np.where(dsn > 0, 2.0 * dsn / np.maximum(out + vn, 1e-9), 0.0)
    t = np.concatenate([[0.0], np.cumsum(dt)])[:n]
    return Profile(s=s, v=out, ax=ax, ay=out * out * kappa, t=t, v_corner=vc, closed=closed, lap_time=float(np.sum(dt)))


def _scalar_limits(env: Envelope):
    """The envelope's a_x,drive(v, a_y) and a_x,brake(v, a_y) as plain-float functions (the passes call
    them once a point; numpy's per-call cost would dominate). Same formulas as :class:`Envelope`."""
    vg = env.v
    dv = float(vg[1] - vg[0])
    if not np.allclose(np.diff(vg), dv):
        return (lambda v, ay: float(env.ax_drive(v, ay))), (lambda v, ay: float(env.ax_brake(v, ay)))
    v0, nmax = float(vg[0]), len(vg) - 1
    ay_t = env.ay_max.tolist()
    drag_t = env._drag.tolist()
    tires_t = (env.ax_drive_max + env._drag).tolist()
    motor_t = env._motor.tolist()
    brake_t = (env.ax_brake_max - env._drag).tolist()

    def at(table, i, f):
        return table[i] + f * (table[i + 1] - table[i]) if i < nmax else table[nmax]

    def where(v):
        x = (v - v0) / dv
        if x <= 0.0:
            return 0, 0.0
        i = int(x)
        return (i, x - i) if i < nmax else (nmax, 0.0)

    def ellipse(i, f, ay):
        r = ay / max(at(ay_t, i, f), 1e-9)
        r = 1.0 - r * r
        return r**0.5 if r > 0.0 else 0.0

    def drive(v, ay):
        i, f = where(v)
        d = at(drag_t, i, f)
        return min(at(tires_t, i, f) * ellipse(i, f, ay), at(motor_t, i, f)) - d

    def brake(v, ay):
        i, f = where(v)
        return at(brake_t, i, f) * ellipse(i, f, ay) + at(drag_t, i, f)

    return drive, brake
