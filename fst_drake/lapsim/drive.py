"""The envelope's power chain: what of the battery's power limit drives the car, quasi-steady.

The multibody car's chain, followed link by link at a speed ``v`` on the
envelope's speed grid, the car accelerating at ``a`` on a straight:

1. the battery's terminals give at most ``power_limit_W`` (FS: 80 kW); the
   motors with their inverters turn it into shaft power through their
   efficiency (a constant: ``P eta``; a map: the torque whose ``T w / eta(T, w)``
   summed over the motors is the limit, found by bisection), shared equally by
   the driven wheels; each motor is also held to its own torque curve
   (:func:`fst_drake.forces.powertrain.motor_torque_limit`) at its shaft speed
   ``w_m = ratio w``;
2. the gearbox passes ``eta_gear`` of it: the wheel torque ``T_w``;
3. the wheel spins faster than it rolls: ``w = v (1 + kappa) / R_e`` with the
   tire's slip ratio ``kappa`` at the force it carries (the .tir file's pure
   longitudinal curve at the wheel's load) and its effective rolling radius
   ``R_e`` (the .tir file's vertical model), so at a power limit ``T_w = P / w``
   is that much less torque than ``P / (v / r)``;
4. the wheel's torque balance: ``T_w = F_x r_l + |M_y| + I a / R_e`` (the road's
   force on the loaded radius ``r_l``, the rolling resistance moment, the spin-up
   of the wheel and, on a driven wheel, the motor's rotor reflected through the
   gear, ``I_rotor ratio^2``); an undriven wheel has ``T_w = 0``;
5. the car: ``m a = sum F_x - D`` (drag ``D``), the axle loads with the
   longitudinal transfer ``m a h / l``.

Steps 3-5 hold ``a`` and the slip on both sides: a fixed-point iteration.
What is left out: the traction controller's own margin below the peak (the
traction limit is the envelope's other branch), the driveshafts' and bearings'
losses beyond the gearbox efficiency.
"""

from __future__ import annotations

import dataclasses as dc

import numpy as np

from fst_drake.vehicle.powertrain_def import RPM_TO_RADPS

# Loads the radii are tabulated at, N (a wheel's load on an FS car: 200-2500 N; held beyond).
_LOADS_N = np.linspace(100.0, 4000.0, 14)
# Speeds the radii are tabulated at, m/s (the tire grows with its spin).
_RADIUS_SPEEDS_MPS = np.linspace(0.0, 50.0, 11)
_ITERATIONS = 40


@dc.dataclass
class Drive:
    """The motors' drive on a straight at each speed of the grid."""

    ax_mps2: np.ndarray  # the car's acceleration at full throttle, drag included, m/s^2
    wheel_power_W: np.ndarray  # at the driven wheels' hubs: torque x spin, all of them
    road_power_W: np.ndarray  # the driven tires' force x the car's speed
    slip_ratio: np.ndarray  # of a driven wheel
    v_max_mps: float  # the car's speed at the motors' top speed, rolling free


def _radius_tables(tire):
    """(effective rolling radius, loaded radius) as functions of (load, speed), from the .tir file's
    vertical model, tabulated once (its loaded radius is a root search)."""
    from fst_drake.tires.vertical import VerticalModel

    vm = VerticalModel(tire.c, tire.tir)
    r0 = tire.c.R0
    re = np.empty((len(_RADIUS_SPEEDS_MPS), len(_LOADS_N)))
    rl = np.empty_like(re)
    for i, vs in enumerate(_RADIUS_SPEEDS_MPS):
        w = vs / r0
        for j, fz in enumerate(_LOADS_N):
            re[i, j] = vm.effective_radius(float(fz), w)
            rl[i, j] = vm.loaded_radius(float(fz), w)

    def at(table, fz, v):
        rows = np.array([np.interp(fz, _LOADS_N, row) for row in table])  # (speeds, n)
        k = np.clip(np.searchsorted(_RADIUS_SPEEDS_MPS, v) - 1, 0, len(_RADIUS_SPEEDS_MPS) - 2)
        f = np.clip((v - _RADIUS_SPEEDS_MPS[k]) / np.diff(_RADIUS_SPEEDS_MPS)[k], 0.0, 1.0)
        n = np.arange(len(v))
        return rows[k, n] * (1.0 - f) + rows[k + 1, n] * f

    return (lambda fz, v: at(re, fz, v)), (lambda fz, v: at(rl, fz, v))


class _SlipTable:
    """The slip ratio at which a tire carries a longitudinal force, from its pure-slip curves tabulated once
    on a load grid (each load's rising branch against the force as a fraction of that load's peak; the
    peak's slip where the force is more; negative forces braking)."""

    _FRACTIONS = np.linspace(0.0, 1.0, 201)

    def __init__(self, tire):
        kap = np.linspace(0.0, 0.3, 301)
        self.peak = {}
        self.table = {}
        for side in (1.0, -1.0):
            fx = side * tire.evaluate(_LOADS_N[:, None], side * kap[None, :], 0.0, 0.0).Fx
            k_peak = np.argmax(fx, axis=1)
            self.peak[side] = fx[np.arange(len(_LOADS_N)), k_peak]
            rows = []
            for j, k in enumerate(k_peak):
                rising = np.maximum.accumulate(fx[j, : k + 1]) / max(self.peak[side][j], 1e-9)
                rows.append(side * np.interp(self._FRACTIONS, rising, kap[: k + 1]))
            self.table[side] = np.array(rows)

    def __call__(self, fz: np.ndarray, fx: np.ndarray) -> np.ndarray:
        side = np.where(fx >= 0.0, 1.0, -1.0)
        out = np.empty(len(fz))
        j = np.clip(np.searchsorted(_LOADS_N, fz) - 1, 0, len(_LOADS_N) - 2)
        u = np.clip((fz - _LOADS_N[j]) / (_LOADS_N[j + 1] - _LOADS_N[j]), 0.0, 1.0)
        n = len(self._FRACTIONS) - 1
        for sd in (1.0, -1.0):
            sel = side == sd
            if not sel.any():
                continue
            tab, pk = self.table[sd], self.peak[sd]
            jj, uu = j[sel], u[sel]
            kap = np.zeros(int(sel.sum()))
            for row, w in ((jj, 1.0 - uu), (jj + 1, uu)):
                r = np.clip(np.abs(fx[sel]) / np.maximum(pk[row], 1e-9), 0.0, 1.0) * n
                i = np.minimum(r.astype(int), n - 1)
                f = r - i
                kap += w * (tab[row, i] * (1.0 - f) + tab[row, i + 1] * f)
            out[sel] = kap
        return out


