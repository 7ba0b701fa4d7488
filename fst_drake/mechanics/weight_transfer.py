"""Contact-patch forces of the whole car in a steady acceleration: the quasi-static method.

The car is one rigid body (total mass at the total CG, unsprung masses
included) in steady acceleration ``a = (ax, ay)`` with a vertical load factor
``az`` (1 = its weight), with drag ``D`` and downforce ``L`` at the aero
reference point (``0.5 rho CxA v^2``, :mod:`fst_drake.vehicle.aero_def`). In
vehicle axes (ISO 8855), tires at the design contact points on the road z = 0,
d'Alembert's balance gives:

- vertical: ``sum Fz = m g az + L``;
- pitch: ``sum x_i Fz_i = m g az x_cg + L x_a - m ax h - D z_a`` (so each axle's load);
- roll: ``sum y_i Fz_i = -m ay h``. The split of that moment between the axles
  is statically indeterminate; it follows the roll stiffness share
  (:mod:`fst_drake.mechanics.roll_stiffness`, from the car's springs, installation
  ratios, bars and tires, unless a share is given): ``t_f dF_f = share m ay h``,
  ``dF`` moving from the inner to the outer wheel. Roll centres (the geometric
  part of the transfer) are not modelled: the method uses the total CG height;
- longitudinal: ``sum Fx = m ax + D``; braking is split between the axles by the
  brakes' torque balance (brakes.yaml) and traction goes to the driven rear
  axle, equally left and right (the open electronic differential);
- lateral: ``sum Fy = m ay``, split between the axles so there is no yaw moment
  about the CG, and within an axle in proportion to the loads.

Each tire's horizontal force is then capped at its friction ellipse, with the
peak mu_x and mu_y of the .tir file at that tire's own load
(:meth:`fst_drake.tires.magic_formula.TireModel.peak_friction`); a capped tire is
flagged (the case asks more than the car can do). Aligning and overturning
moments are not estimated (zero).
"""

from __future__ import annotations

import dataclasses as dc
import math

import numpy as np

from fst_drake.constants import G  # noqa: F401 (the plant's gravity; re-exported)
from fst_drake.mechanics.contact import design_contact_frame
from fst_drake.plant.geometry import all_corners
from fst_drake.plant.layout import CORNERS


@dc.dataclass(frozen=True)
class MassProperties:
    mass: float
    cg: np.ndarray  # vehicle coordinates, m


def mass_properties(vehicle) -> MassProperties:
    """Total mass and CG of the car as the plant builds it (sprung, driver, corners, rockers, rack)."""
    geo = all_corners(vehicle)
    parts: list[tuple[float, np.ndarray]] = [
        (vehicle.chassis.sprung.mass, np.asarray(vehicle.chassis.sprung.cg, float)),
        (vehicle.chassis.driver.mass, np.asarray(vehicle.chassis.driver.cg, float)),
    ]
    for c in CORNERS:
        axle = vehicle.axle(c)
        g = geo[c]
        parts.append((vehicle.unsprung_mass(c), np.asarray(g.wheel_center, float)))
        parts.append((axle.rocker.mass, np.asarray(g.points["rocker_pivot"], float)))
    rack = 0.5 * (geo["fl"].points["steer_inboard"] + geo["fr"].points["steer_inboard"])
    parts.append((vehicle.steering.rack_mass, rack))
    m = sum(p[0] for p in parts)
    cg = sum(p[0] * p[1] for p in parts) / m
    return MassProperties(mass=float(m), cg=cg)


def aero_forces(vehicle, speed_mps: float) -> tuple[float, float, np.ndarray]:
    """(drag N, downforce N, reference point) at a forward speed in still air."""
    a = vehicle.aero
    if a is None:
        return 0.0, 0.0, np.zeros(3)
    q = 0.5 * a.air_density_kgpm3 * speed_mps * speed_mps
    return q * a.cda_m2, q * a.cla_m2, np.asarray(a.reference_point, float)


def brake_front_share(vehicle) -> float:
    """Front axle share of the braking force from the brakes' hydraulics (torque / loaded radius)."""
    if vehicle.brakes is None:
        return 0.5
    from fst_drake.forces.brakes import torque_capacities

    t_f, t_r = torque_capacities(1000.0, vehicle.brakes)
    f = t_f / vehicle.front.hardpoints.wheel_center[2]
    r = t_r / vehicle.rear.hardpoints.wheel_center[2]
    return f / (f + r)


@dc.dataclass(frozen=True)
class TireForce:
    """One tire's force at its design contact point, vehicle axes."""

    corner: str
    point: np.ndarray  # m
    force: np.ndarray  # N: Fx, Fy, Fz
    mu_x: float
    mu_y: float
    utilisation: float  # friction-ellipse use asked for (before any cap)
    limited: bool  # the horizontal force was capped at the ellipse
    drive_torque_Nm: float  # driving torque about the spin axis (traction on a driven wheel)


@dc.dataclass(frozen=True)
class ContactLoads:
    ax_mps2: float
    ay_mps2: float
    az_g: float
    speed_mps: float
    drag_N: float
    downforce_N: float
    front_roll_share: float
    brake_front_share: float
    tires: dict[str, TireForce]

    @property
    def limited(self) -> bool:
        return any(t.limited for t in self.tires.values())

    @property
    def wheel_lift(self) -> bool:
        return any(t.force[2] <= 0.0 for t in self.tires.values())


