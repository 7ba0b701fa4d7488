"""The motor controller and the battery step compiled with numba (the whole-car force system's fast path).

:func:`compile_powertrain` gives a :class:`CompiledPowertrain` whose kernel does,
at one plant step, exactly what the whole-car force system's Python path does
with :meth:`fst_drake.forces.powertrain.PowertrainSystem.compute` and
:meth:`fst_drake.forces.battery_system.BatterySystem.step`, in the same order of
operations: the chassis speed and yaw rate from the state, the motor envelopes,
the pedal map (NumPy's ``interp`` rule), the front/rear load split, torque
vectoring, the torque split, traction control, regeneration, the power cap (a
constant efficiency or an efficiency map with its root search) and the
gearbox; the battery's state of charge and power limits. Python's ``min``,
``max`` and ``sum`` are mirrored exactly (which operand wins a tie, the
summation order, and Python 3.12's compensated float ``sum``), so the numbers
are the same bit for bit (tests/forces/test_compiled_powertrain.py).

Every option of :class:`~fst_drake.vehicle.powertrain_def.PowertrainDef` is
covered. None without numba (``FST_DRAKE_NUMBA=0``): the Python path then. The
kernels are module functions cached by numba beside this file's ``__pycache__``
(or wherever ``NUMBA_CACHE_DIR`` says) after the first compile.
"""

from __future__ import annotations

import math
import sys

import numpy as np

from fst_drake.constants import G
from fst_drake.forces.motor_efficiency import POWER_TOLERANCE
from fst_drake.forces.powertrain import AX_FILTER_TAU_S
from fst_drake.tires.compiled import numba_available
from fst_drake.vehicle.powertrain_def import RPM_TO_RADPS

__all__ = ["compile_powertrain", "CompiledPowertrain"]

# Float parameters (P): the index of each entry.
_P_NAMES = (
    "peak_torque peak_power w_max fade_w ratio eta_g n_eta to_rpm eff eff_half_power "
    "wheel_radius wheelbase rear_track front_track steering_ratio static_front_share cg_height g_wheelbase "
    "front_axle_x tau_ax "
    "tv_K tv_amax tv_kp tv_ki tv_max tv_min_speed "
    "tc_target tc_floor tc_kp tc_ki "
    "rg_max rg_pedal rg_min_speed "
    "power_limit regen_limit power_tol "
    "b_r b_capacity b_imax_d b_imax_c b_vmin b_vmax b_regen_max_soc b_dt rpm_to_radps"
).split()
# Integer parameters (I), after the per-wheel and chassis blocks.
_I_NAMES = (
    "n n_axles load_split tv_on tc_on regen_on mapped has_battery i_power n_motors neumaier "
    "thr_x thr_n ocv_s ocv_n map_t map_nt map_w map_nw map_e "
    "axle0_rear axle0_il axle0_ir axle1_rear axle1_il axle1_ir"
).split()
_I_WHEEL = 32  # per driven wheel (up to 4): x index of its spin rate, front?, left? (3 each, from here)
_I_CHASSIS = 44  # the 13 chassis entries of x (7 positions, 6 velocities)
_I_MOTORS = _I_CHASSIS + 13  # the battery channels' motors: (torque, speed) channel index pairs (up to 4)
_N_I = _I_MOTORS + 8
_PN = {name: i for i, name in enumerate(_P_NAMES)}
_IN = {name: i for i, name in enumerate(_I_NAMES)}
assert len(_I_NAMES) <= _I_WHEEL
# The parameter indices as module constants (numba freezes globals into the compiled code).
(
    _PN_peak_torque,
    _PN_peak_power,
    _PN_w_max,
    _PN_fade_w,
    _PN_ratio,
    _PN_eta_g,
    _PN_n_eta,
    _PN_to_rpm,
    _PN_eff,
    _PN_eff_half_power,
    _PN_wheel_radius,
    _PN_wheelbase,
    _PN_rear_track,
    _PN_front_track,
    _PN_steering_ratio,
    _PN_static_front_share,
    _PN_cg_height,
    _PN_g_wheelbase,
    _PN_front_axle_x,
    _PN_tau_ax,
    _PN_tv_K,
    _PN_tv_amax,
    _PN_tv_kp,
    _PN_tv_ki,
    _PN_tv_max,
    _PN_tv_min_speed,
    _PN_tc_target,
    _PN_tc_floor,
    _PN_tc_kp,
    _PN_tc_ki,
    _PN_rg_max,
    _PN_rg_pedal,
    _PN_rg_min_speed,
    _PN_power_limit,
    _PN_regen_limit,
    _PN_power_tol,
    _PN_b_r,
    _PN_b_capacity,
    _PN_b_imax_d,
    _PN_b_imax_c,
    _PN_b_vmin,
    _PN_b_vmax,
    _PN_b_regen_max_soc,
    _PN_b_dt,
    _PN_rpm_to_radps,
) = range(len(_P_NAMES))
(
    _IN_n,
    _IN_n_axles,
    _IN_load_split,
    _IN_tv_on,
    _IN_tc_on,
    _IN_regen_on,
    _IN_mapped,
    _IN_has_battery,
    _IN_i_power,
    _IN_n_motors,
    _IN_neumaier,
    _IN_thr_x,
    _IN_thr_n,
    _IN_ocv_s,
    _IN_ocv_n,
    _IN_map_t,
    _IN_map_nt,
    _IN_map_w,
    _IN_map_nw,
    _IN_map_e,
    _IN_axle0_rear,
    _IN_axle0_il,
    _IN_axle0_ir,
    _IN_axle1_rear,
    _IN_axle1_il,
    _IN_axle1_ir,
) = range(len(_I_NAMES))
assert all(globals()[f"_PN_{k}"] == i for k, i in _PN.items())
assert all(globals()[f"_IN_{k}"] == i for k, i in _IN.items())


