"""The car's g-g-v envelope, computed from its description: tires, load transfer, aero, powertrain, brakes.

Source: computed (not measured by the car's own events). At each speed v on
a grid, the car is a rigid body (mass and CG as the plant builds it) on four
tires at the design contact points, with drag ``D`` and downforce ``L`` at the
aero reference point (``0.5 rho CxA v^2``):

- axle loads: weight and downforce split by their x positions, the drag's
  pitch moment ``D z_a``, the longitudinal transfer ``m a_x h / l``;
- lateral limit ``a_y,max(v)``: the largest ``a_y`` each axle can carry, its
  share of ``m a_y`` being the one that leaves no yaw moment about the CG,
  with the lateral transfer ``m a_y h`` split by the roll-stiffness share
  and each tire's peak ``mu_y`` at its own load (the .tir file's pure-slip
  peak, :meth:`~fst_drake.tires.magic_formula.TireModel.peak_friction`,
  times the road's friction scale);
- driving limit ``a_x,drive(v)``: the least of the rear tires' traction
  (peak ``mu_x`` at the rear loads with the transfer) and the motors' drive
  (:mod:`fst_drake.lapsim.drive`: peak torque, peak power and the battery's
  power limit through the motor/inverter and gearbox efficiencies, then what
  the driven tires' slip, the rolling resistance and the wheels' and rotors'
  spin-up take), less drag;
- braking limit ``a_x,brake(v)``: the deceleration at which the first axle
  reaches its tires' peak ``mu_x`` with the brakes' fixed front/rear balance,
  plus drag;
- combined: a friction ellipse, ``a_x = a_x,max sqrt(1 - (a_y / a_y,max)^2)``.

Rolling resistance, camber and the tires' load sensitivity at the limit slip
(the peak values are used at each load) are the approximations.
"""

from __future__ import annotations

import dataclasses as dc
import math

import numpy as np

from fst_drake.constants import G
from fst_drake.lapsim.drive import motor_drive
from fst_drake.mechanics.roll_stiffness import roll_stiffness
from fst_drake.mechanics.weight_transfer import brake_front_share, mass_properties
from fst_drake.plant.geometry import all_corners
from fst_drake.tires.magic_formula import TireModel

SOURCE = (
    "computed from the vehicle files: tire peak friction at the axle loads with load transfer, aero, "
    "powertrain torque/power/battery limits, brake balance"
)


@dc.dataclass
class Envelope:
    """The g-g-v envelope on a speed grid (m/s and m/s^2)."""

    v: np.ndarray
    ay_max: np.ndarray
    ax_drive_max: np.ndarray  # at a_y = 0, drag included (negative past the top speed)
    ax_brake_max: np.ndarray  # deceleration, positive, drag included
    v_max: float  # the motors' top speed on the road, m/s
    source: str = SOURCE
    # Where the lateral limit came from: "computed" (the tires' peaks) or "measured" (the car's own
    # lateral_limit event at a few radii: lap_envelope).
    lateral: str = "computed"

    def ay(self, v):
        return np.interp(v, self.v, self.ay_max)

    def _ellipse(self, v, ay):
        return np.sqrt(np.clip(1.0 - (np.asarray(ay) / np.maximum(self.ay(v), 1e-9)) ** 2, 0.0, 1.0))

    def ax_drive(self, v, ay=0.0):
        """Largest forward acceleration at speed v while turning at ay, m/s^2 (drag included)."""
        f = self._ellipse(v, ay)
        a = np.interp(v, self.v, self.ax_drive_max)
        drag = np.interp(v, self.v, self._drag)
        # The ellipse scales the tires' part; drag is there whatever the tires do.
        return np.minimum((a + drag) * f, np.interp(v, self.v, self._motor)) - drag

    def ax_brake(self, v, ay=0.0):
        """Largest deceleration at speed v while turning at ay, m/s^2 (positive, drag included)."""
        drag = np.interp(v, self.v, self._drag)
        return (np.interp(v, self.v, self.ax_brake_max) - drag) * self._ellipse(v, ay) + drag

    # Set by car_envelope: drag deceleration and the motors' limit (without drag) on the grid.
    _drag: np.ndarray = dc.field(default_factory=lambda: np.zeros(0), repr=False)
    _motor: np.ndarray = dc.field(default_factory=lambda: np.zeros(0), repr=False)


