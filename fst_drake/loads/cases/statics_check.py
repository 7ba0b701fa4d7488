"""The quasi-static method held against the dynamic model at a steady instant of a run.

At a sample of a run (the skid pad's steady circle, say) three sets of link
forces are compared with the ones the run recorded:

- ``statics_pose``: the 6x6 statics of each upright with the *measured* tire
  force and moment at the measured contact point, the link lines where the
  plant had them, the upright's measured acceleration and the spinning
  wheel's gyroscopic moment. This checks the statics (and that the run's link
  forces are the ones that hold the upright);
- ``statics_design``: the same measured forces with the link lines at design
  (the classic quasi-static assumption: no steer, no travel);
- ``transfer``: the weight-transfer model's own contact forces
  (:mod:`fst_drake.mechanics.weight_transfer`) at the run's measured ax, ay and speed,
  link lines at design: the classic whole quasi-static method;
- ``turn``: the steady-turn quasi-static method (:class:`~fst_drake.loads.cases.quasi_static.SteadyTurnModel`)
  at the run's measured acceleration of the CG, speed and the circle's radius: weight
  transfer for the vertical loads, the tire model for the steered wheels' forces and
  moments, the corners posed on the K&C rig's plant at that steer and travel.
"""

from __future__ import annotations

import dataclasses as dc

import numpy as np

from fst_drake.events.run_folder import RunFolder
from fst_drake.loads.cases.load_case_file import LoadCaseDef
from fst_drake.loads.cases.quasi_static import QuasiStaticCar
from fst_drake.mechanics.pose import PoseReader
from fst_drake.mechanics.upright_statics import corner_wrench, link_tensions
from fst_drake.mechanics.weight_transfer import ContactLoads, G
from fst_drake.plant.geometry import LINK_NAMES, link_columns, link_label
from fst_drake.plant.layout import CORNERS


@dc.dataclass(frozen=True)
class InstantCheck:
    index: int
    time_s: float
    ax_mps2: float
    ay_mps2: float
    speed_mps: float
    dynamic: dict[str, np.ndarray]
    statics_pose: dict[str, np.ndarray]
    statics_design: dict[str, np.ndarray]
    transfer: dict[str, np.ndarray]
    measured_tire_force: dict[str, np.ndarray]  # chassis axes
    transfer_contacts: ContactLoads
    turn: dict[str, np.ndarray] | None = None
    turn_case: object = None  # the QuasiStaticCase of the steady turn


def steady_samples(
    run: RunFolder,
    min_abs_ay_g: float = 0.8,
    window_s: float = 0.5,
    max_ay_change_g: float = 0.05,
    max_speed_change: float = 0.2,
    max_yaw_accel_radps2: float | None = None,
) -> np.ndarray:
    """Sample indices where the car holds a steady turn: |ay| high and ay, speed nearly
    constant over +-``window_s``; with ``max_yaw_accel_radps2`` also the yaw rate: its rate of
    change (the sampled yaw rate's central difference) under that bound everywhere in the window.

    A turn with a steady ay and speed can still be turning in (the yaw rate building while the
    body slip unwinds): the quasi-static car has no yaw inertia (``I_zz dr/dt``) nor the tires'
    transient (relaxation) forces, so such an instant is not one it can match. For the FST 05e
    (``I_zz`` about 100 kg m^2, front axle ~1.8 kN at ~0.8 m from the CG at 1.4 g: ~1.5 kN m)
    0.05 rad/s^2 is ~5 N m, well under 1 % of either axle's yaw moment.
    """
    t = run.time
    ay = run.channels["ay_mps2"] / G
    v = run.channels["speed_mps"]
    dt = float(np.median(np.diff(t))) if len(t) > 1 else 1.0
    w = max(1, int(round(window_s / dt)))
    rdot = None
    if max_yaw_accel_radps2 is not None and len(t) > 2:
        rdot = np.abs(np.gradient(run.channels["yaw_rate_radps"], t))
    out = []
    for k in range(w, len(t) - w):
        sl = slice(k - w, k + w + 1)
        if (
            abs(ay[k]) >= min_abs_ay_g
            and np.ptp(ay[sl]) <= max_ay_change_g
            and np.ptp(v[sl]) <= max_speed_change
            and (rdot is None or rdot[sl].max() <= max_yaw_accel_radps2)
        ):
            out.append(k)
    return np.array(out, dtype=int)