def _mn(a, b):
    """Python's ``min(a, b)``: ``a`` unless ``b`` is smaller (so ties and signed zeros go the same way)."""
    return b if b < a else a


def _mx(a, b):
    """Python's ``max(a, b)``."""
    return b if b > a else a


def _fsum(values, n, neumaier):
    """Python's ``sum`` of ``n`` floats: ``0 + v0`` then left to right, compensated (Neumaier) from 3.12."""
    if n == 0:
        return 0.0
    s = 0.0 + values[0]
    if not neumaier:
        for k in range(1, n):
            s += values[k]
        return s
    c = 0.0
    for k in range(1, n):
        v = values[k]
        t = s + v
        if abs(s) >= abs(v):
            c += (s - t) + v
        else:
            c += (v - t) + s
        s = t
    if c != 0.0 and math.isfinite(c):
        s += c
    return s


def _bisect_right(a, o, n, x):
    """``bisect.bisect_right`` on the ``n`` entries of ``a`` from offset ``o``."""
    lo, hi = 0, n
    while lo < hi:
        mid = (lo + hi) // 2
        if x < a[o + mid]:
            hi = mid
        else:
            lo = mid + 1
    return lo


def _interp(x, T, ox, oy, n):
    """``np.interp(x, xp, fp)`` for a scalar (NumPy's own formula and end rules)."""
    if x < T[ox]:
        return T[oy]
    if x > T[ox + n - 1]:
        return T[oy + n - 1]
    j = _bisect_right(T, ox, n, x) - 1
    if j == n - 1 or T[ox + j] == x:
        return T[oy + j]
    slope = (T[oy + j + 1] - T[oy + j]) / (T[ox + j + 1] - T[ox + j])
    r = slope * (x - T[ox + j]) + T[oy + j]
    if math.isnan(r):
        r = slope * (x - T[ox + j + 1]) + T[oy + j + 1]
        if math.isnan(r) and T[oy + j] == T[oy + j + 1]:
            r = T[oy + j]
    return r


def _ocv(soc, T, o, n):
    """:meth:`fst_drake.forces.battery.Battery.ocv`: the table ``soc`` at ``T[o:]``, the voltages after it."""
    e = o + n
    if soc <= T[o]:
        return T[e]
    if soc >= T[o + n - 1]:
        return T[e + n - 1]
    i = _bisect_right(T, o, n, soc) - 1
    return T[e + i] + (T[e + i + 1] - T[e + i]) * (soc - T[o + i]) / (T[o + i + 1] - T[o + i])


def _cell(T, o, n, x):
    """:meth:`EfficiencyMap._cell`: the interval of the axis ``T[o:o+n]`` holding x and x's fraction across it."""
    if x <= T[o]:
        return 0, 0.0
    if x >= T[o + n - 1]:
        return n - 2, 1.0
    i = _bisect_right(T, o, n, x) - 1
    return i, (x - T[o + i]) / (T[o + i + 1] - T[o + i])


def _eta(t, w, T, I):  # noqa: N803
    """:class:`EfficiencyMap`'s bilinear efficiency at torque ``t`` and speed ``w``."""
    nt, nw, oe = I[_IN_map_nt], I[_IN_map_nw], I[_IN_map_e]
    i, u = _cell(T, I[_IN_map_t], nt, abs(t))
    j, v = _cell(T, I[_IN_map_w], nw, abs(w))
    a = oe + i * nw + j
    b = a + nw
    return (1.0 - u) * ((1.0 - v) * T[a] + v * T[a + 1]) + u * ((1.0 - v) * T[b] + v * T[b + 1])


def _power(t, w, P, T, I):  # noqa: N803
    """The electrical power of one motor: ``electrical_power`` (constant efficiency) or the mapped one."""
    p = t * w
    if I[_IN_mapped]:
        return p / _eta(t, w, T, I) if p >= 0.0 else p * _eta(t, w, T, I)
    eff = P[_PN_eff]
    return p / eff if p >= 0.0 else p * eff


