"""The link loads of a dynamic event: free-body closure of every upright, and the quasi-static
statics against the dynamic model at steady instants of the skid pad."""

from __future__ import annotations

import numpy as np
import pytest

from fst_drake.events.run_folder import RunFolder
from fst_drake.loads.cases.statics_check import StaticsCheck, steady_samples, worst_relative_error
from fst_drake.mechanics.free_body import force_residuals, upright_closure
from fst_drake.mechanics.weight_transfer import G, mass_properties
from fst_drake.plant.layout import CORNERS

pytestmark = pytest.mark.slow


def test_uprights_close_as_free_bodies_through_the_turn_in(skidpad_run):
    """Over the entry and the turn-in onto the circle (braking, steering, load transfer), at every
    other plant step: the recorded link forces (constraint law), the tire wrench, gravity and the
    upright's inertia balance. Once through the plant's own equations of motion (an independent
    solve for the six tensions), once by Newton's second law summed by hand."""
    _, run, tire_rows, tire_names = skidpad_run
    assert run.status == "ok", run.reason
    t = run.full_times
    steps = np.nonzero((t >= 0.8) & (t <= 3.5))[0][::2]
    res = upright_closure(
        run.cd.car, t, run.full_states, tire_rows, tire_names, steps, drive_torques=run.full_drive_torques
    )
    # A dynamic window: the loads swing by hundreds of newtons and the car turns hard.
    swing = np.ptp(res.from_constraints, axis=0).max()
    assert swing > 500.0
    ay = run.channels["ay_mps2"][(run.times >= 0.8) & (run.times <= 3.5)]
    assert np.abs(ay).max() > 0.8 * G
    assert res.max_residual_N < 2.0, f"free-body residual {res.max_residual_N:.3g} N"
    hand = force_residuals(run.cd.car, run.full_states, tire_rows, tire_names, res.steps, res.from_constraints)
    assert np.abs(hand).max() < 2.0


def test_quasi_static_statics_match_the_dynamic_link_loads_at_steady_instants(skidpad_run):
    """At steady samples on the circle, each upright's 6x6 statics with the measured tire force and
    moment, its measured acceleration and the wheel's gyroscopic moment, link lines where the plant
    had them, reproduce the run's link loads within 5 % on every link carrying more than 200 N.
    The classic shortcuts (lines at design; the weight-transfer model's own contact forces) are
    reported, and the transfer model's vertical loads must be near the measured ones."""
    folder, _, _, _ = skidpad_run
    run = RunFolder(folder)
    ks = steady_samples(run, min_abs_ay_g=0.8, window_s=0.25, max_ay_change_g=0.1, max_speed_change=0.3)
    ks = ks[run.time[ks] > 3.0]
    assert len(ks) >= 5, "no steady part on the circle"
    check = StaticsCheck(run)
    static = {c: check.qs.transfer.solve(0.0, 0.0).tires[c].force[2] for c in CORNERS}
    for k in ks[np.linspace(0, len(ks) - 1, 5).astype(int)]:
        r = check.at(int(k))
        err, where = worst_relative_error(r.dynamic, r.statics_pose, floor_N=200.0)
        design, dwhere = worst_relative_error(r.dynamic, r.statics_design, floor_N=200.0)
        transfer, twhere = worst_relative_error(r.dynamic, r.transfer, floor_N=200.0)
        print(
            f"t = {r.time_s:.2f} s, ay = {r.ay_mps2 / G:.2f} g: statics at pose {100 * err:.2f} % ({where}); "
            f"lines at design {100 * design:.0f} % ({dwhere}); transfer model {100 * transfer:.0f} % ({twhere})"
        )
        assert err < 0.05, f"{where}: {100 * err:.2f} % at t = {r.time_s:.2f} s"
        for c in CORNERS:
            fz_t = r.transfer_contacts.tires[c].force[2]
            fz_m = r.measured_tire_force[c][2]
            assert abs(fz_t - fz_m) < 0.15 * static[c], f"{c}: Fz {fz_t:.0f} N (transfer) against {fz_m:.0f} N"


SKIDPAD_RADIUS_M = 9.125  # the circle's centre line: inner radius 7.625 m + 1.5 m (scenarios/skidpad.yaml)
# The steady-turn model is driven with the radius of the CG's measured path (speed over yaw rate), not
# this nominal one: the driver holds the car 0.2-0.3 m wide of the centre line on the circle (9.05 m at
# t = 5.4 s, 9.33 m at 8.07 s), and the nominal radius then contradicts the measured speed and
# acceleration (v r = v^2 / R 2 % above the measured |a| at 8.07 s): the model's yaw rate, and with it
# every slip angle, would not be the car's.
# Steady means the yaw rate too: |d(yaw rate)/dt| under this everywhere in the +-0.25 s window.
# I_zz ~100 kg m^2 times 0.05 rad/s^2 is ~5 N m against ~1.5 kN m of front-axle yaw moment about the
# CG at 1.4 g (< 1 %): the quasi-static car (no yaw inertia, no tire relaxation) should match there.
# The turn-in's tail (t ~3.0 s, 0.18 rad/s^2) and the yaw-rate swing near 4 s (~0.09) are not steady.
MAX_YAW_ACCEL_RADPS2 = 0.05


