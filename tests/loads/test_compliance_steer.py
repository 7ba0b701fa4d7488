"""Compliance turns the wheel the way the geometry says: tie/toe rod stretch and a lateral
contact-patch force on the quasi-static corner, against hand reasoning."""

from __future__ import annotations

import math

import numpy as np
import pytest

from fst_drake.mechanics.contact import design_contact_point
from fst_drake.mechanics.deformation import corner_deflection, corner_stiffnesses, rotation_of
from fst_drake.mechanics.upright_statics import design_lines, link_tensions, wrench_about
from fst_drake.plant.geometry import LINK_NAMES, all_corners, wheel_angles
from fst_drake.vehicle.vehicle import load_vehicle

STEER = LINK_NAMES.index("steer")


@pytest.fixture(scope="module")
def vehicle():
    return load_vehicle()


@pytest.fixture(scope="module")
def geo(vehicle):
    return all_corners(vehicle)


def kingpin_arm(g) -> float:
    """Moment arm of the tie/toe rod's line about the kingpin axis (lower -> upper ball joint).

    A rotation theta of the upright about that axis stretches the rod by
    theta * k . ((p - k0) x u); positive arm: a stretch turns the wheel about +k.
    """
    k0 = g.points["lower_outboard"]
    k = g.points["upper_outboard"] - k0
    k = k / np.linalg.norm(k)
    p_in, p_out = g.link_points("steer")
    u = (p_out - p_in) / np.linalg.norm(p_out - p_in)
    return float(k @ np.cross(p_out - k0, u))


def test_wheel_angle_signs_of_a_turn_about_the_vertical(geo):
    """The convention check: a small turn about +z (to the left, seen from above) is toe-out on the
    left wheel and toe-in on the right one (wheel_angles: positive toe = toe-in, both sides)."""
    for c, sign in (("fl", -1.0), ("fr", 1.0)):
        g = geo[c]
        _, t0 = wheel_angles(g.R_wheel, g.left)
        _, t1 = wheel_angles(rotation_of([0.0, 0.0, 1e-3]) @ g.R_wheel, g.left)
        assert t1 - t0 == pytest.approx(sign * 1e-3, rel=1e-3)


@pytest.mark.parametrize("corner", ["fl", "fr", "rl", "rr"])
def test_tie_or_toe_rod_stretch_of_one_millimetre(geo, corner):
    """+1 mm on the tie rod (arm ahead of the axle) pushes the front of the wheel out: toe-out;
    on the rear toe rod (behind the axle) it pushes the back out: toe-in. The size is the
    stretch over the rod's moment arm about the kingpin axis (the ball joints barely move:
    only the pushrod, off that axis, couples a little bump in)."""
    g = geo[corner]
    lines = design_lines(g)
    dL = np.zeros(6)
    dL[STEER] = 1e-3
    d = corner_deflection(g, lines, dL)
    arm_ahead = g.points["steer_outboard"][0] > g.wheel_center[0]
    assert (d.toe_change_rad < 0) == arm_ahead
    # The wheel turns about the kingpin by stretch / arm; on the left side a turn about +z
    # is toe-out (negative toe), on the right side toe-in.
    k = g.points["upper_outboard"] - g.points["lower_outboard"]
    k = k / np.linalg.norm(k)
    theta = 1e-3 / kingpin_arm(g)  # about +k
    hand_toe = -theta * k[2] if g.left else theta * k[2]
    assert d.toe_change_rad == pytest.approx(hand_toe, rel=0.05)
    # Front: about 70 mm of arm, so ~0.8 deg per mm.
    if corner[0] == "f":
        assert abs(math.degrees(d.toe_change_rad)) == pytest.approx(math.degrees(1e-3 / 0.07), rel=0.1)


