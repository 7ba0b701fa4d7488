"""Independent linear ride models of the built-in car for the four-post and ride tests.

The thesis's vibrational model: a rigid sprung body (heave, pitch, roll) on four
suspension springs and dampers, four unsprung masses on tire springs (9 DOF),
and its quarter of one corner (2 DOF); and the 9-DOF model completed by the
car's lateral side (:func:`complete_matrices`: the body's sway and yaw on the
standing tires' lateral stiffness, through the suspension's kinematic lateral
rates), which a rig whose pads hold the tires needs for roll. Parameters come from the vehicle
description and the rigid K&C kinematics (motion ratios at design), never from
a four-post run:

- sprung body: chassis, driver, rack and rockers (mass, CG, pitch and roll
  inertia about the combined CG, parallel-axis theorem);
- unsprung mass per corner: upright and wheel;
- wheel rate: spring rate x motion ratio^2; anti-roll bar: its rate x
  (bar ratio x rocker rate)^2 on the left-right difference of travel; wheel damping: the
  mean of the damper's bump and rebound low-speed slopes x motion ratio^2;
- tire rate: the tangent of the .tir vertical model at the static corner load;
  tire damping VERTICAL_DAMPING;
- the lateral side: yaw inertia and the roll-yaw product of inertia of the same parts;
  the upright's and wheel's inertia about x; per corner the contact point's and the
  wheel centre's lateral motion and the upright's rotation about x per metre of wheel
  rise (the K&C rig's rigid kinematics at design); the standing tire's lateral
  stiffness (the carcass stiffness of the .tir file, LATERAL_STIFFNESS and PCFY*) and
  its low-speed damping (the tire system's rule, fst_drake/tires/transient.py).
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

import numpy as np

from fst_drake.constants import G
from fst_drake.plant.layout import CORNERS

TIME_STEP_S = 0.002  # scenarios/four_post.yaml's plant step (the standing tire's damping cap depends on it)
LOW_SPEED_DAMPING_RATIO = 0.5  # TireSystem's default, as the car diagram builds it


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
    # The lateral side of the car, for the complete model (:func:`complete_matrices`):
    I_yaw: float = 0.0
    I_xz: float = 0.0  # product of inertia -sum m dx dz about the CG (the tensor's xz entry)
    I_u_roll: dict | None = None  # corner -> unsprung (upright + wheel) inertia about its own x axis
    z_cp: dict | None = None  # corner -> height of the contact point at design
    z_wc: dict | None = None  # corner -> height of the wheel centre at design
    patch_dy: dict | None = None  # corner -> contact point's lateral motion per metre of wheel rise
    centre_dy: dict | None = None  # corner -> wheel centre's lateral motion per metre of wheel rise
    camber_roll: dict | None = None  # corner -> upright's rotation about x per metre of wheel rise, rad/m
    k_y: dict | None = None  # corner -> the standing tire's lateral (carcass) stiffness, N/m
    c_y: dict | None = None  # corner -> the standing tire's lateral damping, N s/m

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
    from fst_drake.tires.transient import SlipDynamics
    from fst_drake.tires.vertical import VerticalModel
    from fst_drake.vehicle.vehicle import DEFAULT_VEHICLE_DIR, load_vehicle

    v = load_vehicle(DEFAULT_VEHICLE_DIR)
    car = rigid_car(v)
    rig = KinematicRig(car)
    row = rig.point("design", dict(rig.z0))
    ch = v.chassis
    # Sprung parts: (mass, CG, inertia about own CG as [Ixx, Iyy, Izz]).
    parts = [
        (ch.sprung.mass, np.asarray(ch.sprung.cg, float), ch.sprung.inertia[:3]),
        (ch.driver.mass, np.asarray(ch.driver.cg, float), ch.driver.inertia[:3]),
        (v.steering.rack_mass, np.array([0.0, 0.0, 0.2]), [0.0, 0.0, 0.0]),
    ]
    for c in CORNERS:
        pts = car.corners[c].geometry.points
        pivot = next((pts[k] for k in pts if k.startswith("rocker")), pts["pushrod_inboard"])
        parts.append((v.axle(c).rocker.mass, np.asarray(pivot, float), [0.0, 0.0, 0.0]))
    m_s = sum(p[0] for p in parts)
    cg = sum(p[0] * p[1] for p in parts) / m_s
    I_roll = sum(p[2][0] + p[0] * ((p[1][1] - cg[1]) ** 2 + (p[1][2] - cg[2]) ** 2) for p in parts)
    I_pitch = sum(p[2][1] + p[0] * ((p[1][0] - cg[0]) ** 2 + (p[1][2] - cg[2]) ** 2) for p in parts)
    I_yaw = sum(p[2][2] + p[0] * ((p[1][0] - cg[0]) ** 2 + (p[1][1] - cg[1]) ** 2) for p in parts)
    I_xz = -sum(p[0] * (p[1][0] - cg[0]) * (p[1][2] - cg[2]) for p in parts)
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
    p = RideParameters(m_s, cg, I_pitch, I_roll, m_u, xy, k_w, c_w, {}, {}, k_arb, I_yaw=I_yaw, I_xz=I_xz)
    p.I_u_roll, p.z_cp, p.z_wc, p.patch_dy, p.centre_dy, p.camber_roll, p.k_y, p.c_y = ({} for _ in range(8))
    for c in CORNERS:
        vm = VerticalModel(tires[c].c, tires[c].tir, tires[c].pressure_Pa)
        load = (p.corner_sprung_mass(c) + m_u[c]) * G
        rho = vm.deflection(load)
        eps = 1e-5
        k_t[c] = (vm.static_load(rho + eps) - vm.static_load(rho - eps)) / (2 * eps)
        c_t[c] = vm.damping
        # The lateral side: the suspension's kinematic rates at design (the K&C rig's rigid car) and the
        # standing tire, a spring of its carcass stiffness with the low-speed damping of the tire system.
        ci = car.corners[c]
        motion = rig.solver.motion(c)
        wheel = ci.wheel
        I_u = ci.upright.default_rotational_inertia().CopyToFullMatrix3()[0, 0]
        p.I_u_roll[c] = float(I_u + wheel.default_rotational_inertia().CopyToFullMatrix3()[0, 0])
        p.z_cp[c] = float(row[f"{c}_contact_z_m"])
        p.z_wc[c] = float(row[f"{c}_centre_z_m"])
        p.patch_dy[c] = float(row[f"{c}_patch_dy_per_dz"])
        p.centre_dy[c] = float(row[f"{c}_centre_dy_per_dz"])
        p.camber_roll[c] = float(motion.omega[0])
        spin = float(wheel.default_rotational_inertia().CopyToFullMatrix3()[1, 1])
        sd = SlipDynamics(tires[c].c, TIME_STEP_S, spin, wheel.default_mass(), pressure_Pa=tires[c].pressure_Pa)
        # (The standing tire's lateral force is Cy v + c_y dv/dt, v the patch's lateral deflection.)
        p.k_y[c] = sd.carcass_stiffness(load)[1]
        cy = p.k_y[c]
        # fst_drake/tires/transient.py: at standstill the larger of DAMP_VLOW Cy and a damping ratio
        # LOW_SPEED_DAMPING_RATIO of the carried mass on Cy, capped at half the explicit limit (wheel mass / h).
        c_low = max(tires[c].c.DAMP_VLOW * cy, 2.0 * LOW_SPEED_DAMPING_RATIO * np.sqrt(cy * load / G))
        p.c_y[c] = float(min(c_low, wheel.default_mass() / TIME_STEP_S))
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


def complete_matrices(p: RideParameters):
    """The 9-DOF model completed by the car's lateral side: M, C, K, Kp, Cp of
    q = [z_cg, pitch, roll, z_u fl fr rl rr, y_cg (left +), yaw (left +)].

    On a rig whose pads hold the tires sideways (a standing tire on a pad is a lateral spring of its
    carcass stiffness), rolling the body about its CG, as the 9-DOF model does, would push the contact
    patches sideways; the body instead sways. Added to the 9-DOF model, from the same parameters and the
    rigid K&C kinematics at design:

    - the body's lateral and yaw motion (its mass; yaw inertia and the roll-yaw product of inertia about
      the CG), the unsprung masses' lateral motion and their rotation about x;
    - each corner's wheel rise relative to the body r = z_u - (body point above the wheel): the contact
      point (on the upright) moves ``patch_dy`` sideways per metre of r, the wheel centre ``centre_dy``,
      the upright turns ``camber_roll`` about x (these rates are what put the roll centres where they are);
    - the standing tire: lateral spring k_y and damper c_y on the contact point's lateral displacement
      y_cp = y + (x - x_cg) yaw - (z_cp - z_cg) roll + patch_dy r (the pads do not move sideways).

    Left out: the preload's geometric stiffness (the static loads times the kinematics' curvature, e.g.
    gravity on the CG's height above the roll axis, m g h: of the order of 1 % of the roll stiffness),
    bump steer and the steering's compliance, the tires' longitudinal stiffness (the wheels roll on the
    pads). With k_y = 0 (pads that let the tires slide sideways freely) it has the 9-DOF model's roll
    (tests/roads/test_ride_models.py).
    """
    M9, C9, K9, Kp9, Cp9 = nine_dof_matrices(p)
    n = 9
    M = np.zeros((n, n))
    C = np.zeros((n, n))
    K = np.zeros((n, n))
    M[:7, :7], C[:7, :7], K[:7, :7] = M9, C9, K9
    Kp = np.zeros((n, 4))
    Cp = np.zeros((n, 4))
    Kp[:7], Cp[:7] = Kp9, Cp9
    M[7, 7] = p.m_s
    M[8, 8] = p.I_yaw
    M[2, 8] = M[8, 2] = p.I_xz
    for i, c in enumerate(CORNERS):
        x, y = p.xy[c]
        dx = x - p.cg[0]
        rise = np.zeros(n)  # r = z_u - body point's height
        rise[3 + i] = 1.0
        rise[0], rise[1], rise[2] = -1.0, (x - p.cg[0]), -(y - p.cg[1])
        y_cp = np.zeros(n)
        y_cp[7], y_cp[8], y_cp[2] = 1.0, dx, -(p.z_cp[c] - p.cg[2])
        y_cp += p.patch_dy[c] * rise
        y_wc = np.zeros(n)
        y_wc[7], y_wc[8], y_wc[2] = 1.0, dx, -(p.z_wc[c] - p.cg[2])
        y_wc += p.centre_dy[c] * rise
        roll_u = np.zeros(n)
        roll_u[2] = 1.0
        roll_u += p.camber_roll[c] * rise
        M += p.m_u[c] * np.outer(y_wc, y_wc) + p.I_u_roll[c] * np.outer(roll_u, roll_u)
        K += p.k_y[c] * np.outer(y_cp, y_cp)
        C += p.c_y[c] * np.outer(y_cp, y_cp)
    return M, C, K, Kp, Cp


def frf(matrices, f_hz: np.ndarray, pads: np.ndarray) -> np.ndarray:
    """Complex response of q (n x len(f)) per unit of the pad pattern ``pads`` (fl, fr, rl, rr)."""
    M, C, K, Kp, Cp = matrices
    out = np.empty((len(M), len(f_hz)), complex)
    for j, f in enumerate(f_hz):
        w = 2 * np.pi * f
        out[:, j] = np.linalg.solve(K - w * w * M + 1j * w * C, (Kp + 1j * w * Cp) @ pads)
    return out


def undamped_frequencies(matrices) -> np.ndarray:
    """The natural frequencies of M, K, Hz, ascending."""
    M, _C, K = matrices[:3]
    w2 = np.sort(np.linalg.eigvals(np.linalg.solve(M, K)).real)
    return np.sqrt(np.maximum(w2, 0.0)) / (2 * np.pi)