def _steady_turn_instants(run):
    ks = steady_samples(
        run,
        min_abs_ay_g=0.8,
        window_s=0.25,
        max_ay_change_g=0.1,
        max_speed_change=0.3,
        max_yaw_accel_radps2=MAX_YAW_ACCEL_RADPS2,
    )
    ks = ks[run.time[ks] > 3.0]
    assert len(ks) >= 3, "no steady part on the circle"
    return ks[np.linspace(0, len(ks) - 1, min(5, len(ks))).astype(int)]


_STEADY_TURN_ERRORS: dict[str, list] = {}


def _steady_turn_errors(skidpad_run):
    """The solves of :func:`_solve_steady_turns`, once per run folder (two tests read them)."""
    folder = str(skidpad_run[0])
    if folder not in _STEADY_TURN_ERRORS:
        _STEADY_TURN_ERRORS[folder] = _solve_steady_turns(skidpad_run)
    return _STEADY_TURN_ERRORS[folder]


def _solve_steady_turns(skidpad_run):
    """The steady-turn method at steady instants, driven by the run's measured CG acceleration, CG speed,
    the radius of the CG's path (speed over yaw rate) and steering-wheel angle (channel
    ``steering_wheel_rad``; a measured input like ax, ay and speed). The steering wheel does not change
    the equations: it is the solve's starting point, which picks the root (the front tires before or
    past their peak at the same Fy)."""
    folder, _, _, _ = skidpad_run
    run = RunFolder(folder)
    check = StaticsCheck(run)
    out = []
    for k in _steady_turn_instants(run):
        r = check.at(int(k), radius_m=check.path_radius(int(k)), turn=True, steering_wheel=True)
        new, where = worst_relative_error(r.dynamic, r.turn, floor_N=200.0)
        old, owhere = worst_relative_error(r.dynamic, r.transfer, floor_N=200.0)
        t = r.turn_case.turn
        print(
            f"t = {r.time_s:.2f} s, path radius {check.path_radius(int(k)):.3f} m: steady-turn method {100 * new:.2f} % "
            f"({where}), classic {100 * old:.0f} % "
            f"({owhere}); front steer {t.front_steer_deg:.1f} deg, steering wheel {np.degrees(t.steering_wheel_rad):.1f} "
            f"deg (run {np.degrees(run.row(int(k))['steering_wheel_rad']):.1f}), residual {t.residual_N:.1e} N"
        )
        out.append((r, new, where, old))
    return out


def test_the_steady_turn_method_improves_on_the_classic_one_on_the_skid_pad(skidpad_run):
    """The whole steady-turn quasi-static method (tire model for every wheel's forces and moments,
    corners posed at the solved steer and travel and moved by the links' and the steering column's
    compliance under the solved loads, vertical loads from the tires' deflections with the chassis's
    heave, roll and pitch from the whole car's balance and each corner's equilibrium), driven by the
    run's measured CG acceleration, CG speed, path radius and steering-wheel angle, against the run's
    link loads at the steady instants (yaw rate steady too). Measured (worst link > 200 N) at
    t = 5.40, 6.07, 7.40, 8.07, 8.74 s: 2.0, 0.9, 2.5, 5.0 (4.96), 2.1 %; 102-120 % for the classic method
    (since g = 9.80665; 2.2, 4.7, 1.9 % at t = 7.40, 8.07, 8.74 s with g = 9.81).
    The residual bar: the front axle at its peak (t = 7.4 s) leaves a fold the solve closes to ~1 N
    of the car's ~4 kN of tire forces.

    t = 8.07 s is the fragile one: the front tires are on the flat top of their Fy(alpha) curve (the
    run sweeps the steering wheel from -72.5 to -78 deg over 7.4-8.15 s with Fy, ay and the yaw rate
    unchanged to 0.5 %), so a newton of front-axle force (the 5 N m of yaw moment the steadiness bar
    lets through is ~3 N) moves the front slip by tenths of a degree, and the fl lower front link
    (~370 N, at the 200 N floor's edge) changes by ~75 N per degree of road-wheel steer."""
    m_g = G * mass_properties(RunFolder(skidpad_run[0]).vehicle).mass
    for r, new, where, old in _steady_turn_errors(skidpad_run):
        assert r.turn_case.turn.residual_N < 1e-3 * m_g
        assert new < 0.10, f"{where}: {100 * new:.1f} % at t = {r.time_s:.2f} s"
        assert new < 0.5 * old


def test_the_steady_turn_method_matches_the_dynamic_link_loads_within_5_percent(skidpad_run):
    for r, new, where, _ in _steady_turn_errors(skidpad_run):
        assert new < 0.05, f"{where}: {100 * new:.1f} % at t = {r.time_s:.2f} s"