def _scaled(s, sign, t, w, mask, work, P, T, I):  # noqa: N803
    """``scaled(mask, s)`` of ``apply_power_cap_mapped_n`` (times ``sign``): the masked motors' power at ``s t``."""
    k = 0
    for i in range(t.shape[0]):
        if mask[i]:
            work[k] = _power(s * t[i], w[i], P, T, I)
            k += 1
    return sign * _fsum(work, k, I[_IN_neumaier])


def _scale_for(target, sign, t, w, mask, work, P, T, I):  # noqa: N803
    """``_scale_for`` of :mod:`fst_drake.forces.motor_efficiency` on ``_scaled`` (regula falsi, Illinois)."""
    lo, hi = 0.0, 1.0
    f_lo = _scaled(lo, sign, t, w, mask, work, P, T, I) - target
    f_hi = _scaled(hi, sign, t, w, mask, work, P, T, I) - target
    if f_hi <= 0.0:
        return 1.0
    if f_lo >= 0.0:
        return 0.0
    tol = P[_PN_power_tol] * _mx(1.0, abs(target))
    side = 0
    for _ in range(60):
        s = (lo * f_hi - hi * f_lo) / (f_hi - f_lo)
        f = _scaled(s, sign, t, w, mask, work, P, T, I) - target
        if f <= 0.0:
            lo, f_lo = s, f
            if -f <= tol:
                break
            if side == -1:
                f_hi *= 0.5
            side = -1
        else:
            hi, f_hi = s, f
            if side == 1:
                f_lo *= 0.5
            side = 1
    return lo


def _power_cap(t, w, limit, regen_limit, P, T, I):  # noqa: N803
    """``apply_power_cap_n`` (or its mapped twin) in place on ``t``: returns (battery power, scale)."""
    n = t.shape[0]
    neu = I[_IN_neumaier]
    p = np.empty(n)
    work = np.empty(n)
    for i in range(n):
        p[i] = _power(t[i], w[i], P, T, I)
    scale = 1.0
    if not I[_IN_mapped]:
        for i in range(n):
            work[i] = _mx(p[i], 0.0)
        p_draw = _fsum(work, n, neu)
        for i in range(n):
            work[i] = _mn(p[i], 0.0)
        p_feed = _fsum(work, n, neu)
        if p_draw + p_feed > limit and p_draw > 0.0:
            scale = _mx(0.0, (limit - p_feed) / p_draw)
            for i in range(n):
                if p[i] > 0.0:
                    t[i] *= scale
                    p[i] *= scale
        if p_draw * scale + p_feed < -regen_limit and p_feed < 0.0:
            s_regen = _mx(0.0, (regen_limit + p_draw * scale) / -p_feed)
            for i in range(n):
                if p[i] < 0.0:
                    t[i] *= s_regen
                    p[i] *= s_regen
        return _fsum(p, n, neu), scale
    motoring = np.empty(n, dtype=np.bool_)
    generating = np.empty(n, dtype=np.bool_)
    km, kg = 0, 0
    for i in range(n):
        motoring[i] = p[i] > 0.0
        generating[i] = p[i] < 0.0
        if motoring[i]:
            work[km] = p[i]
            km += 1
    p_draw = _fsum(work, km, neu)
    for i in range(n):
        if generating[i]:
            work[kg] = p[i]
            kg += 1
    p_feed = _fsum(work, kg, neu)
    if p_draw + p_feed > limit and p_draw > 0.0:
        scale = _scale_for(limit - p_feed, 1.0, t, w, motoring, work, P, T, I)
        for i in range(n):
            if motoring[i]:
                t[i] *= scale
                p[i] = _power(t[i], w[i], P, T, I)
        p_draw = _scaled(1.0, 1.0, t, w, motoring, work, P, T, I)
    if p_draw + p_feed < -regen_limit and p_feed < 0.0:
        s_regen = _scale_for(regen_limit + p_draw, -1.0, t, w, generating, work, P, T, I)
        for i in range(n):
            if generating[i]:
                t[i] *= s_regen
                p[i] = _power(t[i], w[i], P, T, I)
    return _fsum(p, n, neu), scale


def _torque_limit(w_mot, P):  # noqa: N803
    """``motor_torque_limit``."""
    w = abs(w_mot)
    if w >= P[_PN_w_max]:
        return 0.0
    t = P[_PN_peak_torque]
    if w > 0.0:
        t = _mn(t, P[_PN_peak_power] / w)
    fade = (P[_PN_w_max] - w) / P[_PN_fade_w]
    return t * fade if fade < 1.0 else t


