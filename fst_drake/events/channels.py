"""Turn the logged plant state into the run's vehicle channels.

Chassis pose and motion in vehicle axes (ISO 8855: x forward, y left, z up),
each wheel's camber, toe (steer) and spin rate relative to the chassis, and the
axial force in every link, all at the sample instants.
"""

from __future__ import annotations

import numpy as np
from pydrake.common.eigen_geometry import Quaternion
from pydrake.math import RotationMatrix

from fst_drake.plant.layout import CORNERS
from fst_drake.plant.link_forces import LinkForces

CHASSIS_CHANNELS = [
    "x_m",
    "y_m",
    "z_m",
    "roll_rad",
    "pitch_rad",
    "yaw_rad",
    "vx_mps",
    "vy_mps",
    "vz_mps",
    "roll_rate_radps",
    "pitch_rate_radps",
    "yaw_rate_radps",
    "ax_mps2",
    "ay_mps2",
    "az_mps2",
    "speed_mps",
]


def chassis_rotation(x: np.ndarray, layout) -> RotationMatrix:
    q = x[layout.chassis_q[:4]]
    return RotationMatrix(Quaternion(q / np.linalg.norm(q)))


def quaternion_matrices(q: np.ndarray) -> np.ndarray:
    """Rotation matrices (n, 3, 3) of quaternions ``[w, x, y, z]`` (n, 4), normalised first
    (as the plant does for a floating joint's pose)."""
    q = np.asarray(q, float)
    q = q / np.linalg.norm(q, axis=-1, keepdims=True)
    w, x, y, z = q[..., 0], q[..., 1], q[..., 2], q[..., 3]
    R = np.empty(q.shape[:-1] + (3, 3))
    R[..., 0, 0] = 1.0 - 2.0 * (y * y + z * z)
    R[..., 0, 1] = 2.0 * (x * y - w * z)
    R[..., 0, 2] = 2.0 * (x * z + w * y)
    R[..., 1, 0] = 2.0 * (x * y + w * z)
    R[..., 1, 1] = 1.0 - 2.0 * (x * x + z * z)
    R[..., 1, 2] = 2.0 * (y * z - w * x)
    R[..., 2, 0] = 2.0 * (x * z - w * y)
    R[..., 2, 1] = 2.0 * (y * z + w * x)
    R[..., 2, 2] = 1.0 - 2.0 * (x * x + y * y)
    return R


def _floating_pose(states: np.ndarray, q0: int) -> tuple[np.ndarray, np.ndarray]:
    """(R_WB, p_WB) of a body on a quaternion floating joint whose 7 positions start at ``q0``."""
    return quaternion_matrices(states[:, q0 : q0 + 4]), states[:, q0 + 4 : q0 + 7]


class YawUnwrap:
    """``np.unwrap`` of the yaw, fed in pieces (a run collected in chunks, :mod:`fst_drake.events.stream`):
    the same numbers, bit for bit, as ``np.unwrap`` of the whole.

    numpy's unwrap adds to each angle the running sum of the per-step corrections (``mod`` of the
    step into [-pi, pi) less the step, zero for a step under pi); the sum is sequential, so carrying
    the last raw angle and the sum so far continues it exactly.
    """

    def __init__(self) -> None:
        self._last: float | None = None
        self._sum = 0.0

    def __call__(self, p: np.ndarray) -> np.ndarray:
        p = np.asarray(p, float)
        if not len(p):
            return p.copy()
        first = self._last is None
        dd = np.diff(p) if first else np.diff(np.concatenate([[self._last], p]))
        ddmod = np.mod(dd + np.pi, 2.0 * np.pi) - np.pi
        np.copyto(ddmod, np.pi, where=(ddmod == -np.pi) & (dd > 0))
        correct = ddmod - dd
        np.copyto(correct, 0.0, where=np.abs(dd) < np.pi)
        total = np.concatenate([[self._sum], correct]).cumsum()
        up = p.copy()
        if first:
            up[1:] = p[1:] + total[1:]
        else:
            up = p + total[1:]
        self._last = float(p[-1])
        self._sum = float(total[-1])
        return up


def chassis_channels(
    states: np.ndarray, times: np.ndarray, layout, full_states: np.ndarray, full_times: np.ndarray, unwrap=None
) -> dict[str, np.ndarray]:
    """Chassis channels at the sample instants ``times`` (rows of ``states``).

    Accelerations come from the full-rate state log by a central difference of
    the world-frame velocity, then rotated into vehicle axes. Every sample at once.
    ``unwrap``: the yaw's unwrapping (a :class:`YawUnwrap` carried across the chunks of a
    streamed run); default ``np.unwrap`` of these samples.
    """
    vq = layout.chassis_v
    # Acceleration in world at full rate, then sampled.
    v_full = full_states[:, vq[3:6]]
    a_full = np.gradient(v_full, full_times, axis=0) if len(full_times) > 2 else np.zeros_like(v_full)
    idx = np.clip(np.searchsorted(full_times, times - 1e-9), 0, len(full_times) - 1)
    R, p = _floating_pose(states, layout.chassis_q[0])
    w_W = states[:, vq[0:3]]
    v_W = states[:, vq[3:6]]
    # Vehicle axes: R^T times the world vector.
    v_C = np.einsum("nji,nj->ni", R, v_W)
    w_C = np.einsum("nji,nj->ni", R, w_W)
    a_C = np.einsum("nji,nj->ni", R, a_full[idx])
    # Roll-pitch-yaw (ISO 8855 z-y-x): R = Rz(yaw) Ry(pitch) Rx(roll).
    roll = np.arctan2(R[:, 2, 1], R[:, 2, 2])
    pitch = np.arctan2(-R[:, 2, 0], np.hypot(R[:, 0, 0], R[:, 1, 0]))
    yaw = np.arctan2(R[:, 1, 0], R[:, 0, 0])
    cols = [
        p[:, 0],
        p[:, 1],
        p[:, 2],
        roll,
        pitch,
        yaw,
        v_C[:, 0],
        v_C[:, 1],
        v_C[:, 2],
        w_C[:, 0],
        w_C[:, 1],
        w_C[:, 2],
        a_C[:, 0],
        a_C[:, 1],
        a_C[:, 2],
        np.hypot(v_W[:, 0], v_W[:, 1]),
    ]
    out = {k: np.array(c, float) for k, c in zip(CHASSIS_CHANNELS, cols)}
    # Yaw unwrapped so a skid pad's laps read as a continuous angle.
    out["yaw_rad"] = (unwrap or np.unwrap)(out["yaw_rad"])
    return out


