"""The quasi-static method: load-case file, weight transfer balances, tire caps, roll stiffness,
each corner's free body, and the ``loadcase`` command."""

from __future__ import annotations

import math

import numpy as np
import pytest

from fst_drake.cli.main import main
from fst_drake.errors import InputError
from fst_drake.loads.cases.load_case_file import LoadCaseDef, load_cases
from fst_drake.loads.cases.quasi_static import QuasiStaticCar
from fst_drake.mechanics.roll_stiffness import roll_stiffness
from fst_drake.mechanics.weight_transfer import G, aero_forces
from fst_drake.plant.layout import CORNERS
from fst_drake.vehicle.vehicle import load_vehicle
from tests.conftest import CAR


@pytest.fixture(scope="module")
def vehicle():
    return load_vehicle()


@pytest.fixture(scope="module")
def qs(vehicle):
    return QuasiStaticCar(vehicle)


def test_the_classic_cases_load_in_file_order():
    cases = load_cases(CAR / "load_cases.yaml")
    names = list(cases)
    assert names[:3] == ["static", "bump", "cornering_left"]
    assert {"braking", "traction", "braking_cornering", "bump_cornering"} <= set(names)
    assert cases["bump"].az_g == 3.0 and cases["braking"].ax_g < 0.0


def test_a_bad_case_is_one_line_naming_the_key(tmp_path):
    p = tmp_path / "cases.yaml"
    p.write_text("cases:\n  weightless:\n    az_g: 0.0\n")
    with pytest.raises(InputError, match=r"cases\.weightless\.az_g"):
        load_cases(p)
    p.write_text("cases:\n  typo:\n    ax: 1.0\n")
    with pytest.raises(InputError):
        load_cases(p)


def test_weight_transfer_balances_the_car(qs, vehicle):
    """Every balance of the rigid car by hand: forces, pitch and roll moments, the roll split."""
    t = qs.transfer
    m, cg = t.mass.mass, t.mass.cg
    ax, ay, az, v = -1.0 * G, 0.9 * G, 1.2, 18.0
    cl = t.solve(ax / G, ay / G, az, v, tire_limit=False)
    D, L, pa = aero_forces(vehicle, v)
    assert pytest.approx(0.5 * 1.225 * vehicle.aero.cda_m2 * v * v) == D
    F = {c: cl.tires[c].force for c in CORNERS}
    P = {c: cl.tires[c].point for c in CORNERS}
    assert sum(F[c][2] for c in CORNERS) == pytest.approx(m * G * az + L, rel=1e-12)
    assert sum(F[c][0] for c in CORNERS) == pytest.approx(m * ax + D, rel=1e-12)
    assert sum(F[c][1] for c in CORNERS) == pytest.approx(m * ay, rel=1e-12)
    # Pitch and roll about the origin on the ground (tires at z = 0).
    pitch = sum(P[c][0] * F[c][2] for c in CORNERS)
    assert pitch == pytest.approx(m * G * az * cg[0] + L * pa[0] - m * ax * cg[2] - D * pa[2], rel=1e-9)
    assert sum(P[c][1] * F[c][2] for c in CORNERS) == pytest.approx(-m * ay * cg[2], rel=1e-9)
    # The front axle takes its roll-stiffness share of the transfer (ay > 0: onto the right wheel).
    tf = P["fl"][1] - P["fr"][1]
    front = (F["fr"][2] - F["fl"][2]) / 2 * tf
    assert front == pytest.approx(t.front_roll_share * m * ay * cg[2], rel=1e-9)
    # No yaw moment about the CG from the lateral forces.
    yaw = sum((P[c][0] - cg[0]) * F[c][1] - (P[c][1] - cg[1]) * F[c][0] for c in CORNERS)
    assert abs(yaw) < 1e-6
    # Braking split by the brakes' balance.
    assert (F["fl"][0] + F["fr"][0]) / (m * ax + D) == pytest.approx(t.brake_share, rel=1e-12)


def test_static_loads_are_the_lever_rule(qs):
    t = qs.transfer
    cl = t.solve(0.0, 0.0)
    x_f, x_r = t.points["fl"][0], t.points["rl"][0]
    front = t.mass.mass * G * (t.mass.cg[0] - x_r) / (x_f - x_r) / 2
    assert cl.tires["fl"].force[2] == pytest.approx(front, rel=1e-9)
    assert cl.tires["fr"].force[2] == pytest.approx(front, rel=1e-9)
    assert not cl.limited