def _split(mean, diff_in, max_l, max_r):
    """``split_torque`` with ``min_torque = 0``."""
    room = _mx(0.0, mean - 0.0)
    diff = _mx(-2.0 * room, _mn(2.0 * room, diff_in))
    t_l = mean - 0.5 * diff
    t_r = mean + 0.5 * diff
    if t_r > max_r:
        shift = t_r - max_r
        t_r -= shift
        t_l -= shift
    if t_l > max_l:
        shift = t_l - max_l
        t_l -= shift
        t_r -= shift
    t_l = _mx(0.0, _mn(max_l, t_l))
    t_r = _mx(0.0, _mn(max_r, t_r))
    return t_l, t_r


def _controller(
    x, throttle, brake_n, steer, tv_integral, tc_in, dt, v_prev, ax_prev, limits, has_limits, P, T, I, out, state
):  # noqa: N803, E501
    """``PowertrainSystem.compute``: the outputs and channels into ``out``; the new torque-vectoring
    integral, traction-control integrals (n) and acceleration estimate (2) into ``state``."""
    n = I[_IN_n]
    neu = I[_IN_neumaier]
    ic = _I_CHASSIS
    qw, qx, qy, qz = x[I[ic]], x[I[ic + 1]], x[I[ic + 2]], x[I[ic + 3]]
    omx, omy, omz = x[I[ic + 7]], x[I[ic + 8]], x[I[ic + 9]]
    vx, vy, vz = x[I[ic + 10]], x[I[ic + 11]], x[I[ic + 12]]
    n2 = qw * qw + qx * qx + qy * qy + qz * qz
    s = 2.0 / n2 if n2 > 0.0 else 0.0
    xx, yy, zz = qx * qx * s, qy * qy * s, qz * qz * s
    xy, xz, yz = qx * qy * s, qx * qz * s, qy * qz * s
    wx, wy, wz = qw * qx * s, qw * qy * s, qw * qz * s
    ex0, ex1, ex2 = 1.0 - yy - zz, xy + wz, xz - wy
    ey0, ey1, ey2 = xy - wz, 1.0 - xx - zz, yz + wx
    ez0, ez1, ez2 = xz + wy, yz - wx, 1.0 - xx - yy
    v = ex0 * vx + ex1 * vy + ex2 * vz
    yaw = ez0 * omx + ez1 * omy + ez2 * omz

    ratio, eta_g = P[_PN_ratio], P[_PN_eta_g]
    w_wheel = np.empty(n)
    w_mot = np.empty(n)
    t_max = np.empty(n)
    for i in range(n):
        w_wheel[i] = x[I[_I_WHEEL + 3 * i]]
        w_mot[i] = w_wheel[i] * ratio
        t_max[i] = _torque_limit(w_mot[i], P)
    t_min = t_max[0]
    for i in range(1, n):
        t_min = _mn(t_min, t_max[i])

    frac = _interp(_mn(1.0, _mx(0.0, throttle)), T, I[_IN_thr_x], I[_IN_thr_x] + I[_IN_thr_n], I[_IN_thr_n])
    base = frac * t_min
    na = I[_IN_n_axles]
    mean = np.empty(2)
    mean[0] = base
    mean[1] = base
    # The acceleration estimate (always advanced, as _axle_loads_front_share).
    if dt > 0.0:
        alpha = dt / (P[_PN_tau_ax] + dt)
        ax = ax_prev + alpha * ((v - v_prev) / dt - ax_prev)
    else:
        ax = 0.0
    share = P[_PN_static_front_share] - ax * P[_PN_cg_height] / P[_PN_g_wheelbase]
    share_f = _mn(1.0, _mx(0.0, share))
    if na == 2 and I[_IN_load_split]:
        cap = t_min
        half = 2.0 * base
        w_mean = _fsum(w_mot, n, neu) / n
        if w_mean > 0.0:
            half = _mn(half, P[_PN_eff_half_power] / w_mean)
        want_f = _mn(cap, half * share_f)
        want_r = _mn(cap, half - want_f)
        mean[0] = _mn(cap, half - want_r)
        mean[1] = want_r

    r_ref, m_yaw = 0.0, 0.0
    diff = np.zeros(2)
    total_mean = _fsum(mean, na, neu)
    if I[_IN_tv_on]:
        if abs(v) >= P[_PN_tv_min_speed] and total_mean > 0.0:
            delta = steer / P[_PN_steering_ratio]
            denom = P[_PN_wheelbase] + P[_PN_tv_K] * v * v
            r = v * delta / denom if denom > 1e-6 else 0.0
            r_max = P[_PN_tv_amax] / _mx(abs(v), 1e-3)
            r_ref = _mx(-r_max, _mn(r_max, r))
            err = r_ref - yaw
            tv_integral += err * dt
            ki, m_max = P[_PN_tv_ki], P[_PN_tv_max]
            if ki > 0.0:
                lim = m_max / ki
                tv_integral = _mx(-lim, _mn(lim, tv_integral))
            m_yaw = P[_PN_tv_kp] * err + ki * tv_integral
            m_yaw = _mx(-m_max, _mn(m_max, m_yaw))
            for a in range(na):
                track = P[_PN_rear_track] if I[_IN_axle0_rear + 3 * a] else P[_PN_front_track]
                m_a = m_yaw if na == 1 else m_yaw * mean[a] / total_mean
                diff[a] = m_a * 2.0 * P[_PN_wheel_radius] / track / P[_PN_n_eta]
        else:
            tv_integral = 0.0
    t_mot = np.zeros(n)
    for a in range(na):
        il, ir = I[_IN_axle0_il + 3 * a], I[_IN_axle0_ir + 3 * a]
        t_mot[il], t_mot[ir] = _split(mean[a], diff[a], t_max[il], t_max[ir])

    # Traction control (the slip ratios whether it is on or not).
    slip = np.empty(n)
    tc_new = state[1 : 1 + n]
    for i in range(n):
        tc_new[i] = tc_in[i]
    radius = P[_PN_wheel_radius]
    floor = P[_PN_tc_floor]
    delta = steer / P[_PN_steering_ratio]
    tc_on = I[_IN_tc_on]
    for i in range(n):
        front = I[_I_WHEEL + 3 * i + 1]
        half_track = 0.5 * (P[_PN_front_track] if front else P[_PN_rear_track])
        y_side = half_track if I[_I_WHEEL + 3 * i + 2] else -half_track
        v_wheel = v - yaw * y_side
        if front and delta != 0.0:
            v_lat = (ey0 * vx + ey1 * vy + ey2 * vz) + yaw * P[_PN_front_axle_x]
            v_wheel = v_wheel * math.cos(delta) + v_lat * math.sin(delta)
        slip[i] = (w_wheel[i] * radius - v_wheel) / _mx(abs(v_wheel), floor)
        if not tc_on:
            continue
        err = w_wheel[i] - (v_wheel + P[_PN_tc_target] * _mx(abs(v_wheel), floor)) / radius
        tc_new[i] = _mx(0.0, tc_new[i] + err * dt)
        ki = P[_PN_tc_ki]
        if ki > 0.0:
            tc_new[i] = _mn(tc_new[i], P[_PN_peak_torque] * ratio / ki)
        cut_wheel = _mx(0.0, P[_PN_tc_kp] * err + ki * tc_new[i])
        t_mot[i] = _mx(0.0, t_mot[i] - cut_wheel / P[_PN_n_eta])

    if I[_IN_regen_on] and brake_n > 0.0:
        fade = _mn(1.0, _mx(0.0, abs(v) / P[_PN_rg_min_speed] - 1.0))
        req = P[_PN_rg_max] * _mn(1.0, brake_n / P[_PN_rg_pedal]) * fade
        for i in range(n):
            w = w_mot[i]
            t_mot[i] = -math.copysign(_mn(req, t_max[i]), w) if w != 0.0 else 0.0

    limit, regen_limit = P[_PN_power_limit], P[_PN_regen_limit]
    if has_limits:
        limit = _mn(limit, limits[0])
        regen_limit = _mn(regen_limit, limits[1])
    p_batt, scale = _power_cap(t_mot, w_mot, limit, regen_limit, P, T, I)

    to_rpm = P[_PN_to_rpm]
    for i in range(n):
        t, w = t_mot[i], w_mot[i]
        tw = t * ratio * eta_g if t * w >= 0.0 else t * ratio / eta_g
        out[i] = tw
        out[n + i] = w * to_rpm
        out[2 * n + i] = t
        out[3 * n + 1 + i] = tw
        out[4 * n + 4 + i] = slip[i]
    out[3 * n] = p_batt
    out[4 * n + 1] = scale
    out[4 * n + 2] = r_ref
    out[4 * n + 3] = m_yaw
    state[0] = tv_integral
    state[1 + n] = v
    state[2 + n] = ax


