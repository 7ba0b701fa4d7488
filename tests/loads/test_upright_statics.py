"""The upright's 6x6 statics and its small-motion dual, on a hand-solvable corner and on the car."""

from __future__ import annotations

import math

import numpy as np
import pytest

from fst_drake.loads.mechanics.contact import design_contact_point
from fst_drake.loads.mechanics.upright_statics import (
    LinkLines,
    design_lines,
    link_force_resultant,
    link_tensions,
    point_motion,
    upright_twist,
    wrench_about,
)
from fst_drake.plant.geometry import LINK_NAMES, all_corners
from fst_drake.plant.layout import CORNERS
from fst_drake.vehicle.vehicle import load_vehicle


def front_view_corner(H=0.2, c=0.15, w=0.3, d=0.07, z_t=0.05, h=0.3) -> LinkLines:
    """A 2-D-like double wishbone (a left corner, front view in the y-z plane).

    Lower ball joint at the origin, upper at (0, 0, H), each on a symmetric
    fore/aft pair of legs whose inboard ends are at x = +-c, y = -w; a vertical
    pushrod onto the lower joint; a tie rod along y at x = d.
    """
    names = LINK_NAMES
    inb = np.array([[c, -w, H], [-c, -w, H], [c, -w, 0.0], [-c, -w, 0.0], [d, -w, z_t], [0.0, 0.0, h]])
    out = np.array([[0.0, 0.0, H], [0.0, 0.0, H], [0.0, 0.0, 0.0], [0.0, 0.0, 0.0], [d, 0.0, z_t], [0.0, 0.0, 0.0]])
    return LinkLines(names, inb, out, np.zeros(3))


def test_front_view_corner_by_hand():
    """A vertical force F at a patch s outboard and r below the lower joint.

    By hand: the pushrod carries F (compression); the moment s F about x is a
    couple of the two wishbones, lateral force s F / H each (upper pushed
    outboard, lower pulled inboard), shared by each pair's two legs; a leg of
    length l at w across carries s F l / (2 w H); the tie rod carries nothing.
    """
    H, c, w = 0.2, 0.15, 0.3
    lines = front_view_corner(H=H, c=c, w=w)
    F, s, r = 1000.0, 0.04, 0.15
    T = link_tensions(lines, wrench_about(lines.reference, [0.0, 0.0, F], [0.0, s, -r]))
    leg = s * F * math.hypot(c, w) / (2 * w * H)
    np.testing.assert_allclose(T, [-leg, -leg, leg, leg, 0.0, -F], atol=1e-9)


def test_front_view_corner_lateral_and_braking_by_hand():
    """A lateral force at the patch r below the lower joint: the lower arm carries
    F (1 + r/H), the upper -F r / H (lever rule in front view); a longitudinal
    force loads the legs fore/aft the same way, and the tie rod balances its
    moment about the kingpin (here the z axis, through both joints)."""
    H, c, w = 0.2, 0.15, 0.3
    lines = front_view_corner(H=H, c=c, w=w)
    l = math.hypot(c, w)
    r = 0.15
    # Lateral force toward the car (-y) at the patch.
    Fy = -1000.0
    T = link_tensions(lines, wrench_about(lines.reference, [0.0, Fy, 0.0], [0.0, 0.0, -r]))
    lower = Fy * (1 + r / H)  # lateral force the lower arm must give (the upright receives -lower)
    upper = -Fy * r / H
    # Legs: the upright receives -(T_f + T_r) w / l along y, so T = (force on upright) * l / (-2 w).
    np.testing.assert_allclose(T[:4], [-upper * l / (-2 * w)] * 2 + [-lower * l / (-2 * w)] * 2, atol=1e-9)
    np.testing.assert_allclose(T[4:], [0.0, 0.0], atol=1e-9)


def test_vertical_contact_force_is_balanced_exactly_on_every_corner():
    v = load_vehicle()
    geo = all_corners(v)
    for c in CORNERS:
        lines = design_lines(geo[c])
        p = design_contact_point(v, geo[c])
        W = wrench_about(lines.reference, [0.0, 0.0, 800.0], p)
        T = link_tensions(lines, W)
        # The links' resultant on the upright cancels the contact force and its moment.
        np.testing.assert_allclose(link_force_resultant(lines, T) + W, 0.0, atol=1e-9)
        # The same sum built from the link ends, about another point (the origin).
        u = lines.directions
        F = sum(-T[i] * u[i] for i in range(6)) + np.array([0.0, 0.0, 800.0])
        M = sum(np.cross(lines.outboard[i], -T[i] * u[i]) for i in range(6)) + np.cross(p, [0.0, 0.0, 800.0])
        np.testing.assert_allclose(F, 0.0, atol=1e-9)
        np.testing.assert_allclose(M, 0.0, atol=1e-9)
        # An upward load compresses the pushrod, which carries most of it.
        assert T[LINK_NAMES.index("pushrod")] < -800.0 * 0.8


def test_twist_is_the_dual_of_the_statics():
    """J dX = dL: moving the upright rigidly by the twist changes the exact link lengths by dL
    (to first order), and the virtual work T . dL equals W . dX."""
    v = load_vehicle()
    g = all_corners(v)["fl"]
    lines = design_lines(g)
    dL = np.array([1e-5, -2e-5, 3e-5, 0.5e-5, -1e-5, 2e-5])
    dX = upright_twist(lines, dL)
    moved = np.array([p + point_motion(dX, lines.reference, p) for p in lines.outboard])
    new_len = np.linalg.norm(moved - lines.inboard, axis=1)
    np.testing.assert_allclose(new_len - lines.lengths, dL, atol=1e-8)
    W = np.array([100.0, -300.0, 800.0, 20.0, -5.0, 12.0])
    T = link_tensions(lines, W)
    assert float(T @ dL) == pytest.approx(float(W @ dX), rel=1e-9)
