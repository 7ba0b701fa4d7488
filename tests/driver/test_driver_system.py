"""DriverSystem in a Drake loop with a kinematic bicycle: tables, speed control, path following."""

import dataclasses as dc
import math

import numpy as np
import pytest
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder
from pydrake.systems.primitives import VectorLogSink

from fst_drake.driver.config import DriverDef, InputChannelDef, PathFollowDef, SpeedControlDef, SpeedTargetDef, validate
from fst_drake.driver.path import Path
from fst_drake.driver.system import DriverSystem
from tests.driver.driver_rigs import STEERING_RATIO, WHEELBASE, KinematicBicycle
from tests.forces.forces_rigs import car_layout

R_SKIDPAD = 9.125


def simulate(driver: DriverDef, x0, t_end: float, understeer: float = 0.0, path: Path | None = None):
    """Run driver + bicycle; returns (times, channels dict) logged at 5 ms."""
    validate(driver, "test")
    builder = DiagramBuilder()
    bike = builder.AddSystem(KinematicBicycle(x0, understeer=understeer))
    drv = builder.AddSystem(DriverSystem(car_layout(), driver, WHEELBASE, STEERING_RATIO, path=path))
    builder.Connect(bike.get_output_port(), drv.GetInputPort("plant_state"))
    for name in ("steering_wheel_rad", "throttle", "brake_pedal_N"):
        builder.Connect(drv.GetOutputPort(name), bike.GetInputPort(name))
    log = builder.AddSystem(VectorLogSink(len(drv.channel_names()), 0.005))
    builder.Connect(drv.GetOutputPort("channels"), log.get_input_port())
    sim = Simulator(builder.Build())
    sim.AdvanceTo(t_end)
    data = log.FindLog(sim.get_context())
    return data.sample_times(), dict(zip(drv.channel_names(), data.data()))


def test_open_loop_tables_against_time_and_distance():
    d = DriverDef(
        steering=InputChannelDef(mode="time", table=[[0.0, 0.0], [1.0, 0.5]]),
        throttle=InputChannelDef(mode="time", table=[[0.0, 0.0], [0.5, 1.0]]),
        brake=InputChannelDef(mode="distance", table=[[0.0, 0.0], [10.0, 0.0], [11.0, 600.0]]),
    )
    t, ch = simulate(d, (0.0, 0.0, 0.0, 0.0), 3.0)
    # Outputs are held between 200 Hz updates, and the log samples at time t
    # before the update at t, so it shows the update of t - hold (or the
    # initialisation at t = 0).
    hold = 1.0 / d.update_rate_Hz
    t_upd = np.maximum(0.0, np.round(t / hold) - 1.0) * hold
    assert ch["steering_wheel_rad"] == pytest.approx(np.interp(t_upd, [0.0, 1.0], [0.0, 0.5]), abs=1e-9)
    assert ch["throttle_frac"] == pytest.approx(np.interp(t_upd, [0.0, 0.5], [0.0, 1.0]), abs=1e-9)
    dist = ch["driver_distance_m"]
    assert np.all(np.diff(dist) >= 0.0) and dist[-1] > 11.0
    # Brake follows the distance table (distance lags by at most one update).
    assert ch["brake_pedal_N"] == pytest.approx(np.interp(dist, [0.0, 10.0, 11.0], [0.0, 0.0, 600.0]), abs=25.0)
    assert ch["brake_pedal_N"][-1] == pytest.approx(600.0)


def test_speed_controller_tracks_target_and_never_presses_both_pedals():
    d = DriverDef(
        throttle=InputChannelDef(mode="closed_loop"),
        brake=InputChannelDef(mode="closed_loop"),
        speed_control=SpeedControlDef(
            target=SpeedTargetDef(mode="time", table=[[0.0, 12.0], [6.0, 12.0], [6.01, 5.0]])
        ),
    )
    t, ch = simulate(d, (0.0, 0.0, 0.0, 5.0), 12.0)
    v, thr, brk = ch["driver_speed_mps"], ch["throttle_frac"], ch["brake_pedal_N"]
    assert not np.any((thr > 0.0) & (brk > 0.0))
    i_acc = (t > 4.0) & (t < 6.0)
    assert np.max(np.abs(v[i_acc] - 12.0)) < 0.05
    assert np.max(thr[t < 1.0]) == pytest.approx(1.0)  # accelerating at full throttle
    assert np.max(brk[(t > 6.0) & (t < 7.0)]) > 100.0  # brakes to slow down
    assert np.max(np.abs(v[t > 10.0] - 5.0)) < 0.05
    assert np.all(ch["driver_target_speed_mps"][t > 6.1] == 5.0)