def _battery_step(soc, power, P, T, I, limits):  # noqa: N803
    """``BatterySystem.step``: the state of charge after one step at ``power``; the limits at it into ``limits``."""
    o, nb = I[_IN_ocv_s], I[_IN_ocv_n]
    r = P[_PN_b_r]
    e = _ocv(soc, T, o, nb)
    disc = e * e - 4.0 * r * power
    if disc < 0.0:
        i = e / (2.0 * r)
    else:
        i = 2.0 * power / (e + math.sqrt(disc))
    soc_new = soc - i * P[_PN_b_dt] / P[_PN_b_capacity]
    e = _ocv(soc_new, T, o, nb)
    dis = 0.0
    if soc_new > 0.0:
        vmin = P[_PN_b_vmin]
        if e > vmin:
            c = P[_PN_b_imax_d]
            if r > 0.0:
                c = _mn(_mn(c, (e - vmin) / r), e / (2.0 * r))
            dis = _mx(0.0, c * (e - c * r))
    chg = 0.0
    if not soc_new >= P[_PN_b_regen_max_soc]:
        vmax = P[_PN_b_vmax]
        c = P[_PN_b_imax_c]
        if r > 0.0:
            c = _mn(c, _mx(0.0, (vmax - e) / r))
        elif e >= vmax:
            c = 0.0
        chg = _mx(0.0, c * (e + c * r))
    limits[0] = dis
    limits[1] = chg
    return soc_new