def _shaft_torque_at_battery_limit(pt, w_m: np.ndarray, n_motors: int) -> np.ndarray:
    """The torque each motor gives at shaft speed ``w_m`` with the motors together drawing the battery's
    limit, N m (no limit: inf). With an efficiency map: the motor controller's own power cap
    (:func:`fst_drake.forces.motor_efficiency.apply_power_cap_mapped_n`) on the torque that would draw
    the limit at an efficiency of one (the most it can be)."""
    p = pt.accumulator.power_limit_W
    em = pt.motor.efficiency_map
    wm = np.maximum(w_m, 1e-6)
    if em is None:
        return p * pt.motor.efficiency / n_motors / wm
    from fst_drake.forces.motor_efficiency import EfficiencyMap, apply_power_cap_mapped_n

    eta = EfficiencyMap(em)
    out = np.empty(len(wm))
    for i, w in enumerate(wm.tolist()):
        torques, _, _ = apply_power_cap_mapped_n([p / n_motors / w] * n_motors, [w] * n_motors, eta, p, 0.0)
        out[i] = torques[0]
    return out


def motor_drive(vehicle, tires: dict, v, m: float, h: float, l: float, fz_f0, fz_r0, drag) -> Drive:
    """The car's acceleration on a straight at full throttle at each speed ``v`` (see the module's
    docstring), with ``tires`` the axles' :class:`~fst_drake.tires.magic_formula.TireModel` (the road's
    friction in them), ``m``, ``h``, ``l`` the car's mass, CG height and wheelbase, ``fz_f0`` and
    ``fz_r0`` the axle loads without transfer and ``drag`` the drag, N, at each ``v``."""
    from fst_drake.forces.powertrain import motor_torque_limit

    pt = vehicle.powertrain
    mo, gb = pt.motor, pt.gearbox
    v = np.asarray(v, float)
    driven = pt.driven_corners
    n_driven = {ax: sum(c[0] == ax[0] for c in driven) for ax in ("front", "rear")}
    n_motors = len(driven)
    radii = {ax: _radius_tables(tires[ax]) for ax in ("front", "rear")}
    slip = {ax: _SlipTable(tires[ax]) for ax in ("front", "rear")}
    spin = {
        ax: float(getattr(vehicle, ax).unsprung.wheel_inertia[1])
        + (pt.reflected_rotor_inertia_kgm2 if n_driven[ax] else 0.0)
        for ax in ("front", "rear")
    }
    torque_curve = np.vectorize(lambda w: motor_torque_limit(float(w), mo))
    a = np.zeros_like(v)
    kappa = {ax: np.zeros_like(v) for ax in ("front", "rear")}
    for _ in range(_ITERATIONS):
        fx_sum = np.zeros_like(v)
        wheel_power = np.zeros_like(v)
        road_power = np.zeros_like(v)
        for ax, fz0, sign in (("front", fz_f0, -1.0), ("rear", fz_r0, 1.0)):
            fz = np.maximum(0.5 * (fz0 + sign * m * a * h / l), 50.0)
            re_of, rl_of = radii[ax]
            re, rl = re_of(fz, v), rl_of(fz, v)
            w = v * (1.0 + kappa[ax]) / re
            my = np.abs(tires[ax].evaluate(fz, kappa[ax], 0.0, 0.0, Vx=np.maximum(v, 1.0)).My)
            t_w = np.zeros_like(v)
            if n_driven[ax]:
                w_m = w * gb.ratio
                t_m = np.minimum(torque_curve(w_m), _shaft_torque_at_battery_limit(pt, w_m, n_motors))
                t_w = t_m * gb.ratio * gb.efficiency
            fx = (t_w - my - spin[ax] * a / re) / rl
            # Half steps: near the tire's peak the slip rises steeply with the force and full steps cycle.
            kappa[ax] = 0.5 * (kappa[ax] + slip[ax](fz, fx))
            fx_sum += 2.0 * fx
            wheel_power += n_driven[ax] * t_w * w
            road_power += n_driven[ax] * fx * v
        a = 0.5 * (a + (fx_sum - drag) / m)
    re_static = radii["rear"][0](np.maximum(0.5 * np.asarray(fz_r0, float), 50.0), v)
    v_max = float(mo.max_speed_rpm * RPM_TO_RADPS / gb.ratio * float(np.mean(re_static)))
    return Drive(
        ax_mps2=a, wheel_power_W=wheel_power, road_power_W=road_power, slip_ratio=kappa["rear"], v_max_mps=v_max
    )
