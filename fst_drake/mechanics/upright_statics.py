"""The upright on its six link lines: static equilibrium and small motions.

A corner's upright (with its wheel) is held by six two-force links. Each link
acts along its own line, through its outboard point ``p_i`` with unit direction
``u_i`` (inboard -> outboard). Collect the lines' Pluecker coordinates, taken
about a reference point ``o``, as the rows of

    J = [[u_1, (p_1 - o) x u_1], ..., [u_6, (p_6 - o) x u_6]]    (6 x 6)

Two facts about J, dual to each other by virtual work, do all the work here:

- **Statics.** A tension ``T_i`` (positive pulling the upright toward the inboard
  end) puts ``-T_i u_i`` on the upright. The upright is in equilibrium under an
  external wrench ``W = [F; M_o]`` (force and moment about ``o``) when

      J^T T = W.

- **Kinematics.** A small motion of the upright (the twist ``dX = [v_o; w]``:
  velocity of the point at ``o`` and rotation) stretches link ``i`` by
  ``u_i . (v_o + w x (p_i - o))``, i.e.

      J dX = dL.

Both are plain numpy on points and directions, so they apply to any geometry
(the car at design, the car at a measured pose, a hand-made test corner).
"""

from __future__ import annotations

import dataclasses as dc

import numpy as np

from fst_drake.plant.geometry import LINK_NAMES, CornerGeometry


@dc.dataclass(frozen=True)
class LinkLines:
    """Six link lines of one corner, in one set of axes (chassis axes as a rule).

    ``inboard[i]`` and ``outboard[i]`` are the two ends of link ``names[i]``;
    ``reference`` is the point moments and twists are taken about (the wheel
    centre, which keeps J well conditioned).
    """

    names: tuple[str, ...]
    inboard: np.ndarray  # (6, 3), m
    outboard: np.ndarray  # (6, 3), m
    reference: np.ndarray  # (3,), m

    def __post_init__(self) -> None:
        if self.inboard.shape != (6, 3) or self.outboard.shape != (6, 3):
            raise ValueError(f"expected six links with 3-D ends, got {self.inboard.shape} and {self.outboard.shape}")

    @property
    def directions(self) -> np.ndarray:
        """Unit vectors inboard -> outboard, (6, 3)."""
        d = self.outboard - self.inboard
        return d / np.linalg.norm(d, axis=1, keepdims=True)

    @property
    def lengths(self) -> np.ndarray:
        return np.linalg.norm(self.outboard - self.inboard, axis=1)

    def pluecker(self) -> np.ndarray:
        """J: rows ``[u_i, (p_i - o) x u_i]``."""
        u = self.directions
        return np.hstack([u, np.cross(self.outboard - self.reference, u)])

    def index(self, name: str) -> int:
        return self.names.index(name)


def design_lines(g: CornerGeometry) -> LinkLines:
    """The corner's link lines at design, in vehicle coordinates, about the wheel centre."""
    inb = np.array([g.link_points(n)[0] for n in LINK_NAMES])
    outb = np.array([g.link_points(n)[1] for n in LINK_NAMES])
    return LinkLines(names=LINK_NAMES, inboard=inb, outboard=outb, reference=np.array(g.wheel_center, float))


def wrench_about(
    reference: np.ndarray, force: np.ndarray, point: np.ndarray, moment: np.ndarray | None = None
) -> np.ndarray:
    """``[F; M_o]`` of a force ``F`` acting at ``point`` (plus a free moment), about ``reference``."""
    F = np.asarray(force, float)
    M = np.cross(np.asarray(point, float) - reference, F)
    if moment is not None:
        M = M + np.asarray(moment, float)
    return np.concatenate([F, M])


def link_tensions(lines: LinkLines, wrench: np.ndarray) -> np.ndarray:
    """Tensions (N, positive pulling) that hold the upright against the external ``wrench``
    ``[F; M_o]`` (about ``lines.reference``): the solution of ``J^T T = W``."""
    return np.linalg.solve(lines.pluecker().T, np.asarray(wrench, float))


def link_force_resultant(lines: LinkLines, tensions: np.ndarray) -> np.ndarray:
    """The wrench ``[F; M_o]`` the links put on the upright: ``-J^T T``.

    Equilibrium means it cancels the external wrench exactly; the tests check that.
    """
    return -lines.pluecker().T @ np.asarray(tensions, float)


def upright_twist(lines: LinkLines, stretches: np.ndarray) -> np.ndarray:
    """Small motion ``[v_o; w]`` of the upright when the links stretch by ``stretches`` (m)
    with their inboard ends held: the solution of ``J dX = dL``."""
    return np.linalg.solve(lines.pluecker(), np.asarray(stretches, float))


def point_motion(twist: np.ndarray, reference: np.ndarray, point: np.ndarray) -> np.ndarray:
    """Displacement of an upright point under the small ``twist`` about ``reference``."""
    return twist[:3] + np.cross(twist[3:], np.asarray(point, float) - reference)


def corner_wrench(
    lines: LinkLines,
    force: np.ndarray,
    point: np.ndarray,
    moment: np.ndarray | None,
    unsprung_mass: float,
    gravity: np.ndarray,
    acceleration: np.ndarray,
    spin_axis: np.ndarray | None = None,
    drive_torque: float = 0.0,
    angular_momentum_rate: np.ndarray | None = None,
) -> np.ndarray:
    """The wrench ``[F; M]`` the links must balance on the upright + wheel, about ``lines.reference``.

    ``gravity`` and ``acceleration`` (m/s^2) in the same axes as the lines; the
    unsprung body's load ``m (g - a)`` acts at the reference (the wheel centre).
    ``angular_momentum_rate``: dH/dt of the free body about its centre (the
    spinning wheel carried round a corner: ``Omega x I_spin omega_spin``), which
    the external moments must supply, so it is taken off them (d'Alembert).
    """
    W = wrench_about(lines.reference, force, point, moment)
    W[:3] += unsprung_mass * (np.asarray(gravity, float) - np.asarray(acceleration, float))
    if spin_axis is not None and drive_torque != 0.0:
        W[3:] += drive_torque * np.asarray(spin_axis, float)
    if angular_momentum_rate is not None:
        W[3:] -= np.asarray(angular_momentum_rate, float)
    return W
