"""The parts of the car that are not plant bodies, placed by the viewer every frame.

Drake's ``MeshcatVisualizer`` draws the plant's bodies (chassis, driver,
uprights, wheels, rockers, rack) from their registered geometry. The two-force
links are distance constraints, and the coilovers and anti-roll bars are force
laws on the rocker angles: none of them is a body, so nothing would draw them.
This module computes where each is from a plant context (the same positions q
the run saved) and places one Meshcat object per part:

- every link as a rod from its inboard to its outboard hardpoint, coloured by
  its axial force when the run's link channels are given;
- each coilover as a damper body on its chassis eye and a shaft with its spring
  on its rocker eye, telescoping as the rocker turns;
- each ARB arm, turned by the rocker angle through the drop link's ratio, and
  its drop link;
- the tire force at each contact patch as an arrow (ISO-W components from the
  run's channels, turned into world axes by :mod:`fst_drake.tires.axes`),
  standing just outboard of the tire so the wheel does not hide it;
- each heave (third) spring as a spring between the two rockers' coilover
  eyes of its axle (a shuttle between the rockers, as most are built);
- the whole car's centre of mass as a marker.

Rods keep their design length: the links are constraints held to within
micrometres, so only their ends' positions matter to the eye.
"""

from __future__ import annotations

import dataclasses as dc
import math
from collections.abc import Mapping

import numpy as np
from pydrake.geometry import Cylinder, Meshcat, MeshcatCone, Rgba, Sphere
from pydrake.math import RigidTransform, RotationMatrix

from fst_drake.plant.builder import CarModel
from fst_drake.plant.geometry import LINK_NAMES, rotate_about
from fst_drake.plant.layout import CORNERS
from fst_drake.tires.axes import contact_frame
from fst_drake.tires.road import FlatRoad
from fst_drake.viewer import colors

ROOT = "/fst/car"

LINK_RADIUS = 0.007
# Tire force arrows: metres of arrow per newton (1 kN draws 0.5 m).
FORCE_SCALE_M_PER_N = 5.0e-4
# The arrow starts beside the contact patch, this far outboard of the wheel
# plane (half the tire's width and a little), so the tire does not hide it.
ARROW_OUTBOARD_M = 0.13
ARROW_RADIUS = 0.012
ARROW_HEAD = (0.08, 0.03)  # cone height, base radius
# A force smaller than this (a wheel off the ground) hides its arrow.
MIN_FORCE_N = 1.0

# Coilover parts (a 200 mm FS damper): body on the chassis eye, shaft and
# spring on the rocker eye, overlapping as the damper closes.
DAMPER_BODY = (0.11, 0.020)  # length, radius
DAMPER_SHAFT = (0.10, 0.007)
SPRING = (0.075, 0.026)


def rod_transform(a: np.ndarray, b: np.ndarray) -> RigidTransform:
    """The pose of a z-axis cylinder centred between ``a`` and ``b`` and pointing from a to b."""
    d = np.asarray(b, float) - np.asarray(a, float)
    n = float(np.linalg.norm(d))
    R = RotationMatrix.MakeFromOneVector(d / n, 2) if n > 1e-12 else RotationMatrix()
    return RigidTransform(R, 0.5 * (np.asarray(a, float) + np.asarray(b, float)))


def pointing_from(a: np.ndarray, b: np.ndarray) -> RigidTransform:
    """A frame at ``a`` whose z axis points at ``b``."""
    d = np.asarray(b, float) - np.asarray(a, float)
    n = float(np.linalg.norm(d))
    R = RotationMatrix.MakeFromOneVector(d / n, 2) if n > 1e-12 else RotationMatrix()
    return RigidTransform(R, np.asarray(a, float))


@dc.dataclass
class TireArrow:
    """Where one tire force arrow goes in a frame."""

    X_WA: RigidTransform  # at the contact point, z along the force
    shaft_length: float  # m, the arrow minus its head
    visible: bool


