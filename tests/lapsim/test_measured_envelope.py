"""The measured lateral limit as data: its file, the car's hash, and the envelope the laps plan on."""

from __future__ import annotations

import numpy as np
import pytest

from fst_drake.errors import InputError
from fst_drake.lapsim.envelope import car_envelope, lap_envelope
from fst_drake.vehicle import lateral_limit_def as ld
from fst_drake.vehicle.vehicle import DEFAULT_VEHICLE_DIR, load_vehicle, write_resolved_vehicle


@pytest.fixture(scope="module")
def car():
    return load_vehicle(DEFAULT_VEHICLE_DIR)


def _measured(vehicle, points):
    return ld.LateralLimit(
        vehicle_hash=ld.vehicle_hash(vehicle),
        points=[ld.LimitPoint(r, v, a, c) for r, v, a, c in points],
        file="test",
    )


def test_the_hash_sees_a_changed_part_and_not_the_copy_a_run_folder_keeps(car, tmp_path):
    h = ld.vehicle_hash(car)
    assert ld.vehicle_hash(load_vehicle(DEFAULT_VEHICLE_DIR)) == h
    assert ld.vehicle_hash(load_vehicle(DEFAULT_VEHICLE_DIR, ["vehicle.front.anti_roll_bar.rate=200"])) != h
    assert ld.vehicle_hash(load_vehicle(DEFAULT_VEHICLE_DIR, ["vehicle.powertrain.gearbox.ratio=4.2"])) != h
    # The launch events switch traction control on: the same car for its lateral limit.
    assert ld.vehicle_hash(load_vehicle(DEFAULT_VEHICLE_DIR, ["vehicle.powertrain.traction_control.enabled=true"])) == h
    # ... and an endurance's energy strategy sets the accumulator's limit: the same grip.
    assert (
        ld.vehicle_hash(load_vehicle(DEFAULT_VEHICLE_DIR, ["vehicle.powertrain.accumulator.power_limit_W=25000"])) == h
    )
    assert (
        ld.vehicle_hash(load_vehicle(DEFAULT_VEHICLE_DIR, ["vehicle.powertrain.accumulator.regen_power_limit_W=1000"]))
        != h
    )
    write_resolved_vehicle(car, tmp_path / "vehicle")
    copy = load_vehicle(tmp_path / "vehicle")
    assert ld.vehicle_hash(copy) == h
    # The measured file travels with the car (a run folder's vehicle/ plans on what the run planned on).
    if car.lateral_limit is not None:
        assert copy.lateral_limit == ld.read(tmp_path / "vehicle")
        assert copy.lateral_limit.points == car.lateral_limit.points


def test_a_measured_ratio_scales_the_lateral_limit_and_nothing_else(car):
    import copy

    computed = car_envelope(car)
    c = copy.copy(car)
    # 0.8 at 10 m/s, 0.9 at 20 m/s: interpolated between, held beyond.
    c.lateral_limit = _measured(car, [(8.0, 10.0, 8.0, 10.0), (30.0, 20.0, 13.5, 15.0)])
    env = lap_envelope(c)
    assert env.lateral == "measured" and "measured" in env.source
    for v, k in ((5.0, 0.8), (10.0, 0.8), (15.0, 0.85), (20.0, 0.9), (40.0, 0.9)):
        assert env.ay(v) == pytest.approx(k * computed.ay(v), rel=1e-9)
        assert env.ax_drive(v) == pytest.approx(computed.ax_drive(v), rel=1e-9)
        assert env.ax_brake(v) == pytest.approx(computed.ax_brake(v), rel=1e-9)
    # The friction ellipse on the measured lateral limit: at 60 % of it, sqrt(1 - 0.36) of the braking.
    v = 15.0
    assert env.ax_brake(v, 0.6 * env.ay(v)) - env._drag[30] == pytest.approx(
        0.8 * (computed.ax_brake(v) - computed._drag[30]), rel=1e-6
    )


def test_a_file_of_another_car_or_none_gives_the_computed_envelope_saying_why(car):
    import copy

    computed = car_envelope(car)
    c = copy.copy(car)
    c.lateral_limit = None
    env = lap_envelope(c)
    assert env.lateral == "computed" and "no measured lateral limit" in env.source
    np.testing.assert_array_equal(env.ay_max, computed.ay_max)
    other = load_vehicle(DEFAULT_VEHICLE_DIR, ["vehicle.front.anti_roll_bar.rate=200"])
    other.lateral_limit = _measured(car, [(8.0, 10.0, 8.0, 10.0)])
    env = lap_envelope(other)
    assert env.lateral == "computed" and "another version" in env.source
    np.testing.assert_array_equal(env.ay_max, car_envelope(other).ay_max)


def test_bad_files_are_one_line_naming_the_key(tmp_path):
    good = {
        "vehicle_hash": "a" * 64,
        "points": [{"radius_m": 8, "speed_mps": 10, "lateral_limit_mps2": 13, "computed_mps2": 15}],
    }
    assert ld.parse(good, "f.yaml").points[0].ratio == pytest.approx(13 / 15)
    for bad, key in (
        ({**good, "vehicle_hash": "xyz"}, "vehicle_hash"),
        ({**good, "points": []}, "points"),
        (
            {**good, "points": [{"radius_m": 8, "speed_mps": -1, "lateral_limit_mps2": 13, "computed_mps2": 15}]},
            "speed_mps",
        ),
    ):
        with pytest.raises(InputError) as e:
            ld.parse(bad, "f.yaml")
        assert key in e.value.line() and "f.yaml" in e.value.line()


def test_the_written_file_reads_back(car, tmp_path):
    ll = _measured(car, [(8.0, 10.4, 13.1, 14.6), (15.0, 14.9, 14.7, 16.0)])
    ll.method, ll.measured = 'the "event"', "now"
    (tmp_path / ld.FILE_NAME).write_text(ld.render(ll, "a header\nof two lines"))
    back = ld.read(tmp_path)
    assert back.points == ll.points and back.vehicle_hash == ll.vehicle_hash
    assert back.method == ll.method and back.measured == "now"