def _battery_channels(soc, channels, limits, P, T, I, out):  # noqa: N803
    """``BatterySystem.channels`` into ``out``: the pack's operating point at ``soc`` and the powertrain's
    ``channels``, the motors' and inverters' loss, the limits."""
    r = P[_PN_b_r]
    p = channels[I[_IN_i_power]]
    e = _ocv(soc, T, I[_IN_ocv_s], I[_IN_ocv_n])
    disc = e * e - 4.0 * r * p
    if disc < 0.0:
        i = e / (2.0 * r)
    else:
        i = 2.0 * p / (e + math.sqrt(disc))
    m = I[_IN_n_motors]
    shaft = 0.0
    if m > 0:
        shaft = 0.0 + channels[I[_I_MOTORS]] * channels[I[_I_MOTORS + 1]] * P[_PN_rpm_to_radps]
        if I[_IN_neumaier]:
            work = np.empty(m)
            for k in range(m):
                work[k] = channels[I[_I_MOTORS + 2 * k]] * channels[I[_I_MOTORS + 2 * k + 1]] * P[_PN_rpm_to_radps]
            shaft = _fsum(work, m, 1)
        else:
            for k in range(1, m):
                shaft += channels[I[_I_MOTORS + 2 * k]] * channels[I[_I_MOTORS + 2 * k + 1]] * P[_PN_rpm_to_radps]
    out[0] = e - i * r
    out[1] = i
    out[2] = soc
    out[3] = i * i * r
    out[4] = p - shaft
    out[5] = limits[0]
    out[6] = limits[1]


def _step(x, steer, throttle, pedal, head, mem, torques, channels, limits, dt, integrate, i_pt, i_soc, P, T, I):  # noqa: N803, E501
    """One update of the whole-car force system's powertrain, on its discrete state in place.

    ``mem`` is the memory group (preset to the current values; ``head`` goes into its start: the tire
    deflections and brake anchors), ``channels`` and ``limits`` the powertrain's channels and the
    battery's limits (preset likewise: read as the values before this update, then overwritten).
    """
    n = I[_IN_n]
    for k in range(head.shape[0]):
        mem[k] = head[k]
    old_limits = np.empty(2)
    has_battery = I[_IN_has_battery]
    if has_battery:
        old_limits[0] = limits[0]
        old_limits[1] = limits[1]
        if integrate:
            mem[i_soc] = _battery_step(mem[i_soc], channels[I[_IN_i_power]], P, T, I, limits)
    out = np.empty(n + channels.shape[0])
    state = np.empty(3 + n)
    _controller(
        x,
        throttle,
        pedal,
        steer,
        mem[i_pt],
        mem[i_pt + 1 : i_pt + 1 + n],
        dt if integrate else 0.0,
        mem[i_pt + 1 + n],
        mem[i_pt + 2 + n],
        old_limits,
        has_battery,
        P,
        T,
        I,
        out,
        state,
    )
    for k in range(n):
        torques[k] = out[k]
    for k in range(channels.shape[0]):
        channels[k] = out[n + k]
    for k in range(3 + n):
        mem[i_pt + k] = state[k]


_FUNCS = ("_mn", "_mx", "_fsum", "_bisect_right", "_interp", "_ocv", "_cell", "_eta", "_power", "_scaled")
_FUNCS += ("_scale_for", "_power_cap", "_torque_limit", "_split", "_controller", "_battery_step", "_battery_channels")
_FUNCS += ("_step",)
_COMPILED: dict | None = None


def _compiled() -> dict:
    """The kernels compiled (or loaded from numba's cache); each calls the others by their global names,
    so each is compiled in dependency order and replaces its Python function here."""
    global _COMPILED
    if _COMPILED is None:
        from numba import njit

        g = globals()
        out = {}
        for name in _FUNCS:
            g[name] = out[name] = njit(cache=True)(g[name])
        _COMPILED = out
    return _COMPILED


