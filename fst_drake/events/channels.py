"""Turn the logged plant state into the run's vehicle channels.

Chassis pose and motion in vehicle axes (ISO 8855: x forward, y left, z up),
each wheel's camber, toe (steer) and spin rate relative to the chassis, and the
axial force in every link, all at the sample instants.
"""

from __future__ import annotations

import math

import numpy as np
from pydrake.common.eigen_geometry import Quaternion
from pydrake.math import RollPitchYaw, RotationMatrix

from fst_drake.loads.link_forces import LinkForces
from fst_drake.plant.geometry import wheel_angles
from fst_drake.plant.layout import CORNERS

CHASSIS_CHANNELS = [
    "x_m", "y_m", "z_m", "roll_rad", "pitch_rad", "yaw_rad",
    "vx_mps", "vy_mps", "vz_mps", "roll_rate_radps", "pitch_rate_radps", "yaw_rate_radps",
    "ax_mps2", "ay_mps2", "az_mps2", "speed_mps",
]


def chassis_rotation(x: np.ndarray, layout) -> RotationMatrix:
    q = x[layout.chassis_q[:4]]
    return RotationMatrix(Quaternion(q / np.linalg.norm(q)))


def chassis_channels(states: np.ndarray, times: np.ndarray, layout, full_states: np.ndarray,
                     full_times: np.ndarray) -> dict[str, np.ndarray]:
    """Chassis channels at the sample instants ``times`` (rows of ``states``).

    Accelerations come from the full-rate state log by a central difference of
    the world-frame velocity, then rotated into vehicle axes.
    """
    n = len(times)
    out = {k: np.empty(n) for k in CHASSIS_CHANNELS}
    vq = layout.chassis_v
    # Acceleration in world at full rate, then sampled.
    v_full = full_states[:, vq[3:6]]
    a_full = np.gradient(v_full, full_times, axis=0) if len(full_times) > 2 else np.zeros_like(v_full)
    idx = np.clip(np.searchsorted(full_times, times - 1e-9), 0, len(full_times) - 1)
    for i in range(n):
        x = states[i]
        R = chassis_rotation(x, layout)
        rpy = RollPitchYaw(R)
        p = x[layout.chassis_q[4:7]]
        w_W = x[vq[0:3]]
        v_W = x[vq[3:6]]
        Rt = R.inverse()
        v_C = Rt.multiply(v_W)
        w_C = Rt.multiply(w_W)
        a_C = Rt.multiply(a_full[idx[i]])
        vals = [p[0], p[1], p[2], rpy.roll_angle(), rpy.pitch_angle(), rpy.yaw_angle(),
                v_C[0], v_C[1], v_C[2], w_C[0], w_C[1], w_C[2], a_C[0], a_C[1], a_C[2],
                float(np.linalg.norm(v_W[:2]))]
        for k, val in zip(CHASSIS_CHANNELS, vals):
            out[k][i] = val
    # Yaw unwrapped so a skid pad's laps read as a continuous angle.
    out["yaw_rad"] = np.unwrap(out["yaw_rad"])
    return out


class WheelKinematics:
    """Camber, toe and spin rate of each wheel relative to the chassis."""

    def __init__(self, car):
        self.car = car
        self.plant = car.plant
        self.context = self.plant.CreateDefaultContext()

    def at(self, x: np.ndarray) -> dict[str, float]:
        plant, ctx, lay = self.plant, self.context, self.car.layout
        plant.SetPositions(ctx, x[: lay.nq])
        X_WC = plant.EvalBodyPoseInWorld(ctx, self.car.chassis)
        R_CW = X_WC.rotation().inverse()
        out = {}
        for c in CORNERS:
            ci = self.car.corners[c]
            # The hub frame does not spin: camber and toe from the upright's hub.
            X_WH = ci.wheel_joint.frame_on_parent().CalcPoseInWorld(ctx)
            R = (R_CW @ X_WH.rotation()).matrix()
            camber, toe = wheel_angles(R, ci.geometry.left)
            # Steer: the wheel's heading relative to the chassis, positive to the left.
            heading = math.atan2(R[1, 0], R[0, 0])
            out[f"{c}_camber_rad"] = camber
            out[f"{c}_toe_rad"] = toe
            out[f"{c}_steer_rad"] = heading
            out[f"{c}_wheel_speed_radps"] = float(x[lay.wheel_spin_v[c]])
            p_C = X_WC.inverse().multiply(X_WH.translation())
            out[f"{c}_wheel_center_z_m"] = float(X_WH.translation()[2])
            out[f"{c}_wheel_travel_m"] = float(p_C[2] - ci.geometry.wheel_center[2])
        out["rack_m"] = float(x[lay.rack_q])
        out["pinion_rad"] = float(x[lay.pinion_q])
        return out


def wheel_channels(car, states: np.ndarray) -> dict[str, np.ndarray]:
    wk = WheelKinematics(car)
    rows = [wk.at(x) for x in states]
    return {k: np.array([r[k] for r in rows]) for k in rows[0]} if rows else {}


def link_channels(car, full_states: np.ndarray, sample_index: np.ndarray, tire_rows=None,
                  drive_torques=None, road=None) -> dict[str, np.ndarray]:
    """Link tensions at the full-rate rows ``sample_index`` (each >= 1).

    The force acting during the step into row k is rebuilt from q of row k-1 and
    v of row k. Rigid links (no constraint law) are taken from the uprights'
    equations of motion instead, with the tire wrench of step k-1 from
    ``tire_rows`` = (full-rate tire channel rows, their names): see
    :mod:`fst_drake.loads.link_forces`.
    """
    from fst_drake.forces.drive_reaction import reaction_moments
    from fst_drake.loads.tire_wrench import tire_wrenches

    lf = LinkForces(car)
    nq = car.layout.nq
    rigid = not car.compliant
    out = np.empty((len(sample_index), len(lf.names)))
    for i, k in enumerate(sample_index):
        k = min(max(int(k), 1), len(full_states) - 1)
        if rigid and tire_rows is not None and k - 1 < len(tire_rows[0]):
            row = dict(zip(tire_rows[1], tire_rows[0][k - 1]))
            w = tire_wrenches(car, full_states[k - 1], row, road)
            m = None
            if drive_torques is not None and k - 1 < len(drive_torques):
                m = reaction_moments(car, full_states[k - 1], drive_torques[k - 1])
            out[i] = lf.from_upright_balance(full_states[k - 1], full_states[k], w, m)
        else:
            out[i] = lf.from_constraints(full_states[k - 1, :nq], full_states[k, nq:])
    return {name: out[:, j] for j, name in enumerate(lf.names)}
