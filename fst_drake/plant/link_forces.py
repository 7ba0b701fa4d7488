"""The axial force in every link, as the solver applied it.

Two independent ways, which the tests hold against each other:

1. **From the compliant constraint** (:meth:`LinkForces.from_constraints`). SAP
   treats a compliant distance constraint as an implicit spring-damper evaluated
   with the previous positions q_n and the new velocities v_{n+1}:

       T = k (g(q_n) + dt * gdot) + c * gdot,  gdot = u . (v_Q - v_P) at (q_n, v_{n+1})

   with g the stretch and T positive in tension (``shared/notes/drake-facts.md``).
   This does not apply to rigid links (SAP's near-rigid regularisation).

2. **From the upright's equations of motion** (:meth:`LinkForces.from_upright_balance`).
   The six rows of the plant's discrete equations for the upright's floating
   joint (which moves the upright and its wheel) are

       [M(q_n) (v_{n+1} - v_n) / dt + C(q_n, v_n) - tau_g(q_n)]_U = sum_i T_i J_i^T u_i + [J_c^T F_tire]_U

   six equations in the six link tensions. It holds for rigid and compliant
   links alike, and needs the tire wrench applied during the step.
"""

from __future__ import annotations

import numpy as np

from fst_drake.plant.geometry import LINK_NAMES
from fst_drake.plant.layout import CORNERS


class LinkForces:
    """Link tensions of a built :class:`~fst_drake.plant.builder.CarModel`."""

    def __init__(self, car):
        self.car = car
        self.plant = car.plant
        self.context = self.plant.CreateDefaultContext()
        self.nq = self.plant.num_positions()
        self.links = car.links()  # corner-major, LINK_NAMES order
        self.names = [l.channel for l in self.links]
        self._world = self.plant.world_frame()

    # -- geometry at a state ---------------------------------------------------
    def _set(self, q: np.ndarray, v: np.ndarray) -> None:
        self.plant.SetPositions(self.context, q)
        self.plant.SetVelocities(self.context, v)

    def _ends(self, link):
        """World positions and velocities of a link's two ends at the set state."""
        X_in = self.plant.EvalBodyPoseInWorld(self.context, link.body_in)
        X_out = self.plant.EvalBodyPoseInWorld(self.context, link.body_out)
        V_in = self.plant.EvalBodySpatialVelocityInWorld(self.context, link.body_in)
        V_out = self.plant.EvalBodySpatialVelocityInWorld(self.context, link.body_out)
        r_in = X_in.rotation().multiply(link.p_in)
        r_out = X_out.rotation().multiply(link.p_out)
        p_in = X_in.translation() + r_in
        p_out = X_out.translation() + r_out
        v_in = V_in.translational() + np.cross(V_in.rotational(), r_in)
        v_out = V_out.translational() + np.cross(V_out.rotational(), r_out)
        return p_in, p_out, v_in, v_out

    def directions(self, q: np.ndarray) -> np.ndarray:
        """Unit vectors (inboard -> outboard) of every link at positions q, (n_links, 3)."""
        self.plant.SetPositions(self.context, q)
        out = np.empty((len(self.links), 3))
        for i, link in enumerate(self.links):
            X_in = self.plant.EvalBodyPoseInWorld(self.context, link.body_in)
            X_out = self.plant.EvalBodyPoseInWorld(self.context, link.body_out)
            d = X_out.multiply(link.p_out) - X_in.multiply(link.p_in)
            out[i] = d / np.linalg.norm(d)
        return out

    # -- method 1 ---------------------------------------------------------------
    def from_constraints(self, q_prev: np.ndarray, v_next: np.ndarray) -> np.ndarray:
        """Tensions (N) from the compliant-constraint law; NaN for rigid links."""
        self._set(q_prev, v_next)
        dt = self.car.time_step
        out = np.empty(len(self.links))
        for i, link in enumerate(self.links):
            if not np.isfinite(link.k):
                out[i] = np.nan
                continue
            p_in, p_out, v_in, v_out = self._ends(link)
            d = p_out - p_in
            dist = np.linalg.norm(d)
            u = d / dist
            gdot = float(np.dot(u, v_out - v_in))
            out[i] = link.k * (dist - link.length + dt * gdot) + link.c * gdot
        return out

    # -- method 2 ---------------------------------------------------------------
    def from_upright_balance(self, x_prev: np.ndarray, x_next: np.ndarray,
                             tire_wrenches: dict[str, tuple[np.ndarray, np.ndarray, np.ndarray]],
                             upright_moments: dict[str, np.ndarray] | None = None) -> np.ndarray:
        """Tensions (N) from the upright's discrete equations of motion.

        ``tire_wrenches[corner] = (p_W, F_W, M_W)``: the point where the tire
        force acts (world), the force and the moment about that point, as applied
        during the step from ``x_prev``. ``upright_moments[corner]``: any other
        moment applied to the upright (world axes), such as the driveshafts'
        reaction (:func:`fst_drake.forces.drive_reaction.reaction_moments`).
        """
        plant, ctx = self.plant, self.context
        q_n, v_n = x_prev[: self.nq], x_prev[self.nq:]
        v_n1 = x_next[self.nq:]
        self._set(q_n, v_n)
        dt = self.car.time_step
        M = plant.CalcMassMatrix(ctx)
        Cv = plant.CalcBiasTerm(ctx)
        tau_g = plant.CalcGravityGeneralizedForces(ctx)
        lhs_all = M @ (v_n1 - v_n) / dt + Cv - tau_g
        dirs = self.directions(q_n)
        self._set(q_n, v_n)
        out = np.empty(len(self.links))
        for c in CORNERS:
            ci = self.car.corners[c]
            start = ci.upright.floating_velocities_start_in_v()
            rows = slice(start, start + 6)
            X_U = plant.EvalBodyPoseInWorld(ctx, ci.upright)
            p_U = X_U.translation()
            A = np.empty((6, 6))
            idx = []
            for j, name in enumerate(LINK_NAMES):
                li = self.links.index(ci.links[name])
                idx.append(li)
                link = ci.links[name]
                p_out = X_U.multiply(link.p_out)
                # Tension pulls the upright's end toward the inboard end: -u.
                F = -dirs[li]
                A[:3, j] = np.cross(p_out - p_U, F)
                A[3:, j] = F
            rhs = lhs_all[rows].copy()
            if c in tire_wrenches:
                p_W, F_W, M_W = tire_wrenches[c]
                rhs[:3] -= M_W + np.cross(np.asarray(p_W) - p_U, F_W)
                rhs[3:] -= F_W
            if upright_moments and c in upright_moments:
                rhs[:3] -= upright_moments[c]
            T = np.linalg.solve(A, rhs)
            for j, li in enumerate(idx):
                out[li] = T[j]
        return out