def test_lateral_force_toes_the_outer_front_wheel_out(vehicle, geo):
    """A cornering force at the outer front wheel's patch (toward the car) on the quasi-static corner.

    Hand reasoning: the force pushes the lower ball joint inboard (lower legs in compression, the
    biggest stretch) and pulls the upper one out, so the top of the wheel leans out (positive
    camber change). The tie rod holds the steering arm, which is ahead of the kingpin, while the
    kingpin moves in: the wheel turns nose-out (toe-out). The mechanical trail puts the tie rod
    in tension too, which adds a little toe-out. Sizes by hand: the ball joints' lateral moves
    from their legs' stretches (legs fore and aft, the joint held vertically by the upright),
    interpolated to the tie rod's height, over the steering arm.
    """
    for c in ("fl", "fr"):
        g = geo[c]
        side = 1.0 if g.left else -1.0
        lines = design_lines(g)
        ks = corner_stiffnesses(vehicle, g)
        F = np.array([0.0, -side * 1000.0, 0.0])  # 1 kN toward the car's centre line
        T = link_tensions(lines, wrench_about(lines.reference, F, design_contact_point(vehicle, g)))
        stretch = np.array([T[i] / ks[n].total for i, n in enumerate(LINK_NAMES)])
        d = corner_deflection(g, lines, stretch)
        assert d.camber_change_rad > 0.0
        assert d.toe_change_rad < 0.0
        assert T[STEER] > 0.0  # the tie rod pulls

        def joint_move(i_front, i_rear):
            # The joint's displacement with both legs' stretches and no vertical motion.
            u = lines.directions
            A = np.array([u[i_front], u[i_rear], [0.0, 0.0, 1.0]])
            return np.linalg.solve(A, [stretch[i_front], stretch[i_rear], 0.0])

        lower = joint_move(2, 3)
        upper = joint_move(0, 1)
        z_l, z_u = g.points["lower_outboard"][2], g.points["upper_outboard"][2]
        f = (g.points["steer_outboard"][2] - z_l) / (z_u - z_l)
        inward = -side * ((1 - f) * lower[1] + f * upper[1])  # kingpin at the arm's height, m inboard
        arm = g.points["steer_outboard"][0] - g.wheel_center[0]
        hand = -(inward + stretch[STEER]) / arm  # toe-out
        assert d.toe_change_rad == pytest.approx(hand, rel=0.1)
        assert d.camber_change_rad == pytest.approx(side * (upper[1] - lower[1]) / (z_u - z_l), rel=0.2)


@pytest.mark.slow
def test_linear_compliance_agrees_with_the_simulated_kc_rig(vehicle, geo):
    """The links' compliance from J dX = dL against the lead's K&C rig, which loads the compliant
    plant at all four pads and lets it settle (steering wheel held, pads re-levelled). The patch is
    held at its height here too, and the rack moves under both tie rods as the column twists."""
    from fst_drake.kc.compliance_tests import ComplianceProgramme
    from fst_drake.kc.run import run_rig
    from fst_drake.mechanics.deformation import steering_twist
    from fst_drake.mechanics.roll_stiffness import ride_motion

    kc = run_rig(
        vehicle,
        compliance=ComplianceProgramme(
            lateral_N=(1000.0, -1000.0),
            braking_N=(1000.0,),
            traction_N=(),
            aligning_Nm=(50.0, -50.0),
            tests=("lateral", "braking", "aligning"),
        ),
    ).summary

    def axle(corners, F, M=None):
        """Steer (positive left), toe and camber of each wheel with every patch loaded."""
        M = np.zeros(3) if M is None else M
        out, T, lines, k = {}, {}, {}, {}
        for c in corners:
            g = geo[c]
            lines[c] = design_lines(g)
            k[c] = np.array([corner_stiffnesses(vehicle, g)[n].total for n in LINK_NAMES])
            T[c] = link_tensions(lines[c], wrench_about(lines[c].reference, F, design_contact_point(vehicle, g), M))
        rack = 0.0
        if corners[0][0] == "f":
            rack = steering_twist(
                vehicle, {c: T[c][STEER] for c in corners}, {c: lines[c].directions[STEER] for c in corners}
            ).rack_m
        for c in corners:
            g = geo[c]
            motion = np.zeros((6, 3))
            motion[STEER, 1] = rack
            d = corner_deflection(
                g,
                lines[c],
                T[c] / k[c],
                motion,
                hold_patch=(design_contact_point(vehicle, g), ride_motion(vehicle, g)[0]),
            )
            steer = -d.toe_change_rad if g.left else d.toe_change_rad
            out[c] = (math.degrees(steer), math.degrees(d.toe_change_rad), math.degrees(d.camber_change_rad))
        return out

    for name, corners in (("front", ("fl", "fr")), ("rear", ("rl", "rr"))):
        lat = axle(corners, np.array([0.0, 1000.0, 0.0]))
        steer = np.mean([lat[c][0] for c in corners])
        camber = np.mean([-lat[corners[0]][2], lat[corners[1]][2]])  # toward the centre line: outer wheel
        assert steer == pytest.approx(kc[f"compliance_steer_{name}_deg_per_kN"], rel=0.10)
        assert camber == pytest.approx(kc[f"compliance_camber_{name}_deg_per_kN"], rel=0.10)
        brk = axle(corners, np.array([-1000.0, 0.0, 0.0]))  # braking: rearward at the patch
        assert np.mean([brk[c][1] for c in corners]) == pytest.approx(
            kc[f"braking_compliance_steer_{name}_deg_per_kN"], rel=0.10
        )
        aln = axle(corners, np.zeros(3), np.array([0.0, 0.0, 1.0]))
        assert np.mean([aln[c][0] for c in corners]) == pytest.approx(
            kc[f"aligning_compliance_steer_{name}_deg_per_Nm"], rel=0.10
        )
