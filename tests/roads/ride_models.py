"""Independent linear ride models of the built-in car for the four-post and ride tests.

The thesis's vibrational model: a rigid sprung body (heave, pitch, roll) on four
suspension springs and dampers, four unsprung masses on tire springs (9 DOF),
and its quarter of one corner (2 DOF). Parameters come from the vehicle
description and the rigid K&C kinematics (motion ratios at design), never from
a four-post run:

- sprung body: chassis, driver, rack and rockers (mass, CG, pitch and roll
  inertia about the combined CG, parallel-axis theorem);
- unsprung mass per corner: upright and wheel;
- wheel rate: spring rate x motion ratio^2; anti-roll bar: its rate x
  (bar ratio x rocker rate)^2 on the left-right difference of travel; wheel damping: the
  mean of the damper's bump and rebound low-speed slopes x motion ratio^2;
- tire rate: the tangent of the .tir vertical model at the static corner load;
  tire damping VERTICAL_DAMPING.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

import numpy as np

from fst_drake.constants import G
from fst_drake.plant.layout import CORNERS


@dataclass
class RideParameters:
    m_s: float
    cg: np.ndarray
    I_pitch: float
    I_roll: float
    m_u: dict
    xy: dict  # corner -> (x, y) of the wheel centre
    k_w: dict
    c_w: dict
    k_t: dict
    c_t: dict
    k_arb: dict  # axle -> wheel-level rate on the left-right travel difference, N/m

    def corner_sprung_mass(self, corner: str) -> float:
        """The sprung mass statically on one corner (lever rule on the axles, half per side)."""
        xf, xr = self.xy["fl"][0], self.xy["rl"][0]
        share_front = (self.cg[0] - xr) / (xf - xr)
        return 0.5 * self.m_s * (share_front if corner[0] == "f" else 1.0 - share_front)


def _slope(table) -> float:
    (x0, y0), (x1, y1) = table[0], table[1]
    return (y1 - y0) / (x1 - x0)


@functools.cache
def parameters() -> RideParameters:
    from fst_drake.assembly.car_diagram import load_tire_models
    from fst_drake.kc.kinematic_tests import KinematicRig
    from fst_drake.kc.run import rigid_car
    from fst_drake.tires.vertical import VerticalModel
    from fst_drake.vehicle.vehicle import DEFAULT_VEHICLE_DIR, load_vehicle

    v = load_vehicle(DEFAULT_VEHICLE_DIR)
    car = rigid_car(v)
    rig = KinematicRig(car)
    row = rig.point("design", dict(rig.z0))
    ch = v.chassis
    # Sprung parts: (mass, CG, inertia about own CG as [Ixx, Iyy]).
    parts = [
        (ch.sprung.mass, np.asarray(ch.sprung.cg, float), ch.sprung.inertia[:2]),
        (ch.driver.mass, np.asarray(ch.driver.cg, float), ch.driver.inertia[:2]),
        (v.steering.rack_mass, np.array([0.0, 0.0, 0.2]), [0.0, 0.0]),
    ]
    for c in CORNERS:
        pts = car.corners[c].geometry.points
        pivot = next((pts[k] for k in pts if k.startswith("rocker")), pts["pushrod_inboard"])
        parts.append((v.axle(c).rocker.mass, np.asarray(pivot, float), [0.0, 0.0]))
    m_s = sum(p[0] for p in parts)
    cg = sum(p[0] * p[1] for p in parts) / m_s
    I_roll = sum(p[2][0] + p[0] * ((p[1][1] - cg[1]) ** 2 + (p[1][2] - cg[2]) ** 2) for p in parts)
    I_pitch = sum(p[2][1] + p[0] * ((p[1][0] - cg[0]) ** 2 + (p[1][2] - cg[2]) ** 2) for p in parts)
    tires = load_tire_models(v)
    m_u, xy, k_w, c_w, k_t, c_t = {}, {}, {}, {}, {}, {}
    for c in CORNERS:
        ci = car.corners[c]
        m_u[c] = ci.upright.default_mass() + ci.wheel.default_mass()
        wc = ci.geometry.wheel_center
        xy[c] = (float(wc[0]), float(wc[1]))
        mr = row[f"{c}_motion_ratio"]
        co = v.axle(c).coilover
        k_w[c] = co.spring.rate * mr**2
        c_w[c] = 0.5 * (_slope(co.damper.bump) + _slope(co.damper.rebound)) * mr**2
    k_arb = {}
    for axle, (l, _r) in (("front", ("fl", "fr")), ("rear", ("rl", "rr"))):
        # Bar twist = arb_ratio x rocker angle per side (forces/suspension.py); rocker angle per wheel travel.
        rate = float(rig.solver.motion(l).rocker_rate) * car.corners[l].rocker_kin.arb_ratio
        k_arb[axle] = car.arb_rates[axle] * rate**2
    p = RideParameters(m_s, cg, I_pitch, I_roll, m_u, xy, k_w, c_w, {}, {}, k_arb)
    for c in CORNERS:
        vm = VerticalModel(tires[c].c, tires[c].tir, tires[c].pressure_Pa)
        load = (p.corner_sprung_mass(c) + m_u[c]) * G
        rho = vm.deflection(load)
        eps = 1e-5
        k_t[c] = (vm.static_load(rho + eps) - vm.static_load(rho - eps)) / (2 * eps)
        c_t[c] = vm.damping
    p.k_t, p.c_t = k_t, c_t
    return p


def nine_dof_matrices(p: RideParameters):
    """M, C, K of q = [z_cg, pitch (nose down +), roll (right down +), z_u fl fr rl rr], and the pad input
    matrices Kp, Cp (forces per pad displacement and velocity)."""
    n = 7
    M = np.diag([p.m_s, p.I_pitch, p.I_roll] + [p.m_u[c] for c in CORNERS])
    K = np.zeros((n, n))
    C = np.zeros((n, n))
    Kp = np.zeros((n, 4))
    Cp = np.zeros((n, 4))
    rows = {}
    for i, c in enumerate(CORNERS):
        x, y = p.xy[c]
        a = np.zeros(n)
        a[0], a[1], a[2] = 1.0, -(x - p.cg[0]), (y - p.cg[1])  # body point's height
        a[3 + i] = -1.0  # suspension travel = body point - wheel
        rows[c] = a
        K += p.k_w[c] * np.outer(a, a)
        C += p.c_w[c] * np.outer(a, a)
        # Tire: k_t (z_u - z_pad)
        K[3 + i, 3 + i] += p.k_t[c]
        C[3 + i, 3 + i] += p.c_t[c]
        Kp[3 + i, i] = p.k_t[c]
        Cp[3 + i, i] = p.c_t[c]
    for axle, (l, r) in (("front", ("fl", "fr")), ("rear", ("rl", "rr"))):
        d = rows[l] - rows[r]
        K += p.k_arb[axle] * np.outer(d, d)
    return M, C, K, Kp, Cp


def nine_dof_frf(p: RideParameters, f_hz: np.ndarray, pads: np.ndarray) -> np.ndarray:
    """Complex response of q (7 x len(f)) per unit of the pad pattern ``pads`` (fl, fr, rl, rr)."""
    M, C, K, Kp, Cp = nine_dof_matrices(p)
    out = np.empty((7, len(f_hz)), complex)
    for j, f in enumerate(f_hz):
        w = 2 * np.pi * f
        out[:, j] = np.linalg.solve(K - w * w * M + 1j * w * C, (Kp + 1j * w * Cp) @ pads)
    return out


def quarter_car_frf(p: RideParameters, corner: str, f_hz: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(z_sprung / z_pad, z_unsprung / z_pad) of the corner's 2-DOF quarter car."""
    ms, mu = p.corner_sprung_mass(corner), p.m_u[corner]
    kw, cw, kt, ct = p.k_w[corner], p.c_w[corner], p.k_t[corner], p.c_t[corner]
    hs, hu = [], []
    for f in f_hz:
        w = 2 * np.pi * f
        A = np.array(
            [
                [kw - w * w * ms + 1j * w * cw, -(kw + 1j * w * cw)],
                [-(kw + 1j * w * cw), kw + kt - w * w * mu + 1j * w * (cw + ct)],
            ]
        )
        s = np.linalg.solve(A, np.array([0.0, kt + 1j * w * ct]))
        hs.append(s[0])
        hu.append(s[1])
    return np.array(hs), np.array(hu)


def quarter_car_undamped(p: RideParameters, corner: str) -> tuple[float, float]:
    """The quarter car's two undamped natural frequencies (ride, wheel hop), Hz."""
    ms, mu = p.corner_sprung_mass(corner), p.m_u[corner]
    kw, kt = p.k_w[corner], p.k_t[corner]
    M = np.diag([ms, mu])
    K = np.array([[kw, -kw], [-kw, kw + kt]])
    w2 = np.sort(np.linalg.eigvals(np.linalg.solve(M, K)).real)
    return tuple(float(np.sqrt(x) / (2 * np.pi)) for x in w2)