class WeightTransfer:
    """The quasi-static contact forces of one car (see the module).

    ``front_roll_share`` None: from :func:`~fst_drake.mechanics.roll_stiffness.roll_stiffness`;
    ``brake_share`` None: from brakes.yaml.
    """

    def __init__(
        self,
        vehicle,
        front_roll_share: float | None = None,
        brake_share: float | None = None,
        friction_scale: float = 1.0,
    ):
        from fst_drake.tires.magic_formula import TireModel

        self.vehicle = vehicle
        self.mass = mass_properties(vehicle)
        self.geometry = all_corners(vehicle)
        self.frames = {c: design_contact_frame(vehicle, self.geometry[c]) for c in CORNERS}
        self.points = {c: np.array(self.frames[c].point, float) for c in CORNERS}
        if front_roll_share is None:
            from fst_drake.mechanics.roll_stiffness import roll_stiffness

            front_roll_share = roll_stiffness(vehicle).front_share
        self.front_roll_share = float(front_roll_share)
        self.brake_share = float(brake_front_share(vehicle) if brake_share is None else brake_share)
        self.tires = {
            c: TireModel.from_file(vehicle.tire_path("front" if c[0] == "f" else "rear"), friction_scale=friction_scale)
            for c in CORNERS
        }
        self._mu: dict[tuple[str, float], tuple[float, float]] = {}

    def peak_mu(self, corner: str, Fz: float) -> tuple[float, float]:
        """Peak (mu_x, mu_y) of the corner's tire at load ``Fz`` (cached to the newton)."""
        key = (corner, round(Fz))
        if key not in self._mu:
            pf = self.tires[corner].peak_friction(max(float(round(Fz)), 50.0))
            self._mu[key] = (pf.mu_x, pf.mu_y)
        return self._mu[key]

    def solve(
        self, ax_g: float, ay_g: float, az_g: float = 1.0, speed_mps: float = 0.0, tire_limit: bool = True
    ) -> ContactLoads:
        m, cg = self.mass.mass, self.mass.cg
        h = float(cg[2])
        ax, ay = ax_g * G, ay_g * G
        D, L, pa = aero_forces(self.vehicle, speed_mps)
        p = self.points
        xf = 0.5 * (p["fl"][0] + p["fr"][0])
        xr = 0.5 * (p["rl"][0] + p["rr"][0])
        tf = p["fl"][1] - p["fr"][1]
        tr = p["rl"][1] - p["rr"][1]
        # Axle loads from the vertical and pitch balances.
        W = m * G * az_g + L
        pitch = m * G * az_g * cg[0] + L * pa[0] - m * ax * h - D * pa[2]
        F_r = (W * xf - pitch) / (xf - xr)
        F_f = W - F_r
        # Lateral transfer to the outer (right for ay > 0) wheel of each axle.
        moment = m * ay * h
        dF_f = self.front_roll_share * moment / tf
        dF_r = (1.0 - self.front_roll_share) * moment / tr
        Fz = {"fl": F_f / 2 - dF_f, "fr": F_f / 2 + dF_f, "rl": F_r / 2 - dF_r, "rr": F_r / 2 + dF_r}
        # Longitudinal: brakes by their balance, traction on the driven rear axle.
        Fx_total = m * ax + D
        if Fx_total < 0.0:
            Fx = {
                "fl": 0.5 * self.brake_share * Fx_total,
                "fr": 0.5 * self.brake_share * Fx_total,
                "rl": 0.5 * (1 - self.brake_share) * Fx_total,
                "rr": 0.5 * (1 - self.brake_share) * Fx_total,
            }
        else:
            Fx = {"fl": 0.0, "fr": 0.0, "rl": 0.5 * Fx_total, "rr": 0.5 * Fx_total}
        # Lateral: no yaw moment about the CG, then in proportion to the load.
        Fy_f = m * ay * (cg[0] - xr) / (xf - xr)
        Fy_axle = {"f": Fy_f, "r": m * ay - Fy_f}
        Fy = {}
        for a, (l, r) in (("f", ("fl", "fr")), ("r", ("rl", "rr"))):
            zl, zr = max(Fz[l], 0.0), max(Fz[r], 0.0)
            tot = zl + zr
            Fy[l] = Fy_axle[a] * (zl / tot if tot > 0 else 0.5)
            Fy[r] = Fy_axle[a] * (zr / tot if tot > 0 else 0.5)
        tires = {}
        for c in CORNERS:
            fz = Fz[c]
            fx, fy = Fx[c], Fy[c]
            if fz <= 0.0:
                # A lifted wheel carries nothing (the case is beyond the car: flagged).
                tires[c] = TireForce(c, p[c], np.zeros(3), math.nan, math.nan, math.inf, True, 0.0)
                continue
            mux, muy = self.peak_mu(c, fz)
            util = math.hypot(fx / (mux * fz), fy / (muy * fz))
            limited = tire_limit and util > 1.0
            if limited:
                fx, fy = fx / util, fy / util
            # The driveshaft's torque balances the tractive force's moment about the spin axis:
            # force times the loaded radius (the contact point's distance in the wheel plane).
            drive = fx * self.frames[c].loaded_radius if (c[0] == "r" and fx > 0.0) else 0.0
            tires[c] = TireForce(c, p[c], np.array([fx, fy, fz]), mux, muy, util, limited, drive)
        return ContactLoads(
            ax_mps2=ax,
            ay_mps2=ay,
            az_g=az_g,
            speed_mps=speed_mps,
            drag_N=D,
            downforce_N=L,
            front_roll_share=self.front_roll_share,
            brake_front_share=self.brake_share,
            tires=tires,
        )