def test_tires_cap_a_case_beyond_their_grip(qs):
    cl = qs.transfer.solve(0.0, 2.0, speed_mps=10.0)
    assert cl.limited and not cl.wheel_lift
    for c in CORNERS:
        t = cl.tires[c]
        use = math.hypot(t.force[0] / (t.mu_x * t.force[2]), t.force[1] / (t.mu_y * t.force[2]))
        assert use <= 1.0 + 1e-9
        if t.limited:
            assert use == pytest.approx(1.0, rel=1e-9) and t.utilisation > 1.0
    # Beyond the rollover limit of the transfer the inner wheels lift and carry nothing (flagged).
    lifted = qs.transfer.solve(0.0, 3.0)
    assert lifted.wheel_lift and lifted.limited
    assert np.all(lifted.tires["fl"].force == 0.0)


def test_roll_stiffness_matches_the_kc_rig(vehicle):
    """The linearised installation ratio against the lead's virtual K&C rig (posed plant), and the
    roll stiffness split. The rig's roll stiffness is a little higher: its springs' preload adds the
    rocker's geometric stiffness, which the linear calculation leaves out; the split hardly moves."""
    from fst_drake.kc.compliance_tests import ComplianceProgramme
    from fst_drake.kc.run import run_rig

    kc = run_rig(vehicle, compliance=ComplianceProgramme(tests=())).summary
    rs = roll_stiffness(vehicle, include_tires=False)
    assert rs.corners["fl"].installation_ratio == pytest.approx(kc["motion_ratio_front"], rel=1e-4)
    assert rs.corners["rl"].installation_ratio == pytest.approx(kc["motion_ratio_rear"], rel=1e-4)
    front = rs.front.total_Nm_per_rad * math.pi / 180
    rear = rs.rear.total_Nm_per_rad * math.pi / 180
    assert front == pytest.approx(kc["roll_stiffness_front_Nm_per_deg"], rel=0.07)
    assert rear == pytest.approx(kc["roll_stiffness_rear_Nm_per_deg"], rel=0.07)
    kc_share = kc["roll_stiffness_front_Nm_per_deg"] / (
        kc["roll_stiffness_front_Nm_per_deg"] + kc["roll_stiffness_rear_Nm_per_deg"]
    )
    assert rs.front_share == pytest.approx(kc_share, abs=0.01)
    # The tires in series soften both axles and keep the split within a couple of points.
    assert abs(roll_stiffness(vehicle).front_share - rs.front_share) < 0.02


@pytest.mark.parametrize(
    "name", ["bump", "braking_cornering", pytest.param("traction_cornering", marks=pytest.mark.slow)]
)
def test_every_corner_is_in_equilibrium(qs, name):
    """Link forces + tire + the unsprung body's weight and inertia (+ driveshaft, + gyroscopic) = 0."""
    case = load_cases(CAR / "load_cases.yaml")[name]
    r = qs.solve(name, case)
    for c in CORNERS:
        cl = r.corners[c]
        u = cl.lines.directions
        T = cl.tensions
        F = sum(-T[i] * u[i] for i in range(6)) + cl.wrench[:3]
        M = sum(np.cross(cl.lines.outboard[i] - cl.lines.reference, -T[i] * u[i]) for i in range(6)) + cl.wrench[3:]
        np.testing.assert_allclose(F, 0.0, atol=1e-8)
        np.testing.assert_allclose(M, 0.0, atol=1e-8)
        # The external force is the tire's plus the unsprung body's weight and inertia.
        m_u = qs.unsprung_mass(c)
        a = np.array([r.contacts.ax_mps2, r.contacts.ay_mps2, 0.0])
        g = np.array([0.0, 0.0, -G * case.az_g])
        if r.turn is not None:
            # A steady turn: the wheel centre's centripetal acceleration about the CG, gravity in the
            # rolled chassis' axes.
            RT = r.turn.R_road.T
            w = RT @ np.array([0.0, 0.0, r.turn.yaw_rate_radps])
            a = RT @ a + np.cross(w, np.cross(w, r.turn.tires[c].wheel_centre - qs.transfer.mass.cg))
            g = RT @ g
        expected = r.contacts.tires[c].force + m_u * (g - a)
        np.testing.assert_allclose(cl.wrench[:3], expected, atol=1e-9)