class StaticsCheck:
    """Compares a run's link forces with the quasi-static statics at chosen samples."""

    def __init__(self, run: RunFolder, front_roll_share: float | None = None):
        self.run = run
        self.reader = PoseReader(run.car)
        # Where the plant reacts the motor torque: into the chassis through the
        # driveshafts (inboard motors), or into the upright (hub motors).
        pt = run.vehicle.powertrain
        self.mount = {"inboard": "chassis", "hub": "upright"}[pt.mount] if pt is not None else "upright"
        self.qs = QuasiStaticCar(
            run.vehicle, front_roll_share=front_roll_share, drive_reaction=self.mount, method="design"
        )
        self.turn_qs = QuasiStaticCar(
            run.vehicle, front_roll_share=front_roll_share, drive_reaction="chassis", method="steady_turn"
        )

    def cg_acceleration(self, k: int) -> np.ndarray:
        """The run's measured acceleration (chassis origin, at the front axle) carried to the car's CG
        (steady rotation: ``a_cg = a_0 + w x (w x r_cg)``), chassis axes."""
        row = self.run.row(k)
        a0 = np.array([row["ax_mps2"], row["ay_mps2"], row["az_mps2"]])
        omega = np.array([row["roll_rate_radps"], row["pitch_rate_radps"], row["yaw_rate_radps"]])
        cg = self.qs.transfer.mass.cg
        return a0 + np.cross(omega, np.cross(omega, cg))

    def cg_velocity(self, k: int) -> np.ndarray:
        """The run's measured velocity carried from the chassis origin (the front axle) to the car's
        CG (``v_cg = v_0 + w x r_cg``), chassis axes."""
        row = self.run.row(k)
        v0 = np.array([row["vx_mps"], row["vy_mps"], row["vz_mps"]])
        omega = np.array([row["roll_rate_radps"], row["pitch_rate_radps"], row["yaw_rate_radps"]])
        return v0 + np.cross(omega, self.qs.transfer.mass.cg)

    def path_radius(self, k: int) -> float:
        """The radius of the CG's path, measured: its speed over the yaw rate (m). In a steady turn
        it is also ``v^2 / |a|``, which the steady-turn model needs its radius to agree with."""
        row = self.run.row(k)
        return float(np.linalg.norm(self.cg_velocity(k)[:2]) / abs(row["yaw_rate_radps"]))

    def turn_at(self, k: int, radius_m: float | None = None, steering_wheel: bool = False):
        """The steady-turn quasi-static case at the run's measured CG acceleration and CG speed (the
        model's speed is the CG's, not the chassis origin's); with ``steering_wheel`` also its measured
        steering-wheel angle (the solve's start: its branch)."""
        a = self.cg_acceleration(k)
        row = self.run.row(k)
        speed = float(np.linalg.norm(self.cg_velocity(k)[:2]))
        wheel = float(np.degrees(row["steering_wheel_rad"])) if steering_wheel else None
        case = LoadCaseDef(
            ax_g=a[0] / G,
            ay_g=a[1] / G,
            az_g=1.0,
            speed_mps=speed,
            tire_limit=False,
            radius_m=radius_m or 0.0,
            steering_wheel_deg=wheel,
        )
        return self.turn_qs.solve("measured", case)

    def at(
        self, k: int, radius_m: float | None = None, turn: bool = False, steering_wheel: bool = False
    ) -> InstantCheck:
        run, qs = self.run, self.qs
        row = run.row(k)
        x = run.states[k]
        ch = self.reader.chassis(x)
        poses = self.reader.corners(x, row)
        a0 = np.array([row["ax_mps2"], row["ay_mps2"], row["az_mps2"]])
        omega = np.array([row["roll_rate_radps"], row["pitch_rate_radps"], row["yaw_rate_radps"]])
        speed = row["speed_mps"]
        dynamic, pose_T, design_T, tire_F = {}, {}, {}, {}
        for c in CORNERS:
            p = poses[c]
            dynamic[c] = np.array([row[n] for n in link_columns(c)])
            # The upright's acceleration in a steady turn: the chassis origin's plus the
            # centripetal term of its offset (the chassis frame's origin is at the front axle).
            a_u = a0 + np.cross(omega, np.cross(omega, p.wheel_centre))
            u = run.vehicle.axle(c).unsprung
            H = u.wheel_inertia[1] * row[f"{c}_wheel_speed_radps"] * p.spin_axis
            dH = np.cross(omega, H)
            m_u = run.vehicle.unsprung_mass(c)
            # Chassis-mounted motors: the driveshaft's torque on the wheel is a load on the free body.
            T = row.get(f"{c}_drive_torque_Nm", 0.0) if self.mount == "chassis" else 0.0
            W = corner_wrench(
                p.lines,
                p.tire_force,
                p.contact_point,
                p.tire_moment,
                m_u,
                ch.gravity_C,
                a_u,
                spin_axis=p.spin_axis,
                drive_torque=T,
                angular_momentum_rate=dH,
            )
            pose_T[c] = link_tensions(p.lines, W)
            # Design lines: the same loads moved with the wheel centre to its design place.
            d = qs.lines[c]
            shift = d.reference - p.wheel_centre
            W_d = corner_wrench(
                d,
                p.tire_force,
                p.contact_point + shift,
                p.tire_moment,
                m_u,
                ch.gravity_C,
                a_u,
                spin_axis=p.spin_axis,
                drive_torque=T,
                angular_momentum_rate=dH,
            )
            design_T[c] = link_tensions(d, W_d)
            tire_F[c] = p.tire_force
        case = LoadCaseDef(
            ax_g=row["ax_mps2"] / G, ay_g=row["ay_mps2"] / G, az_g=1.0, speed_mps=speed, tire_limit=False
        )
        qcase = qs.solve("measured", case)
        tcase = self.turn_at(k, radius_m, steering_wheel) if turn else None
        return InstantCheck(
            index=k,
            time_s=row["time_s"],
            ax_mps2=row["ax_mps2"],
            ay_mps2=row["ay_mps2"],
            speed_mps=speed,
            dynamic=dynamic,
            statics_pose=pose_T,
            statics_design=design_T,
            transfer={c: qcase.corners[c].tensions for c in CORNERS},
            measured_tire_force=tire_F,
            transfer_contacts=qcase.contacts,
            turn=None if tcase is None else {c: tcase.corners[c].tensions for c in CORNERS},
            turn_case=tcase,
        )


def worst_relative_error(
    reference: dict[str, np.ndarray], other: dict[str, np.ndarray], floor_N: float = 200.0
) -> tuple[float, str]:
    """Largest |other - reference| / |reference| over links carrying more than ``floor_N``."""
    worst, where = 0.0, ""
    for c in CORNERS:
        for j, n in enumerate(LINK_NAMES):
            ref = reference[c][j]
            if abs(ref) > floor_N:
                e = abs(other[c][j] - ref) / abs(ref)
                if e > worst:
                    worst, where = e, f"{c}_{link_label(c, n)}"
    return worst, where