class CompiledPowertrain:
    """The compiled controller (and battery) of one car.

    :meth:`step` is the whole-car force system's update on its discrete-state views;
    :meth:`compute` and :meth:`battery_step` are the twins of ``PowertrainSystem.compute`` and
    ``BatterySystem.step`` (for the tests).
    """

    def __init__(self, P: np.ndarray, T: np.ndarray, I: np.ndarray, n: int, n_channels: int):  # noqa: N803
        self.P, self.T, self.I = P, T, I  # the kernels' parameter arrays
        self._n, self._n_ch = n, n_channels
        k = _compiled()
        # The whole-car update: kernel(*step's arguments, P, T, I), called directly (no wrapper: it runs every step).
        self.kernel = k["_step"]
        self._controller = k["_controller"]
        self._battery = k["_battery_step"]
        self._battery_ch = k["_battery_channels"]

    def step(self, x, steer, throttle, pedal, head, mem, torques, channels, limits, dt, integrate, i_pt, i_soc):
        """One update on the whole-car force system's discrete-state views (see ``_step``)."""
        P, T, I = self.P, self.T, self.I  # noqa: N806
        self.kernel(
            x, steer, throttle, pedal, head, mem, torques, channels, limits, dt, integrate, i_pt, i_soc, P, T, I
        )

    def _arrays(self):
        return self.P, self.T, self.I

    def compute(
        self, x, throttle, brake_N, steering_wheel_rad, tv_integral, tc_integral, dt, ax_state, power_limits_W=None
    ):
        """``PowertrainSystem.compute``'s answer: (outputs + channels, tv integral, tc integrals, ax state)."""
        n = self._n
        out = np.empty(n + self._n_ch)
        state = np.empty(3 + n)
        has = power_limits_W is not None
        limits = np.asarray(power_limits_W if has else (0.0, 0.0), dtype=float)
        self._controller(
            np.asarray(x, dtype=float),
            float(throttle),
            float(brake_N),
            float(steering_wheel_rad),
            float(tv_integral),
            np.asarray(tc_integral, dtype=float),
            float(dt),
            float(ax_state[0]),
            float(ax_state[1]),
            limits,
            has,
            *self._arrays(),
            out,
            state,
        )
        return out, float(state[0]), tuple(state[1 : 1 + n].tolist()), (float(state[1 + n]), float(state[2 + n]))

    def battery_channels(self, soc: float, powertrain_channels, limits, out: np.ndarray | None = None) -> np.ndarray:
        """``BatterySystem.channels``'s answer, into ``out`` if given (a float array of its 7 entries)."""
        if out is None:
            out = np.empty(7)
        self._battery_ch(soc, powertrain_channels, limits, self.P, self.T, self.I, out)
        return out

    def battery_step(self, soc: float, power_W: float) -> tuple[float, tuple[float, float]]:
        """``BatterySystem.step``'s answer for a terminal power: (new state of charge, (discharge, charge) limits)."""
        limits = np.empty(2)
        soc_new = self._battery(float(soc), float(power_W), *self._arrays(), limits)
        return soc_new, (float(limits[0]), float(limits[1]))