def test_inboard_motors_react_the_driveshaft_torque(vehicle):
    """With the driveshaft torque reacted by the chassis (inboard motors), the moment the tractive
    force makes about the spin axis is not the upright's: the rear links see the force as if at the
    hub (about that axis). Reacted by the upright (the plant's hub-motor behaviour) they see it all."""
    case = LoadCaseDef(ax_g=0.8, speed_mps=0.0)
    chassis = QuasiStaticCar(vehicle, drive_reaction="chassis")
    upright = QuasiStaticCar(vehicle, drive_reaction="upright")
    rc, ru = chassis.solve("t", case), upright.solve("t", case)
    t = rc.contacts.tires["rl"]
    frame = chassis.transfer.frames["rl"]
    assert t.force[0] > 500.0 and t.drive_torque_Nm == pytest.approx(t.force[0] * frame.loaded_radius, rel=1e-3)
    spin = chassis.geometry["rl"].R_wheel[:, 1]
    # The tire's moment about the spin axis, through the centre, is cancelled by the driveshaft.
    assert float(spin @ rc.corners["rl"].wrench[3:]) == pytest.approx(
        0.0, abs=1e-2
    )  # toe: Fx is along x, not the wheel heading
    assert float(spin @ ru.corners["rl"].wrench[3:]) == pytest.approx(-t.drive_torque_Nm, rel=1e-3)
    assert np.max(np.abs(rc.corners["rl"].tensions - ru.corners["rl"].tensions)) > 200.0
    # The unpowered front is the same either way.
    np.testing.assert_allclose(rc.corners["fl"].tensions, ru.corners["fl"].tensions, atol=1e-9)


def test_loadcase_command(tmp_path, capsys):
    out = tmp_path / "qs"
    # The command's files and rows for every shipped case, by the classic method (the steady turn's
    # own solves are tested above, case by case: a whole file of them takes minutes here).
    cases = ["loadcase", "--cases", str(CAR / "load_cases.yaml"), "--method", "design", "--out", str(out)]
    assert main(cases) == 0
    text = capsys.readouterr().out
    assert "bump" in text and "front roll stiffness share" in text
    for f in (
        "contact_forces.csv",
        "link_loads.csv",
        "deformation.csv",
        "wheel_deflection.csv",
        "case_bump.csv",
        "assumptions.txt",
        "plots/link_loads.png",
    ):
        assert (out / f).is_file(), f
    rows = (out / "link_loads.csv").read_text().splitlines()
    assert len(rows) == 1 + 24 * len(load_cases(CAR / "load_cases.yaml"))
    # One case from the command line; an existing folder is never overwritten; bad input is exit 2.
    assert main(["loadcase", "--ax", "-1.5", "--speed", "20", "--name", "stop", "--out", str(tmp_path / "one")]) == 0
    assert (tmp_path / "one" / "case_stop.csv").is_file()
    assert main(["loadcase", "--ax", "-1.5", "--out", str(tmp_path / "one")]) == 2
    assert main(["loadcase", "--az", "0", "--out", str(tmp_path / "two")]) == 2


@pytest.mark.slow
def test_a_case_gives_the_same_loads_alone_or_after_another_and_mirrored_cases_mirror(vehicle):
    """Issue 13 item 1: no state survives from one steady-turn case to the next (the shipped
    file solves cornering_left before cornering_right), and a symmetric car's left and right
    corners at +-ay carry each other's loads."""
    left = LoadCaseDef(ay_g=1.5, speed_mps=15.0)
    right = LoadCaseDef(ay_g=-1.5, speed_mps=15.0)
    alone = QuasiStaticCar(vehicle).solve("cornering_right", right)
    both = QuasiStaticCar(vehicle)
    after_l = both.solve("cornering_left", left)
    after_r = both.solve("cornering_right", right)
    for c in CORNERS:
        np.testing.assert_allclose(after_r.corners[c].tensions, alone.corners[c].tensions, atol=1.0)
    mirror = {"fl": "fr", "fr": "fl", "rl": "rr", "rr": "rl"}
    for c in CORNERS:
        np.testing.assert_allclose(after_l.corners[c].tensions, alone.corners[mirror[c]].tensions, atol=1.0)
    assert after_l.turn.steering_wheel_rad == pytest.approx(-alone.turn.steering_wheel_rad, abs=1e-4)
