"""Bad vehicle files: one line naming the file and the key, exit status 2, no run folder."""

from __future__ import annotations

import pytest

from fst_drake.cli.main import main
from fst_drake.errors import InputError
from tests.conftest import SCENARIOS, edit

FRONT = "suspension_front.yaml"

# (file, old text, new text, what the message must contain)
CASES = {
    "unknown key": ("chassis.yaml", "driver:\n", "colour: red\ndriver:\n", ["chassis.yaml: colour: unknown key"]),
    "missing key": (FRONT, "static_toe_deg: -0.2", "", [f"{FRONT}: static_toe_deg: missing key"]),
    "wrong type": (
        "chassis.yaml",
        "mass: 186.2",
        "mass: heavy",
        ["chassis.yaml: sprung.mass: expected a number", "heavy"],
    ),
    "two numbers for a point": (
        FRONT,
        "lower_front_inboard:  [ 0.200, 0.205, 0.135]",
        "lower_front_inboard:  [ 0.200, 0.205]",
        [f"{FRONT}: hardpoints.lower_front_inboard: expected [x, y, z] in metres, got 2 numbers"],
    ),
    "non-positive mass": (
        "chassis.yaml",
        "mass: 75.0",
        "mass: 0.0",
        ["chassis.yaml: driver.mass: expected a positive number"],
    ),
    "non-positive stiffness": (
        FRONT,
        "rate: 61000.0",
        "rate: -61000.0",
        [f"{FRONT}: coilover.spring.rate: expected a positive number"],
    ),
    "non-positive length": (
        "steering.yaml",
        "length: 0.45",
        "length: 0",
        ["steering.yaml: shaft.length: expected a positive number"],
    ),
    "zero-length link": (
        FRONT,
        "upper_outboard:       [-0.010, 0.550, 0.345]",
        "upper_outboard:       [ 0.180, 0.265, 0.306]",
        [f"{FRONT}: hardpoints.upper_outboard: the upper_front link has zero length"],
    ),
    "coincident hardpoints": (
        FRONT,
        "pushrod_outboard:     [ 0.000, 0.540, 0.170]",
        "pushrod_outboard:     [ 0.000, 0.570, 0.150]",
        [f"{FRONT}: hardpoints.pushrod_outboard: coincides with hardpoints.lower_outboard"],
    ),
    # The upper rear leg on the same line as the upper front leg: the six
    # links no longer locate the upright.
    "cannot be assembled": (
        FRONT,
        "upper_rear_inboard:   [-0.180, 0.270, 0.296]",
        "upper_rear_inboard:   [ 0.085, 0.4075, 0.3255]",
        [f"{FRONT}: hardpoints", "cannot be assembled"],
    ),
    "wheel below the ground": (
        FRONT,
        "wheel_center:         [ 0.000, 0.620, 0.255]",
        "wheel_center:         [ 0.000, 0.620, -0.050]",
        [f"{FRONT}: hardpoints.wheel_center: expected the wheel centre above the ground"],
    ),
    "unknown material": (
        FRONT,
        "material: cfrp_tube",
        "material: unobtainium",
        [f"{FRONT}: links.upper_front.material: expected a material"],
    ),
    "wall unlike its laminate": (
        FRONT,
        "wall: 0.00106              # m, 7 plies",
        "wall: 0.00200              # m, 7 plies",
        [f"{FRONT}: links.upper_front.wall: expected the cfrp_tube laminate's cured thickness"],
    ),
    "not YAML": ("chassis.yaml", "driver:\n", "driver: [\n", ["chassis.yaml: line", "not valid YAML"]),
}


@pytest.mark.parametrize("case", sorted(CASES))
def test_bad_vehicle_file(case, car_copy, tmp_path, capsys):
    file, old, new, expected = CASES[case]
    edit(car_copy / file, old, new)
    out = tmp_path / "run"
    status = main(["run", str(SCENARIOS / "static.yaml"), "--vehicle", str(car_copy), "--out", str(out), "--quiet"])
    err = capsys.readouterr().err
    assert status == 2
    lines = [l for l in err.splitlines() if l.strip()]
    assert len(lines) == 1, err
    for text in expected:
        assert text in lines[0], lines[0]
    assert "Traceback" not in err
    assert not out.exists() and not out.with_name("run.partial").exists()


def test_cannot_be_assembled_case_really_is_collinear():
    """The 'cannot be assembled' edit puts the upper rear leg on the upper front leg's line."""
    import numpy as np

    outboard = np.array([-0.010, 0.550, 0.345])
    front_in = np.array([0.180, 0.265, 0.306])
    rear_in = np.array([0.085, 0.4075, 0.3255])
    assert np.linalg.norm(np.cross(front_in - outboard, rear_in - outboard)) < 1e-9


def test_bad_scenario_key(tmp_path, capsys):
    status = main(
        ["run", str(SCENARIOS / "static.yaml"), "--set", "road.frictio=0.7", "--out", str(tmp_path / "r"), "--quiet"]
    )
    err = capsys.readouterr().err
    assert status == 2 and "road.frictio: unknown key" in err and len(err.strip().splitlines()) == 1


# -- issue 13 item 8: degenerate geometry ----------------------------------------------------------
def test_ball_joints_nearly_coinciding_across_links_are_refused():
    """upper_outboard 5 mm above lower_outboard: the upright is nearly free to turn."""
    from fst_drake.vehicle.vehicle import load_vehicle

    with pytest.raises(InputError) as e:
        load_vehicle(None, ["vehicle.front.hardpoints.upper_outboard=[0.0, 0.570, 0.155]"])
    msg = e.value.line()
    assert "hardpoints.upper_outboard" in msg and "lower_outboard" in msg and "cannot be assembled" in msg


def test_a_ball_joint_outside_the_wheel_is_refused_before_the_run(tmp_path, capsys):
    """The lower ball joint 0.5 m outboard: refused with one line, exit 2, no run folder left."""
    from fst_drake.cli.main import main
    from tests.conftest import SCENARIOS

    out = tmp_path / "run"
    assert (
        main(
            [
                "run",
                str(SCENARIOS / "static.yaml"),
                "--quiet",
                "--out",
                str(out),
                "--set",
                "vehicle.front.hardpoints.lower_outboard=[0.0, 1.07, 0.150]",
            ]
        )
        == 2
    )
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1
    assert "suspension_front.yaml: hardpoints.lower_outboard: expected a ball joint inside the wheel" in err
    assert not out.exists() and not out.with_name("run.partial").exists()


def test_a_ball_joint_in_the_tire_is_refused_and_the_built_in_car_passes():
    from fst_drake.plant.geometry import check_ball_joints_in_wheel
    from fst_drake.vehicle.vehicle import load_vehicle

    check_ball_joints_in_wheel(load_vehicle())  # the built-in car's joints are inside its 10 in rims
    # 0.20 m below the wheel centre, in the wheel's width: beyond the 0.127 m rim, in the tire.
    v = load_vehicle(None, ["vehicle.rear.hardpoints.lower_outboard=[-1.575, 0.550, 0.055]"])
    with pytest.raises(InputError, match="hardpoints.lower_outboard: expected a ball joint within the rim"):
        check_ball_joints_in_wheel(v)