class CarOverlay:
    """Meshcat objects for the car's links, coilovers, ARBs, tire forces and CG."""

    def __init__(self, car: CarModel, meshcat: Meshcat, prefix: str = ROOT):
        self.car = car
        self.meshcat = meshcat
        self.prefix = prefix
        self.plant = car.plant
        self.road = FlatRoad()
        self.arb_enabled = {c: car.arb_rates["front" if c[0] == "f" else "rear"] > 0.0 for c in CORNERS}

    # --- paths --------------------------------------------------------------------
    def link_path(self, corner: str, link: str) -> str:
        return f"{self.prefix}/links/{corner}/{link}"

    def arrow_path(self, corner: str) -> str:
        return f"{self.prefix}/tire_forces/{corner}"

    @property
    def cg_path(self) -> str:
        return f"{self.prefix}/cg"

    def link_channels(self) -> dict[str, str]:
        """{link force channel (e.g. fl_tie_rod_N): the link's Meshcat path}."""
        return {self.car.corners[c].links[n].channel: self.link_path(c, n) for c in CORNERS for n in LINK_NAMES}

    # --- objects -------------------------------------------------------------------
    def add_objects(self, tire_forces: bool = True, link_rgb: Mapping[str, list[float]] | None = None) -> None:
        """Create every object once (Meshcat animations cannot create objects).

        ``link_rgb`` gives links their first colour by channel (grey otherwise).
        """
        mc, p = self.meshcat, self.prefix
        mc.Delete(p)
        link_rgb = link_rgb or {}
        for c in CORNERS:
            for name in LINK_NAMES:
                info = self.car.corners[c].links[name]
                rgb = link_rgb.get(info.channel)
                rgba = Rgba(*rgb, 1.0) if rgb is not None else colors.LINK
                mc.SetObject(self.link_path(c, name), Cylinder(LINK_RADIUS, info.length), rgba)
            base = f"{p}/coilovers/{c}"
            L, r = DAMPER_BODY
            mc.SetObject(f"{base}/chassis_end/body", Cylinder(r, L), colors.DAMPER_BODY)
            mc.SetTransform(f"{base}/chassis_end/body", RigidTransform([0, 0, L / 2]))
            L, r = DAMPER_SHAFT
            mc.SetObject(f"{base}/rocker_end/shaft", Cylinder(r, L), colors.DAMPER_SHAFT)
            mc.SetTransform(f"{base}/rocker_end/shaft", RigidTransform([0, 0, L / 2]))
            L, r = SPRING
            mc.SetObject(f"{base}/rocker_end/spring", Cylinder(r, L), colors.SPRING)
            mc.SetTransform(f"{base}/rocker_end/spring", RigidTransform([0, 0, 0.012 + L / 2]))
            if self.arb_enabled[c]:
                g = self.car.corners[c].geometry.points
                arm = g["arb_droplink_bar"] - g["arb_bar_pivot"]
                mc.SetObject(f"{p}/arb/{c}/arm/rod", Cylinder(0.007, float(np.linalg.norm(arm))), colors.ARB)
                mc.SetTransform(f"{p}/arb/{c}/arm/rod", rod_transform(np.zeros(3), arm))
                drop = float(np.linalg.norm(g["arb_droplink_bar"] - g["arb_droplink_rocker"]))
                mc.SetObject(f"{p}/arb/{c}/drop_link", Cylinder(0.005, drop), colors.ARB)
            if tire_forces:
                a = self.arrow_path(c)
                mc.SetObject(f"{a}/shaft/rod", Cylinder(ARROW_RADIUS, 1.0), colors.TIRE_FORCE)
                mc.SetTransform(f"{a}/shaft/rod", RigidTransform([0, 0, 0.5]))
                h, rh = ARROW_HEAD
                mc.SetObject(f"{a}/head", MeshcatCone(h, rh, rh), colors.TIRE_FORCE)
        for axle, (cl, cr) in self.heave_axles().items():
            L = self._heave_ends_design_length(cl, cr)
            mc.SetObject(f"{p}/heave/{axle}/spring", Cylinder(SPRING[1], L), colors.SPRING)
        mc.SetObject(self.cg_path, Sphere(0.045), colors.CG_MARKER)

    def heave_axles(self) -> dict[str, tuple[str, str]]:
        """The axles that have a heave spring, with their (left, right) corners."""
        v = self.car.vehicle
        return {
            a: pair for a, pair in (("front", ("fl", "fr")), ("rear", ("rl", "rr"))) if getattr(v, a).has_heave_spring
        }

    def _heave_ends_design_length(self, cl: str, cr: str) -> float:
        gl, gr = self.car.corners[cl].geometry.points, self.car.corners[cr].geometry.points
        return float(np.linalg.norm(gl["coilover_rocker"] - gr["coilover_rocker"]))

    # --- where things are ------------------------------------------------------------
    # Every ``ctx`` below is the plant's own context, its positions set to a state.
    def _pose(self, ctx, body) -> RigidTransform:
        return self.plant.EvalBodyPoseInWorld(ctx, body)

    def link_endpoints(self, ctx) -> dict[tuple[str, str], tuple[np.ndarray, np.ndarray]]:
        """World positions of every link's (inboard, outboard) end."""
        out = {}
        for c in CORNERS:
            for name, info in self.car.corners[c].links.items():
                a = self._pose(ctx, info.body_in).multiply(info.p_in)
                b = self._pose(ctx, info.body_out).multiply(info.p_out)
                out[(c, name)] = (a, b)
        return out

    def placements(self, ctx) -> dict[str, RigidTransform]:
        """The world pose of every rigidly placed overlay object, by Meshcat path."""
        p = self.prefix
        out: dict[str, RigidTransform] = {}
        for (c, name), (a, b) in self.link_endpoints(ctx).items():
            out[self.link_path(c, name)] = rod_transform(a, b)
        X_WC = self._pose(ctx, self.car.chassis)
        for c in CORNERS:
            ci = self.car.corners[c]
            g = ci.geometry.points
            X_WR = self._pose(ctx, ci.rocker)
            pivot = g["rocker_pivot"]
            # Rocker frame: at the pivot, vehicle-aligned at design (builder).
            eye_chassis = X_WC.multiply(g["coilover_chassis"])
            eye_rocker = X_WR.multiply(g["coilover_rocker"] - pivot)
            out[f"{p}/coilovers/{c}/chassis_end"] = pointing_from(eye_chassis, eye_rocker)
            out[f"{p}/coilovers/{c}/rocker_end"] = pointing_from(eye_rocker, eye_chassis)
            if self.arb_enabled[c]:
                # The bar arm turns about the car's y axis by phi = ratio * theta
                # (fst_drake.plant.geometry.rocker_kinematics).
                theta = ci.rocker_joint.get_angle(ctx)
                phi = ci.rocker_kin.arb_ratio * theta
                y = np.array([0.0, 1.0, 0.0])
                R_arm = RotationMatrix(np.column_stack([rotate_about(y, phi, e) for e in np.eye(3)]))
                X_CA = RigidTransform(R_arm, g["arb_bar_pivot"])
                out[f"{p}/arb/{c}/arm"] = X_WC.multiply(X_CA)
                end_bar = X_WC.multiply(X_CA.multiply(g["arb_droplink_bar"] - g["arb_bar_pivot"]))
                end_rocker = X_WR.multiply(g["arb_droplink_rocker"] - pivot)
                out[f"{p}/arb/{c}/drop_link"] = rod_transform(end_rocker, end_bar)
        for axle, (cl, cr) in self.heave_axles().items():
            ends = []
            for c in (cl, cr):
                ci = self.car.corners[c]
                g = ci.geometry.points
                ends.append(self._pose(ctx, ci.rocker).multiply(g["coilover_rocker"] - g["rocker_pivot"]))
            out[f"{p}/heave/{axle}/spring"] = rod_transform(*ends)
        out[self.cg_path] = RigidTransform(self.plant.CalcCenterOfMassPositionInWorld(ctx))
        return out

    @staticmethod
    def arrow(start: np.ndarray, f_W: np.ndarray) -> TireArrow:
        """An arrow from ``start`` along the world force ``f_W`` (N), to the module's scale."""
        mag = float(np.linalg.norm(f_W))
        length = max(mag * FORCE_SCALE_M_PER_N - ARROW_HEAD[0], 1e-3)
        return TireArrow(pointing_from(start, start + f_W), length, mag >= MIN_FORCE_N)

    def outboard(self, corner: str, point: np.ndarray, y_W: np.ndarray) -> np.ndarray:
        """``point`` moved ARROW_OUTBOARD_M outboard along the lateral axis ``y_W`` (pointing left)."""
        side = 1.0 if self.car.corners[corner].geometry.left else -1.0
        return np.asarray(point, float) + side * ARROW_OUTBOARD_M * np.asarray(y_W, float)

    def tire_arrows(self, ctx, forces: Mapping[str, tuple[float, float, float]]) -> dict[str, TireArrow]:
        """Arrows for the tire forces ``{corner: (Fx, Fy, Fz)}`` in the tire's ISO-W axes (N)."""
        out = {}
        for c, f_iso in forces.items():
            X = self._pose(ctx, self.car.corners[c].wheel)
            M = X.GetAsMatrix34()
            frame = contact_frame([list(M[0]), list(M[1]), list(M[2])], [0.0] * 6, self.road)
            if frame is None:
                out[c] = TireArrow(RigidTransform(X.translation()), 1e-3, False)
                continue
            out[c] = self.arrow(
                self.outboard(c, np.array(frame.point), np.array(frame.y)), np.array(frame.to_world(*f_iso))
            )
        return out

    # --- sending -----------------------------------------------------------------------
    def send(
        self,
        ctx,
        time: float | None = None,
        link_forces: Mapping[str, float] | None = None,
        force_scale: float = 0.0,
        tire_forces: Mapping[str, tuple[float, float, float]] | None = None,
    ) -> None:
        """Place every object for the state in ``ctx`` (recorded at ``time`` when recording).

        ``link_forces`` maps link channels to their axial force (N, + tension),
        coloured on a scale of ``force_scale`` N (recorded only, see below).
        """
        mc = self.meshcat
        for path, X in self.placements(ctx).items():
            mc.SetTransform(path, X, time)
        # Colours go into the animation only: Meshcat's immediate set_property
        # would replace the material's colour object by a plain array (the mesh
        # then renders black), so a link's first colour comes with its object.
        if link_forces is not None and time is not None:
            for channel, path in self.link_channels().items():
                if channel in link_forces:
                    mc.SetProperty(
                        f"{path}/<object>", "material.color", colors.force_rgb(link_forces[channel], force_scale), time
                    )
        if tire_forces is not None:
            self.send_arrows(self.tire_arrows(ctx, tire_forces), time)

    def send_arrows(self, arrows: Mapping[str, TireArrow], time: float | None = None) -> None:
        """Place the tire force arrows ``{corner: TireArrow}``."""
        mc, h = self.meshcat, ARROW_HEAD[0]
        for c, arrow in arrows.items():
            a = self.arrow_path(c)
            mc.SetTransform(a, arrow.X_WA, time)
            mc.SetProperty(f"{a}/shaft", "scale", [1.0, 1.0, arrow.shaft_length], time)
            # The cone opens along +z from its apex: turned over, apex at the tip.
            mc.SetTransform(
                f"{a}/head",
                RigidTransform(RotationMatrix.MakeXRotation(math.pi), [0.0, 0.0, arrow.shaft_length + h]),
                time,
            )
            mc.SetProperty(a, "visible", arrow.visible, time)