def wheel_channels(car, states: np.ndarray) -> dict[str, np.ndarray]:
    """Camber, toe, steer, spin rate, centre height and travel of each wheel relative
    to the chassis, and the rack and pinion positions, at every row of ``states``.

    The chassis and the uprights are on floating joints, so their poses are read
    from the state; the hub frame (on the upright, not spinning) is fixed in it.
    """
    lay = car.layout
    states = np.atleast_2d(states)
    if len(states) == 0:
        return {}
    R_WC, p_WC = _floating_pose(states, lay.chassis_q[0])
    out: dict[str, np.ndarray] = {}
    for c in CORNERS:
        ci = car.corners[c]
        hub = ci.wheel_joint.frame_on_parent()
        assert hub.body().index() == ci.upright.index(), "the wheel's joint must sit on its upright"
        X_UH = hub.GetFixedPoseInBodyFrame()
        R_WU, p_WU = _floating_pose(states, lay.upright_q[c])
        R_WH = R_WU @ X_UH.rotation().matrix()
        p_WH = p_WU + R_WU @ X_UH.translation()
        R = np.einsum("nji,njk->nik", R_WC, R_WH)  # hub in chassis axes
        a = R[:, :, 1]  # spin axis, pointing left
        # The left-equivalent outward axis (geometry.wheel_angles, on whole arrays).
        out_ax = a if ci.geometry.left else a * np.array([-1.0, 1.0, -1.0])
        p_C = np.einsum("nji,nj->ni", R_WC, p_WH - p_WC)
        out[f"{c}_camber_rad"] = -np.arcsin(np.clip(out_ax[:, 2], -1.0, 1.0))
        out[f"{c}_toe_rad"] = np.arctan2(out_ax[:, 0], out_ax[:, 1])
        # Steer: the wheel's heading relative to the chassis, positive to the left.
        out[f"{c}_steer_rad"] = np.arctan2(R[:, 1, 0], R[:, 0, 0])
        out[f"{c}_wheel_speed_radps"] = states[:, lay.wheel_spin_v[c]].astype(float)
        out[f"{c}_wheel_center_z_m"] = p_WH[:, 2].copy()
        out[f"{c}_wheel_travel_m"] = p_C[:, 2] - ci.geometry.wheel_center[2]
    out["rack_m"] = states[:, lay.rack_q].astype(float)
    out["pinion_rad"] = states[:, lay.pinion_q].astype(float)
    return out


def link_channels(
    car, full_states: np.ndarray, sample_index: np.ndarray, tire_rows=None, drive_torques=None, road=None
) -> dict[str, np.ndarray]:
    """Link tensions at the full-rate rows ``sample_index`` (each >= 1).

    The force acting during the step into row k is rebuilt from q of row k-1 and
    v of row k. Rigid links (no constraint law) are taken from the uprights'
    equations of motion instead, with the tire wrench of step k-1 from
    ``tire_rows`` = (full-rate tire channel rows, their names): see
    :mod:`fst_drake.plant.link_forces`.
    """
    from fst_drake.forces.drive_reaction import reaction_moments_many
    from fst_drake.plant.tire_wrench import tire_wrenches_many

    lf = LinkForces(car)
    nq = car.layout.nq
    ks = np.clip(np.asarray(sample_index, int), 1, len(full_states) - 1)
    if car.compliant or tire_rows is None:
        out = lf.from_constraints_many(full_states[ks - 1, :nq], full_states[ks, nq:])
        return {name: out[:, j] for j, name in enumerate(lf.names)}
    # Rigid links (no constraint law: NaN) from the uprights' balance wherever the
    # step's tire forces were logged.
    out = np.full((len(ks), len(lf.names)), np.nan)
    has = ks - 1 < len(tire_rows[0])
    kb = ks[has]
    w = tire_wrenches_many(car, full_states[kb - 1], tire_rows[0][kb - 1], tire_rows[1], road)
    m = None
    if drive_torques is not None:
        # A step without its logged torques (the last one) counts as torque-free, as before.
        torques = np.zeros((len(kb), 2))
        logged = kb - 1 < len(drive_torques)
        torques[logged] = drive_torques[kb[logged] - 1]
        m = reaction_moments_many(car, full_states[kb - 1], torques)
    out[has] = lf.from_upright_balance_many(full_states[kb - 1], full_states[kb], w, m)
    return {name: out[:, j] for j, name in enumerate(lf.names)}