def circle_driver(k_int: float | None = None, understeer_ff: float = 0.0) -> DriverDef:
    """Closed loop on everything at 10 m/s; ``k_int`` None keeps the default cross-track integral gain."""
    follow = PathFollowDef(understeer_gradient_rad_per_mps2=understeer_ff)
    if k_int is not None:
        follow = dc.replace(follow, ki_cross_track_rad_per_m_s=k_int)
    return DriverDef(
        steering=InputChannelDef(mode="closed_loop"),
        throttle=InputChannelDef(mode="closed_loop"),
        brake=InputChannelDef(mode="closed_loop"),
        speed_control=SpeedControlDef(target=SpeedTargetDef(mode="constant", value_mps=10.0)),
        path_follow=follow,
    )


def skidpad_circle(laps: float) -> Path:
    # Rear axle starts at the circle's bottom point heading +x, turning left.
    return Path.circle((0.0, R_SKIDPAD), R_SKIDPAD, turn="left", laps=laps)


def test_path_follower_holds_a_constant_radius_circle():
    lap_time = 2 * math.pi * R_SKIDPAD / 10.0
    t, ch = simulate(circle_driver(), (0.0, 0.0, 0.0, 10.0), 3 * lap_time, path=skidpad_circle(4))
    cte = ch["driver_cross_track_error_m"]
    after_first_lap = t > lap_time
    assert np.max(np.abs(cte)) < 0.01  # a few millimetres of polyline chord error at most
    assert np.max(np.abs(cte[after_first_lap])) < 0.005
    # Steady steer is the kinematic one for this radius, through the steering ratio.
    sw = ch["steering_wheel_rad"][after_first_lap]
    assert np.mean(sw) == pytest.approx(math.atan(WHEELBASE / R_SKIDPAD) * STEERING_RATIO, rel=0.02)
    assert ch["driver_distance_m"][-1] == pytest.approx(3 * lap_time * 10.0, rel=0.01)


@pytest.mark.slow
def test_cross_track_integral_removes_an_understeering_cars_offset():
    """A bicycle that understeers (K = 0.003 rad per m/s^2: 19 % less curvature at 10 m/s)."""
    lap_time = 2 * math.pi * R_SKIDPAD / 10.0
    t, ch = simulate(circle_driver(0.0), (0.0, 0.0, 0.0, 10.0), 3 * lap_time, understeer=0.003, path=skidpad_circle(4))
    offset_pp = np.mean(ch["driver_cross_track_error_m"][t > 2 * lap_time])
    assert offset_pp < -0.1  # pure pursuit alone runs wide (right of a left turn)
    t, ch = simulate(circle_driver(), (0.0, 0.0, 0.0, 10.0), 3 * lap_time, understeer=0.003, path=skidpad_circle(4))
    assert np.max(np.abs(ch["driver_cross_track_error_m"][t > lap_time])) < 0.02
    assert np.max(np.abs(ch["driver_cross_track_error_m"][t > 2 * lap_time])) < 0.005


def test_path_follower_converges_onto_a_line_from_an_offset():
    line = Path.line((0.0, 0.0), (200.0, 0.0))
    t, ch = simulate(circle_driver(), (0.0, 1.0, 0.0, 10.0), 6.0, path=line)
    cte = ch["driver_cross_track_error_m"]
    assert cte[0] == pytest.approx(1.0)
    assert np.max(np.abs(cte[t > 4.0])) < 0.01
    assert np.min(cte) > -0.15  # little overshoot
    assert np.max(np.abs(np.diff(ch["steering_wheel_rad"]))) <= 8.0 * 0.005 + 1e-9  # rate limit


def test_stop_target_ends_in_a_brake_hold_not_a_creep():
    d = DriverDef(
        throttle=InputChannelDef(mode="closed_loop"),
        brake=InputChannelDef(mode="closed_loop"),
        speed_control=SpeedControlDef(
            target=SpeedTargetDef(mode="time", table=[[0.0, 15.0], [2.0, 15.0], [2.01, 0.0]])
        ),
    )
    t, ch = simulate(d, (0.0, 0.0, 0.0, 15.0), 6.0)
    v = ch["driver_speed_mps"]
    assert np.all(v[t > 5.0] == 0.0)
    assert np.all(ch["brake_pedal_N"][t > 5.0] == d.speed_control.standstill_brake_N)
    assert np.all(ch["throttle_frac"][t > 2.1] == 0.0)