def _mu_table(tire: TireModel, loads: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Peak |Fx|/Fz and |Fy|/Fz of the pure-slip curves at each load, on a slip grid (one vectorised
    evaluation; :meth:`TireModel.peak_friction` does the same one load at a time)."""
    c = tire.c
    kappa = np.linspace(max(c.kpumin, -1.0), min(c.kpumax, 1.0), 401)
    a_lim = min(c.alpmax, -c.alpmin, math.radians(30.0))
    alpha = np.linspace(-a_lim, a_lim, 241)
    fz = loads[:, None]
    fx = tire.evaluate(fz, kappa[None, :], 0.0, 0.0).Fx
    fy = tire.evaluate(fz, 0.0, alpha[None, :], 0.0).Fy
    return np.abs(fx).max(axis=1) / loads, np.abs(fy).max(axis=1) / loads


def _axle_loads(vehicle, v: np.ndarray) -> tuple:
    """The point-mass car both the envelope and the steer table stand on: mass ``m``, CG height
    ``h``, wheelbase ``l``, front and rear tracks, wheel radius, the front axle's share of a force at
    the CG, and at the speeds ``v`` the drag and the axle loads from weight, downforce and the drag's
    pitch moment (no longitudinal transfer)."""
    mp = mass_properties(vehicle)
    m = mp.mass
    x_cg, h = float(mp.cg[0]), float(mp.cg[2])
    geo = all_corners(vehicle)
    l = float(geo["fl"].wheel_center[0] - geo["rl"].wheel_center[0])
    x_r = float(geo["rl"].wheel_center[0])
    t_f = 2.0 * abs(float(geo["fl"].wheel_center[1]))
    t_r = 2.0 * abs(float(geo["rl"].wheel_center[1]))
    r_w = float(geo["rl"].wheel_center[2])
    front_share_cg = (x_cg - x_r) / l  # share of a force at the CG carried by the front axle
    a = vehicle.aero
    q = 0.5 * (a.air_density_kgpm3 if a else 1.225) * v * v
    drag = q * (a.cda_m2 if a else 0.0)
    lift = q * (a.cla_m2 if a else 0.0)
    x_a, z_a = (float(a.reference_point[0]), float(a.reference_point[2])) if a else (x_cg, h)
    fz_f0 = m * G * front_share_cg + lift * (x_a - x_r) / l - drag * z_a / l
    fz_r0 = m * G + lift - fz_f0
    return m, h, l, t_f, t_r, r_w, front_share_cg, drag, fz_f0, fz_r0


def car_envelope(vehicle, friction_scale: float = 1.0, v_grid: np.ndarray | None = None) -> Envelope:
    """The envelope of ``vehicle`` (see the module's docstring for the method)."""
    v = np.arange(0.0, 45.01, 0.5) if v_grid is None else np.asarray(v_grid, float)
    m, h, l, t_f, t_r, r_w, front_share_cg, drag, fz_f0, fz_r0 = _axle_loads(vehicle, v)

    loads = np.linspace(50.0, 6000.0, 25)
    tires = {ax: TireModel(vehicle.tire_path(ax), friction_scale=friction_scale) for ax in ("front", "rear")}
    mu = {ax: _mu_table(t, loads) for ax, t in tires.items()}

    def mux(ax, fz):
        return np.interp(fz, loads, mu[ax][0])

    def muy(ax, fz):
        return np.interp(fz, loads, mu[ax][1])

    chi = roll_stiffness(vehicle).front_share

    def axle_fy_cap(ax, fz_axle, ay, t):
        d = (chi if ax == "front" else 1.0 - chi) * m * ay * h / t
        out = np.maximum(0.5 * fz_axle + d, 0.0)
        inn = np.maximum(0.5 * fz_axle - d, 0.0)
        return muy(ax, out) * out + muy(ax, inn) * inn

    # Lateral: bisection on a_y for every speed at once.
    lo, hi = np.zeros_like(v), np.full_like(v, 4.0 * G)
    for _ in range(40):
        mid = 0.5 * (lo + hi)
        ok = (axle_fy_cap("front", fz_f0, mid, t_f) >= m * mid * front_share_cg) & (
            axle_fy_cap("rear", fz_r0, mid, t_r) >= m * mid * (1.0 - front_share_cg)
        )
        lo, hi = np.where(ok, mid, lo), np.where(ok, hi, mid)
    ay_max = lo

    # Motors: the drive from the battery's limit to the road (motor_drive: the motors' torque and
    # power, the motor/inverter and gearbox efficiencies, the driven tires' slip and rolling
    # resistance, the spin-up of every wheel and rotor), as an acceleration with the drag added
    # back (ax_drive subtracts it).
    pt = vehicle.powertrain
    motor = np.full_like(v, np.inf)
    v_max = math.inf
    if pt is not None:
        md = motor_drive(vehicle, tires, v, m, h, l, fz_f0, fz_r0, drag)
        motor = md.ax_mps2 + drag / m
        v_max = md.v_max_mps

    # Traction of the rear (driven) axle with the longitudinal transfer: fixed point in a_x.
    ax_t = np.zeros_like(v)
    for _ in range(30):
        fz_r = fz_r0 + m * ax_t * h / l
        ax_t = mux("rear", 0.5 * fz_r) * fz_r / m
    ax_drive = np.minimum(ax_t, motor) - drag / m

    # Braking: the first axle at its tires' peak with the fixed balance; bisection on the deceleration.
    beta = brake_front_share(vehicle)
    lo, hi = np.zeros_like(v), np.full_like(v, 4.0 * G)
    for _ in range(40):
        mid = 0.5 * (lo + hi)
        fz_f = fz_f0 + m * mid * h / l
        fz_r = fz_r0 - m * mid * h / l
        ok = (beta * m * mid <= mux("front", 0.5 * np.maximum(fz_f, 0)) * np.maximum(fz_f, 0)) & (
            (1 - beta) * m * mid <= mux("rear", 0.5 * np.maximum(fz_r, 0)) * np.maximum(fz_r, 0)
        )
        lo, hi = np.where(ok, mid, lo), np.where(ok, hi, mid)
    ax_brake = lo + drag / m

    env = Envelope(v=v, ay_max=ay_max, ax_drive_max=ax_drive, ax_brake_max=ax_brake, v_max=float(v_max))
    env._drag = drag / m
    env._motor = np.where(np.isfinite(motor), motor, 1e9)
    return env


def lap_envelope(vehicle, friction_scale: float = 1.0, v_grid: np.ndarray | None = None) -> Envelope:
    """The envelope the lap events and ``fst-drake lapsim`` plan on: :func:`car_envelope` with its lateral
    limit scaled to the one the multibody car measured on its own (``vehicle.lateral_limit``, the
    vehicle folder's ``lateral_limit.yaml`` that ``fst-drake measure-limit`` writes).

    The scale ``k(v) = measured / computed`` at each measured speed, interpolated in speed and held
    beyond the measured speeds, multiplies ``a_y,max(v)`` (so the friction ellipse too); the
    longitudinal limits stay computed. Without the file, or with one measured on another version of the
    car (its hash, :func:`fst_drake.vehicle.lateral_limit_def.vehicle_hash`, differs), the computed
    envelope, its ``source`` saying why. A friction scale other than the measurement's 1 scales the
    computed limit the measured ratio multiplies (an approximation: the ratio measured in the dry)."""
    from fst_drake.vehicle.lateral_limit_def import vehicle_hash

    env = car_envelope(vehicle, friction_scale, v_grid)
    ll = getattr(vehicle, "lateral_limit", None)
    if ll is None:
        env.source = (
            SOURCE + "; lateral limit computed (the car has no measured lateral limit: fst-drake measure-limit)"
        )
        return env
    if ll.vehicle_hash != vehicle_hash(vehicle):
        env.source = (
            SOURCE + f"; lateral limit computed ({ll.file} was measured on another version of this car: "
            "measure again with fst-drake measure-limit)"
        )
        return env
    sp = np.array([p.speed_mps for p in ll.points])
    k = np.array([p.ratio for p in ll.points])
    env.ay_max = env.ay_max * np.interp(env.v, sp, k)
    env.lateral = "measured"
    pts = ", ".join(f"{p.ratio:.3f} at {p.speed_mps:.1f} m/s (R {p.radius_m:g} m)" for p in ll.points)
    env.source = (
        "lateral limit measured by the car's own lateral_limit event (ISO 4138 steady-state circle to the "
        f"limit; {ll.file}): measured / computed {pts}, interpolated in speed; longitudinal limits computed "
        "from the vehicle files: tire peak friction at the axle loads with load transfer, aero, the power "
        "chain from the battery to the road, brake balance"
    )
    return env


def point_mass_envelope(
    mu: float, v_max: float = 60.0, ax_drive: float | None = None, ax_brake: float | None = None
) -> Envelope:
    """A friction circle of ``mu g`` (no aero, no powertrain limit unless given): the analytic check's envelope."""
    v = np.arange(0.0, v_max + 0.01, 0.5)
    a = mu * G
    env = Envelope(
        v=v,
        ay_max=np.full_like(v, a),
        ax_drive_max=np.full_like(v, a if ax_drive is None else ax_drive),
        ax_brake_max=np.full_like(v, a if ax_brake is None else ax_brake),
        v_max=v_max,
        source=f"point mass, friction circle mu = {mu:g}",
    )
    env._drag = np.zeros_like(v)
    env._motor = np.full_like(v, 1e9)
    return env


@dc.dataclass
class SteerTable:
    """The steady-state steer a car needs on top of the geometric ``L kappa`` (the handling diagram).

    ``delta_us[i, j]``: front less rear axle slip angle, rad, at speed ``v[i]`` and lateral
    acceleration ``ay_frac[j] x ay_max(v[i])`` (a positive turn; odd in the turn's direction).
    """

    v: np.ndarray
    ay_frac: np.ndarray
    ay_max: np.ndarray  # at each v, m/s^2
    delta_us: np.ndarray

    def at(self, v: float, ay: float) -> float:
        """Front less rear slip angle at speed v and lateral acceleration ay (signed), rad."""
        i = min(max(int(np.searchsorted(self.v, v) - 1), 0), len(self.v) - 2)
        f = min(max((v - self.v[i]) / (self.v[i + 1] - self.v[i]), 0.0), 1.0)
        out = 0.0
        for k, w in ((i, 1.0 - f), (i + 1, f)):
            r = min(abs(ay) / max(self.ay_max[k], 1e-9), float(self.ay_frac[-1]))
            out += w * float(np.interp(r, self.ay_frac, self.delta_us[k]))
        return out if ay >= 0.0 else -out


def steer_table(vehicle, friction_scale: float = 1.0, v_grid: np.ndarray | None = None) -> SteerTable:
    """The steady-state steer of the car's handling diagram, from the same model as :func:`car_envelope`.

    At each speed and lateral acceleration each axle carries the share of ``m a_y`` that leaves no yaw
    moment about the CG, its two tires at the loads of the envelope's model (weight, aero, the lateral
    transfer split by the roll-stiffness share); the axle's slip angle is the one at which its two tires'
    pure-slip side forces (the .tir file, no camber) add up to that share (the peak's where they cannot).
    A driver's steering feed-forward: ``delta = L kappa + (alpha_f - alpha_r)``.
    """
    v = np.arange(0.0, 45.01, 2.5) if v_grid is None else np.asarray(v_grid, float)
    env = car_envelope(vehicle, friction_scale, v)
    m, h, _l, t_f, t_r, _r_w, front_share_cg, _drag, fz_f0, fz_r0 = _axle_loads(vehicle, v)
    chi = roll_stiffness(vehicle).front_share
    tires = {ax: TireModel(vehicle.tire_path(ax), friction_scale=friction_scale) for ax in ("front", "rear")}
    frac = np.linspace(0.0, 1.0, 21)
    alpha = np.radians(np.linspace(0.0, 20.0, 201))
    out = np.zeros((len(v), len(frac)))
    for i in range(len(v)):
        ay = frac * env.ay_max[i]
        slip = {}
        for ax, fz0, share, t, cs in (
            ("front", fz_f0[i], front_share_cg, t_f, chi),
            ("rear", fz_r0[i], 1.0 - front_share_cg, t_r, 1.0 - chi),
        ):
            d = cs * m * ay * h / t
            fo = np.maximum(0.5 * fz0 + d, 1.0)[:, None]
            fi = np.maximum(0.5 * fz0 - d, 1.0)[:, None]
            tire = tires[ax]
            f_axle = np.abs(tire.evaluate(fo, 0.0, alpha[None, :], 0.0).Fy) + np.abs(
                tire.evaluate(fi, 0.0, alpha[None, :], 0.0).Fy
            )
            need = share * m * ay
            res = np.zeros(len(ay))
            for j in range(len(ay)):
                f = f_axle[j]
                k = int(np.argmax(f))
                rising = np.maximum.accumulate(f[: k + 1])
                res[j] = float(np.interp(need[j], rising, alpha[: k + 1])) if k > 0 else 0.0
            slip[ax] = res
        out[i] = slip["front"] - slip["rear"]
    return SteerTable(v=v, ay_frac=frac, ay_max=env.ay_max.copy(), delta_us=out)
