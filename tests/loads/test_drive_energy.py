"""The drive's energy at part throttle: what the motors put into the rear wheels is the logged
torque (issue 13 item 4).

On the skid pad's circle the driver holds a part throttle. Over every plant step there, each
rear wheel's spin balance (SAP's discrete equation of motion of the spin joint, from the plant's
mass matrix, bias and gravity terms at the step's start) is driven by the logged driveshaft
torque and the tire's torque about the spin axis (the logged tire wrench at the contact point):
summed as work, the drive's work in equals the work the wheel passes to the tire plus the work
into its own (and the reflected rotors') motion. A torque applied other than logged (a gear
ratio or an efficiency applied twice, a lag of a step) leaves a gap of its size.
"""

from __future__ import annotations

import numpy as np
import pytest

from fst_drake.plant.tire_wrench import tire_wrenches

pytestmark = pytest.mark.slow


def test_the_rear_wheels_energy_closes_with_the_logged_drive_torque_at_part_throttle(skidpad_run):
    _, run, tire_rows, tire_names = skidpad_run
    car = run.cd.car
    plant, lay = car.plant, car.layout
    ctx = plant.CreateDefaultContext()
    nq, dt = lay.nq, car.time_step
    t = run.full_times
    # On the circle, part throttle, no brakes (the sampled channels say so).
    on = run.times >= 4.0
    throttle = run.channels["throttle_frac"][on]
    assert 0.05 < np.mean(throttle) < 0.6 and np.max(throttle) < 0.9
    for c in ("rl", "rr"):
        assert np.max(np.abs(run.channels[f"{c}_brake_torque_Nm"][on])) < 1e-6
    steps = np.nonzero(t >= 4.0)[0]
    steps = steps[(steps >= 1) & (steps < len(t))][::3]
    work = {c: {"drive": 0.0, "tire": 0.0, "motion": 0.0} for c in ("rl", "rr")}
    for k in steps:
        xp, xn = run.full_states[k - 1], run.full_states[k]
        plant.SetPositionsAndVelocities(ctx, xp)
        lhs = (
            plant.CalcMassMatrix(ctx) @ (xn[nq:] - xp[nq:]) / dt
            + plant.CalcBiasTerm(ctx)
            - plant.CalcGravityGeneralizedForces(ctx)
        )
        wrench = tire_wrenches(car, xp, dict(zip(tire_names, tire_rows[k - 1])))
        for i, c in enumerate(("rl", "rr")):
            X = plant.EvalBodyPoseInWorld(ctx, car.corners[c].wheel)
            axis = X.rotation().matrix()[:, 1]
            p, F, M = wrench[c]
            spin = xn[lay.wheel_spin_v[c]]  # SAP moves the joint with the new velocity
            work[c]["drive"] += run.full_drive_torques[k - 1][i] * spin * dt
            work[c]["tire"] += float(axis @ (np.cross(p - X.translation(), F) + M)) * spin * dt
            work[c]["motion"] += lhs[lay.wheel_spin_vdof[c]] * spin * dt
    for c, w in work.items():
        assert w["drive"] > 1000.0, w  # a real drive: kilojoules over the stretch
        gap = w["drive"] + w["tire"] - w["motion"]
        assert abs(gap) < 1e-4 * w["drive"], f"{c}: {w}, gap {gap:.3g} J"
    # The sampled channel is the applied torque (the same controller state, at the sample's step).
    idx = np.clip(np.searchsorted(t, run.times - 1e-9), 0, len(t) - 1)
    np.testing.assert_allclose(run.channels["rl_drive_torque_Nm"], run.full_drive_torques[idx, 0], atol=1e-9)


def test_the_whole_cars_power_balance_closes_at_part_throttle(skidpad_run):
    """The whole car over the circle's part-throttle stretch: the work of every force but gravity
    (the plant's discrete equations of motion, v_{k+1} . (M dv / dt + C v - g)) against the drive
    (the logged torque at the spin joints and its reaction on the uprights and chassis), the tires
    (the logged wrench on each wheel at its contact point) and the aero drag and downforce. What is
    left is the suspension, the links and the column: springs that give back what they took, and
    dampers that can only take. An energy source (the 0.78 % gain of issue 13 item 4) shows up as a
    positive remainder."""
    from fst_drake.forces.drive_reaction import reaction_moments
    from fst_drake.mechanics.weight_transfer import aero_forces

    _, run, tire_rows, tire_names = skidpad_run
    car = run.cd.car
    plant, lay = car.plant, car.layout
    ctx = plant.CreateDefaultContext()
    nq, dt = lay.nq, car.time_step
    ch0 = car.chassis.floating_velocities_start_in_v()
    t = run.full_times
    steps = np.nonzero(t >= 4.0)[0][::2]
    w = {"all": 0.0, "drive": 0.0, "tire": 0.0, "aero": 0.0}
    for k in steps:
        xp, xn = run.full_states[k - 1], run.full_states[k]
        vn = xn[nq:]
        plant.SetPositionsAndVelocities(ctx, xp)
        lhs = (
            plant.CalcMassMatrix(ctx) @ (vn - xp[nq:]) / dt
            + plant.CalcBiasTerm(ctx)
            - plant.CalcGravityGeneralizedForces(ctx)
        )
        w["all"] += float(vn @ lhs) * dt
        T = run.full_drive_torques[k - 1]
        p = T[0] * vn[lay.wheel_spin_vdof["rl"]] + T[1] * vn[lay.wheel_spin_vdof["rr"]]
        for c, m in reaction_moments(car, xp, T).items():
            u0 = car.corners[c].upright.floating_velocities_start_in_v()
            p += float(m @ vn[u0 : u0 + 3]) - float(m @ vn[ch0 : ch0 + 3])
        w["drive"] += p * dt
        wrench = tire_wrenches(car, xp, dict(zip(tire_names, tire_rows[k - 1])))
        plant.SetPositionsAndVelocities(ctx, np.concatenate([xp[:nq], vn]))  # the step's velocities
        for c, (pt, F, M) in wrench.items():
            V = plant.EvalBodySpatialVelocityInWorld(ctx, car.corners[c].wheel)
            X = plant.EvalBodyPoseInWorld(ctx, car.corners[c].wheel)
            w["tire"] += (
                float(F @ (V.translational() + np.cross(V.rotational(), pt - X.translation())) + M @ V.rotational())
                * dt
            )
        Xc = plant.EvalBodyPoseInWorld(ctx, car.chassis)
        Rc = Xc.rotation().matrix()
        Vc = plant.EvalBodySpatialVelocityInWorld(ctx, car.chassis)
        u = float(Rc[:, 0] @ Vc.translational())
        drag, lift, pa = aero_forces(car.vehicle, u)
        F_a = Rc @ np.array([-np.sign(u) * drag, 0.0, -lift])
        w["aero"] += float(F_a @ (Vc.translational() + np.cross(Vc.rotational(), Rc @ np.asarray(pa)))) * dt
    rest = w["all"] - w["drive"] - w["tire"] - w["aero"]
    assert w["drive"] > 5000.0 and w["tire"] < 0.0 and w["aero"] < 0.0, w
    # The suspension and links dissipate a little and create nothing (measured: -0.04 % of the drive).
    assert -3e-3 * w["drive"] < rest < 2e-4 * w["drive"], f"{w}, remainder {rest:.1f} J"