def _parameters(pt, battery) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The float, table and integer parameters of a :class:`PowertrainSystem` (and a ``BatterySystem``)."""
    d, geo = pt._pt, pt._geo
    motor, gb = d.motor, d.gearbox
    tv, tc, rg, acc = d.torque_vectoring, d.traction_control, d.regen, d.accumulator
    corners = pt.driven_corners
    P = np.zeros(len(_P_NAMES))  # noqa: N806
    values = {
        "peak_torque": motor.peak_torque_Nm,
        "peak_power": motor.peak_power_W,
        "w_max": motor.max_speed_rpm * RPM_TO_RADPS,
        "fade_w": motor.speed_limit_fade_rpm * RPM_TO_RADPS,
        "ratio": gb.ratio,
        "eta_g": gb.efficiency,
        "n_eta": gb.ratio * gb.efficiency,
        "to_rpm": 1.0 / RPM_TO_RADPS,
        "eff": motor.efficiency,
        "eff_half_power": 0.5 * acc.power_limit_W * motor.efficiency,
        "wheel_radius": geo.wheel_radius_m,
        "wheelbase": geo.wheelbase_m,
        "rear_track": geo.rear_track_m,
        "front_track": geo.front_track_m,
        "steering_ratio": geo.steering_ratio,
        "static_front_share": geo.static_front_share,
        "cg_height": geo.cg_height_m,
        "g_wheelbase": G * geo.wheelbase_m,
        "front_axle_x": geo.front_axle_x_m,
        "tau_ax": AX_FILTER_TAU_S,
        "tv_K": tv.target_understeer_gradient_rad_per_mps2,
        "tv_amax": tv.max_lateral_accel_mps2,
        "tv_kp": tv.kp_yaw_moment_Nm_per_radps,
        "tv_ki": tv.ki_yaw_moment_Nm_per_rad,
        "tv_max": tv.max_yaw_moment_Nm,
        "tv_min_speed": tv.min_speed_mps,
        "tc_target": tc.target_slip_ratio,
        "tc_floor": tc.slip_speed_floor_mps,
        "tc_kp": tc.kp_Nm_per_radps,
        "tc_ki": tc.ki_Nm_per_rad,
        "rg_max": rg.max_motor_torque_Nm,
        "rg_pedal": rg.pedal_force_for_max_N,
        "rg_min_speed": rg.min_speed_mps,
        "power_limit": acc.power_limit_W,
        "regen_limit": acc.regen_power_limit_W,
        "power_tol": POWER_TOLERANCE,
    }
    tables: list[float] = []
    ints = {
        "n": len(corners),
        "load_split": int(d.axle_split == "load"),
        "tv_on": int(d.torque_split == "torque_vectoring"),
        "tc_on": int(bool(tc.enabled)),
        "regen_on": int(bool(rg.enabled)),
        "mapped": int(callable(pt._eta)),
        "has_battery": int(battery is not None),
        "neumaier": int(sys.version_info >= (3, 12)),  # Python's float sum is compensated from 3.12
    }

    def table(name: str, xs, ys=None) -> None:
        ints[name] = len(tables)
        tables.extend(float(a) for a in xs)
        if ys is not None:
            tables.extend(float(b) for b in ys)

    table("thr_x", pt._map_x, pt._map_y)
    ints["thr_n"] = len(pt._map_x)
    if ints["mapped"]:
        em = pt._eta
        table("map_t", em._t)
        table("map_w", em._w)
        table("map_e", [e for row in em._eta for e in row])
        ints["map_nt"], ints["map_nw"] = len(em._t), len(em._w)
    if battery is not None:
        b = battery.battery
        table("ocv_s", b._soc, b._ocv)
        ints["ocv_n"] = len(b._soc)
        ints["i_power"] = battery._i_power
        ints["n_motors"] = len(battery._motors)
        values.update(
            b_r=b.resistance_ohm,
            b_capacity=b.capacity_C,
            b_imax_d=b.max_discharge_current_A,
            b_imax_c=b.max_charge_current_A,
            b_vmin=b.min_voltage_V,
            b_vmax=b.max_voltage_V,
            b_regen_max_soc=b.definition.regen_max_soc,
            b_dt=battery._dt,
            rpm_to_radps=RPM_TO_RADPS,
        )
    axles = [(rear, pair) for rear, pair in ((0, ("fl", "fr")), (1, ("rl", "rr"))) if pair[0] in corners]
    ints["n_axles"] = len(axles)
    for a, (rear, (left, right)) in enumerate(axles):
        ints[f"axle{a}_rear"] = rear
        ints[f"axle{a}_il"] = corners.index(left)
        ints[f"axle{a}_ir"] = corners.index(right)
    for name, value in values.items():
        P[_PN[name]] = float(value)
    I = np.zeros(_N_I, dtype=np.int64)  # noqa: N806
    for name, value in ints.items():
        I[_IN[name]] = int(value)
    for i, (c, iv) in enumerate(zip(corners, pt._iv)):
        I[_I_WHEEL + 3 * i : _I_WHEEL + 3 * i + 3] = (iv, c[0] == "f", c[1] == "l")
    I[_I_CHASSIS:_I_MOTORS] = pt._chassis.indices
    for k, (it, iw) in enumerate(battery._motors if battery is not None else ()):
        I[_I_MOTORS + 2 * k : _I_MOTORS + 2 * k + 2] = (it, iw)
    return P, np.array(tables + [0.0]), I


def compile_powertrain(powertrain, battery=None) -> CompiledPowertrain | None:
    """The compiled twin of a :class:`~fst_drake.forces.powertrain.PowertrainSystem` (and its
    :class:`~fst_drake.forces.battery_system.BatterySystem`), or None without numba."""
    if not numba_available() or len(powertrain.driven_corners) > 4:
        return None
    P, T, I = _parameters(powertrain, battery)  # noqa: N806
    n, n_ch = powertrain.state_layout
    try:  # compile (or load) now: a failure keeps the Python path
        compiled = CompiledPowertrain(P, T, I, n, n_ch)
        x = np.zeros(1 + int(max(I[_I_CHASSIS:_I_MOTORS].max(), max(powertrain._iv))))
        x[int(I[_I_CHASSIS])] = 1.0
        compiled.compute(x, 0.5, 0.0, 0.0, 0.0, (0.0,) * n, 0.0, (0.0, 0.0), (1.0, 1.0) if battery else None)
        mem = np.zeros(4 + n)  # the whole-car update: no head, the memory [tv, tc (n), ax (2), soc]
        compiled.step(x, 0.0, 0.5, 0.0, np.zeros(0), mem, np.zeros(n), np.zeros(n_ch), np.ones(2), 1e-3, True, 0, 3 + n)
        if battery is not None:
            compiled.battery_step(battery.battery.initial_soc, 0.0)
            compiled.battery_channels(battery.battery.initial_soc, np.zeros(n_ch), np.zeros(2))
    except Exception:  # noqa: BLE001
        return None
    return compiled
