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
        # Every body a link ends on, once (chassis, rack, rockers, uprights), and
        # each link's two ends as indices into that list: the plant is asked for
        # each body's pose and velocity once per sample, the rest is array work.
        self._bodies = []
        for link in self.links:
            for b in (link.body_in, link.body_out):
                if all(b.index() != o.index() for o in self._bodies):
                    self._bodies.append(b)
        where = {int(b.index()): i for i, b in enumerate(self._bodies)}
        self._i_in = np.array([where[int(l.body_in.index())] for l in self.links])
        self._i_out = np.array([where[int(l.body_out.index())] for l in self.links])
        self._p_in = np.array([np.asarray(l.p_in, float) for l in self.links])
        self._p_out = np.array([np.asarray(l.p_out, float) for l in self.links])
        self._k = np.array([l.k for l in self.links], float)
        self._c = np.array([l.c for l in self.links], float)
        self._length = np.array([l.length for l in self.links], float)

    # -- geometry at a state ---------------------------------------------------
    def _set(self, q: np.ndarray, v: np.ndarray) -> None:
        self.plant.SetPositions(self.context, q)
        self.plant.SetVelocities(self.context, v)

    def body_motion(self, q: np.ndarray, v: np.ndarray | None = None):
        """World poses (and velocities) of the links' end bodies at each row of ``q`` (and ``v``).

        Returns ``R`` (n, nb, 3, 3), ``p`` (n, nb, 3) and, with ``v``, the angular
        ``w`` and origin velocity ``vo`` (n, nb, 3), in the order of ``self._bodies``.
        The plant's own kinematics, one evaluation per row.
        """
        plant, ctx, bodies = self.plant, self.context, self._bodies
        q = np.atleast_2d(q)
        n, nb = len(q), len(bodies)
        X = np.empty((n, nb, 3, 4))
        V = np.empty((n, nb, 6)) if v is not None else None
        for i in range(n):
            plant.SetPositions(ctx, q[i])
            if v is not None:
                plant.SetVelocities(ctx, v[i])
            for j, b in enumerate(bodies):
                X[i, j] = plant.EvalBodyPoseInWorld(ctx, b).GetAsMatrix34()
                if V is not None:
                    V[i, j] = plant.EvalBodySpatialVelocityInWorld(ctx, b).get_coeffs()
        if V is None:
            return X[..., :3], X[..., 3]
        return X[..., :3], X[..., 3], V[..., :3], V[..., 3:]

    def _ends(self, R, p, w=None, vo=None):
        """Both ends of every link in world at every row: positions (n, n_links, 3),
        and with ``w``, ``vo`` their velocities."""
        r_in = np.einsum("nlij,lj->nli", R[:, self._i_in], self._p_in)
        r_out = np.einsum("nlij,lj->nli", R[:, self._i_out], self._p_out)
        p_in = p[:, self._i_in] + r_in
        p_out = p[:, self._i_out] + r_out
        if w is None:
            return p_in, p_out
        v_in = vo[:, self._i_in] + np.cross(w[:, self._i_in], r_in)
        v_out = vo[:, self._i_out] + np.cross(w[:, self._i_out], r_out)
        return p_in, p_out, v_in, v_out

    def directions(self, q: np.ndarray) -> np.ndarray:
        """Unit vectors (inboard -> outboard) of every link at positions q, (n_links, 3)."""
        return self.directions_many(np.asarray(q)[None])[0]

    def directions_many(self, q: np.ndarray) -> np.ndarray:
        """Link unit vectors at every row of ``q``: (n, n_links, 3)."""
        p_in, p_out = self._ends(*self.body_motion(q))
        d = p_out - p_in
        return d / np.linalg.norm(d, axis=-1, keepdims=True)

    # -- method 1 ---------------------------------------------------------------
    def from_constraints(self, q_prev: np.ndarray, v_next: np.ndarray) -> np.ndarray:
        """Tensions (N) from the compliant-constraint law; NaN for rigid links."""
        return self.from_constraints_many(np.asarray(q_prev)[None], np.asarray(v_next)[None])[0]

    def from_constraints_many(self, q_prev: np.ndarray, v_next: np.ndarray) -> np.ndarray:
        """:meth:`from_constraints` for every row of ``q_prev`` (n, nq) and ``v_next`` (n, nv): (n, n_links)."""
        q_prev = np.atleast_2d(q_prev)
        v_next = np.atleast_2d(v_next)
        if len(q_prev) == 0:
            return np.empty((0, len(self.links)))
        p_in, p_out, v_in, v_out = self._ends(*self.body_motion(q_prev, v_next))
        d = p_out - p_in
        dist = np.linalg.norm(d, axis=-1)
        u = d / dist[..., None]
        gdot = np.einsum("nli,nli->nl", u, v_out - v_in)
        dt = self.car.time_step
        with np.errstate(invalid="ignore"):  # inf * 0 on rigid links: NaN, as documented
            out = self._k * (dist - self._length + dt * gdot) + self._c * gdot
        out[:, ~np.isfinite(self._k)] = np.nan
        return out

    # -- method 2 ---------------------------------------------------------------
    def from_upright_balance(
        self,
        x_prev: np.ndarray,
        x_next: np.ndarray,
        tire_wrenches: dict[str, tuple[np.ndarray, np.ndarray, np.ndarray]],
        upright_moments: dict[str, np.ndarray] | None = None,
    ) -> np.ndarray:
        """Tensions (N) from the upright's discrete equations of motion.

        ``tire_wrenches[corner] = (p_W, F_W, M_W)``: the point where the tire
        force acts (world), the force and the moment about that point, as applied
        during the step from ``x_prev``. ``upright_moments[corner]``: any other
        moment applied to the upright (world axes), such as the driveshafts'
        reaction (:func:`fst_drake.forces.drive_reaction.reaction_moments`).
        """

        def one(a):  # a row of one sample
            return np.asarray(a, float)[None]

        w = {c: tuple(one(a) for a in wc) for c, wc in tire_wrenches.items()}
        m = {c: one(v) for c, v in (upright_moments or {}).items()}
        return self.from_upright_balance_many(one(x_prev), one(x_next), w, m)[0]

    def from_upright_balance_many(
        self,
        x_prev: np.ndarray,
        x_next: np.ndarray,
        tire_wrenches: dict[str, tuple[np.ndarray, np.ndarray, np.ndarray]],
        upright_moments: dict[str, np.ndarray] | None = None,
    ) -> np.ndarray:
        """:meth:`from_upright_balance` for every row of ``x_prev``, ``x_next`` (n, nq + nv): (n, n_links).

        Here ``tire_wrenches[corner] = (p_W, F_W, M_W)`` and ``upright_moments[corner]``
        are (n, 3) arrays. The plant's dynamics terms are evaluated once per row; the
        six-by-six systems of all rows and corners are built and solved as arrays.
        """
        plant, ctx = self.plant, self.context
        x_prev = np.atleast_2d(x_prev)
        x_next = np.atleast_2d(x_next)
        n, nq = len(x_prev), self.nq
        out = np.empty((n, len(self.links)))
        if n == 0:
            return out
        dt = self.car.time_step
        starts = [self.car.corners[c].upright.floating_velocities_start_in_v() for c in CORNERS]
        lhs = np.empty((n, len(CORNERS), 6))
        for i in range(n):
            self._set(x_prev[i, :nq], x_prev[i, nq:])
            M = plant.CalcMassMatrix(ctx)
            full = (
                M @ ((x_next[i, nq:] - x_prev[i, nq:]) / dt)
                + plant.CalcBiasTerm(ctx)
                - plant.CalcGravityGeneralizedForces(ctx)
            )
            for j, s in enumerate(starts):
                lhs[i, j] = full[s : s + 6]
        R, p = self.body_motion(x_prev[:, :nq])
        p_in, p_out = self._ends(R, p)
        d = p_out - p_in
        dirs = d / np.linalg.norm(d, axis=-1, keepdims=True)
        where = {int(b.index()): k for k, b in enumerate(self._bodies)}
        for j, c in enumerate(CORNERS):
            ci = self.car.corners[c]
            li = [self.links.index(ci.links[name]) for name in LINK_NAMES]
            p_U = p[:, where[int(ci.upright.index())]]
            # Tension pulls the upright's end toward the inboard end: -u. Columns are links.
            F = -dirs[:, li]  # (n, 6 links, 3)
            A = np.empty((n, 6, 6))
            A[:, :3, :] = np.cross(p_out[:, li] - p_U[:, None], F).transpose(0, 2, 1)
            A[:, 3:, :] = F.transpose(0, 2, 1)
            rhs = lhs[:, j].copy()
            if c in tire_wrenches:
                p_W, F_W, M_W = (np.asarray(a, float) for a in tire_wrenches[c])
                rhs[:, :3] -= M_W + np.cross(p_W - p_U, F_W)
                rhs[:, 3:] -= F_W
            if upright_moments and c in upright_moments:
                rhs[:, :3] -= np.asarray(upright_moments[c], float)
            out[:, li] = np.linalg.solve(A, rhs[..., None])[..., 0]
        return out
