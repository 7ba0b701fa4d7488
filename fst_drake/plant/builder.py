"""Build the car's discrete (SAP) MultibodyPlant from a vehicle description.

Topology (chosen for honest link loads; see ``shared/notes/drake-facts.md``):

- the chassis is a free body (quaternion floating joint); the driver is welded to it;
- each upright is a free body located by six two-force links, each a SAP
  distance constraint between its two hardpoints: four wishbone legs, the tie rod
  (front, inboard end on the rack) or toe rod (rear, inboard end on the chassis),
  and the pushrod (upright to rocker). Compliant links get the axial stiffness
  of their tube, bonded joints and end fittings in series
  (:mod:`fst_drake.structures.link_stiffness`); "rigid" links use SAP's
  near-rigid regularisation. SAP treats both implicitly, so they are stable at
  the plant step;
- each wheel turns on a revolute (spin) joint in its upright; the driven ones
  (``powertrain.driven_wheels``, the rear pair without a powertrain) carry the
  motor actuators, whose rotor inertia reflected through the gear is implicit
  in SAP. An actuator on the spin joint reacts on the upright, which is right
  for a hub motor (its stator, gear and their mass are on the upright); an
  inboard motor's reaction is moved to the chassis by
  :mod:`fst_drake.forces.drive_reaction`;
- each rocker turns on a revolute joint in the chassis; the coilover and the
  anti-roll bar act on the rocker angles as generalized forces
  (:mod:`fst_drake.forces.suspension`), with the damper's low-speed slope as
  implicit joint damping;
- the rack slides on a prismatic joint; a coupler constraint ties it to the
  pinion through the c-factor; the pinion is driven through the steering column's
  torsional stiffness by a PD actuator whose desired angle is the driver's
  steering-wheel angle (stiffness = Kp, column friction = Kd), implicit in SAP.
"""

from __future__ import annotations

import dataclasses as dc
import math

import numpy as np
from pydrake.geometry import Box, Cylinder, Sphere
from pydrake.math import RigidTransform, RotationMatrix
from pydrake.multibody.plant import AddMultibodyPlant, MultibodyPlant, MultibodyPlantConfig
from pydrake.multibody.tree import (
    FixedOffsetFrame,
    PdControllerGains,
    PrismaticJoint,
    RevoluteJoint,
    RigidBody,
    RotationalInertia,
    SpatialInertia,
    WeldJoint,
)

from fst_drake.constants import G
from fst_drake.plant.geometry import (
    LINK_NAMES,
    CornerGeometry,
    RockerKinematics,
    all_corners,
    check_ball_joints_in_wheel,
    link_label,
    rocker_kinematics,
)
from fst_drake.plant.layout import CORNERS, REAR_CORNERS, CarLayout
from fst_drake.structures.link_stiffness import LinkStiffness, link_stiffness, shaft_torsional_stiffness
from fst_drake.vehicle.vehicle import Vehicle, arb_rate

# Structural damping of the compliant links, as a fraction of critical for the
# link's stiffness on the upright's mass (engineering estimate for bonded
# carbon links: 2-5 %). It only damps the links' own high-frequency modes.
LINK_DAMPING_RATIO = 0.05


@dc.dataclass
class LinkInfo:
    """One two-force link as built in the plant."""

    corner: str
    link: str  # internal name: one of LINK_NAMES
    label: str  # public name: tie_rod / toe_rod for "steer"
    constraint_id: object
    body_in: RigidBody  # chassis, rack or rocker
    p_in: np.ndarray  # inboard point in body_in's frame
    body_out: RigidBody  # the upright
    p_out: np.ndarray  # outboard point in the upright's frame
    length: float
    stiffness: LinkStiffness
    k: float  # stiffness used in the plant (inf when rigid)
    c: float  # damping used in the plant

    @property
    def channel(self) -> str:
        return f"{self.corner}_{self.label}_N"


@dc.dataclass
class CornerInfo:
    corner: str
    geometry: CornerGeometry
    upright: RigidBody
    wheel: RigidBody
    wheel_joint: RevoluteJoint
    rocker: RigidBody
    rocker_joint: RevoluteJoint
    rocker_kin: RockerKinematics
    rocker_damping: float  # implicit joint damping on the rocker, N m s/rad
    links: dict[str, LinkInfo]


@dc.dataclass
class CarModel:
    """The built plant and everything needed to read it."""

    vehicle: Vehicle
    plant: MultibodyPlant
    scene_graph: object
    time_step: float
    compliant: bool
    chassis: RigidBody
    corners: dict[str, CornerInfo]
    rack_joint: PrismaticJoint
    pinion_joint: RevoluteJoint
    rack_ratio: float  # rack travel (m) per pinion radian, signed
    column_stiffness: float
    arb_rates: dict[str, float]  # axle -> N m/rad (0 if disabled)
    layout: CarLayout
    car_instance: object
    steering_instance: object
    # Wheels with a motor actuator, in corner order (= the actuation port's order).
    driven_corners: tuple[str, ...] = REAR_CORNERS

    def links(self) -> list[LinkInfo]:
        return [l for c in CORNERS for l in self.corners[c].links.values()]


def _frame(plant, body, name, p=None, X=None):
    """A frame fixed in ``body`` at ``p`` (body-aligned) or at pose ``X``."""
    X = X if X is not None else RigidTransform(np.asarray(p, float))
    return plant.AddFrame(FixedOffsetFrame(name, body.body_frame(), X))


def _spatial_inertia(mass: float, p_cm, inertia_diag) -> SpatialInertia:
    I = RotationalInertia(*inertia_diag)
    return SpatialInertia.MakeFromCentralInertia(mass, np.asarray(p_cm, float), I)


def build_car(
    builder,
    vehicle: Vehicle,
    time_step: float = 1e-3,
    compliant: bool = True,
    visuals: bool = True,
    fixed_chassis: bool = False,
) -> CarModel:
    """Add the car's plant (and scene graph) to ``builder``; the plant is finalized.

    ``fixed_chassis`` welds the chassis to the world at its design pose (the
    K&C rig and the suspension tests hold it there).
    """
    check_ball_joints_in_wheel(vehicle)
    # Unsampled output ports: the plant's outputs are computed from its state
    # on demand rather than stored after each step, which saves a copy per step
    # (about 10 % of a step here); the force systems work in either mode.
    plant, scene_graph = AddMultibodyPlant(
        MultibodyPlantConfig(time_step=time_step, discrete_contact_approximation="sap", use_sampled_output_ports=False),
        builder,
    )
    # Standard gravity, the number every hand model and every result in g uses
    # (Drake's default is 9.81).
    plant.mutable_gravity_field().set_gravity_vector([0.0, 0.0, -G])
    car = plant.AddModelInstance("car")
    steering_inst = plant.AddModelInstance("steering")
    geo = all_corners(vehicle)
    pt = vehicle.powertrain
    driven = pt.driven_corners if pt is not None else REAR_CORNERS

    # --- chassis and driver --------------------------------------------------
    s = vehicle.chassis.sprung
    chassis = plant.AddRigidBody("chassis", car, _spatial_inertia(s.mass, s.cg, s.inertia))
    d = vehicle.chassis.driver
    driver = plant.AddRigidBody("driver", car, _spatial_inertia(d.mass, [0, 0, 0], d.inertia))
    if fixed_chassis:
        plant.WeldFrames(plant.world_frame(), chassis.body_frame(), RigidTransform())
    plant.AddJoint(
        WeldJoint("driver_seat", chassis.body_frame(), driver.body_frame(), RigidTransform(np.asarray(d.cg, float)))
    )

    # --- steering: rack, pinion, column --------------------------------------
    st = vehicle.steering
    fl, fr = geo["fl"], geo["fr"]
    rack_origin = 0.5 * (fl.points["steer_inboard"] + fr.points["steer_inboard"])
    rack = plant.AddRigidBody("rack", car, _spatial_inertia(st.rack_mass, [0, 0, 0], [1e-4, 1e-5, 1e-4]))
    rack_joint = plant.AddJoint(
        PrismaticJoint(
            "rack_slide",
            _frame(plant, chassis, "rack_mount", rack_origin),
            rack.body_frame(),
            [0.0, 1.0, 0.0],
            -st.rack_travel_limit,
            st.rack_travel_limit,
        )
    )
    pinion = plant.AddRigidBody("pinion", steering_inst, _spatial_inertia(1e-3, [0, 0, 0], [st.pinion_inertia] * 3))
    pinion_joint = plant.AddJoint(
        RevoluteJoint(
            "steering_column", _frame(plant, chassis, "pinion_mount", rack_origin), pinion.body_frame(), [1.0, 0.0, 0.0]
        )
    )
    # Positive steering-wheel angle turns the car left (ISO 8855). With the
    # steering arm ahead of the axle, turning left moves the rack to +y.
    arm_ahead = fl.points["steer_outboard"][0] > fl.wheel_center[0]
    rack_ratio = (1.0 if arm_ahead else -1.0) * st.c_factor / (2.0 * math.pi)
    plant.AddCouplerConstraint(rack_joint, pinion_joint, rack_ratio, 0.0)
    k_shaft = shaft_torsional_stiffness(st.shaft)
    k_column = 1.0 / (1.0 / k_shaft + 1.0 / st.column_other_stiffness)
    column = plant.AddJointActuator("steering_column", pinion_joint)
    column.set_controller_gains(PdControllerGains(p=k_column, d=st.column_damping))

    # --- corners --------------------------------------------------------------
    corners: dict[str, CornerInfo] = {}
    for c in CORNERS:
        g = geo[c]
        axle = vehicle.axle(c)
        u = axle.unsprung
        # A hub motor's stator, housing and gear ride on the upright (unsprung).
        upright = plant.AddRigidBody(
            f"{c}_upright", car, _spatial_inertia(vehicle.upright_mass(c), [0, 0, 0], vehicle.upright_inertia(c))
        )
        wheel = plant.AddRigidBody(f"{c}_wheel", car, _spatial_inertia(u.wheel_mass, [0, 0, 0], u.wheel_inertia))
        # Upright frame: vehicle-aligned at design, origin at the wheel centre.
        X_UW = RigidTransform(RotationMatrix(g.R_wheel), [0.0, 0.0, 0.0])
        wheel_joint = plant.AddJoint(
            RevoluteJoint(f"{c}_spin", _frame(plant, upright, f"{c}_hub", X=X_UW), wheel.body_frame(), [0.0, 1.0, 0.0])
        )
        if c in driven:
            # Motor actuators; the powertrain sets rotor inertia and gear ratio.
            plant.AddJointActuator(f"{c}_motor", wheel_joint)

        rk = rocker_kinematics(g)
        rocker = plant.AddRigidBody(
            f"{c}_rocker", car, _spatial_inertia(axle.rocker.mass, [0, 0, 0], [axle.rocker.inertia_about_axis] * 3)
        )
        # Implicit part of the damper: its low-speed slope seen at the rocker.
        _, dl = rk.coilover_length(0.0)
        c_low = min(
            axle.coilover.damper.bump[1][1] / axle.coilover.damper.bump[1][0],
            axle.coilover.damper.rebound[1][1] / axle.coilover.damper.rebound[1][0],
        )
        rocker_damping = c_low * dl * dl
        rocker_joint = plant.AddJoint(
            RevoluteJoint(
                f"{c}_rocker_pivot",
                _frame(plant, chassis, f"{c}_rocker_mount", g.points["rocker_pivot"]),
                rocker.body_frame(),
                g.rocker_axis,
                rocker_damping,
            )
        )

        links: dict[str, LinkInfo] = {}
        for name in LINK_NAMES:
            p_in_C, p_out_C = g.link_points(name)
            if name == "steer" and c[0] == "f":
                body_in, p_in = rack, p_in_C - rack_origin
            elif name == "pushrod":
                body_in, p_in = rocker, p_in_C - g.points["rocker_pivot"]
            else:
                body_in, p_in = chassis, p_in_C
            p_out = p_out_C - g.wheel_center
            length = g.link_length(name)
            ldef = getattr(axle.links, name)
            ks = link_stiffness(ldef, vehicle.materials[ldef.material], length)
            if compliant:
                k = ks.total
                m_eff = vehicle.unsprung_mass(c)
                damping = LINK_DAMPING_RATIO * 2.0 * math.sqrt(k * m_eff)
            else:
                k, damping = math.inf, 0.0
            cid = plant.AddDistanceConstraint(body_in, p_in, upright, p_out, length, k, damping)
            links[name] = LinkInfo(
                corner=c,
                link=name,
                label=link_label(c, name),
                constraint_id=cid,
                body_in=body_in,
                p_in=np.asarray(p_in),
                body_out=upright,
                p_out=np.asarray(p_out),
                length=length,
                stiffness=ks,
                k=k,
                c=damping,
            )
        corners[c] = CornerInfo(
            corner=c,
            geometry=g,
            upright=upright,
            wheel=wheel,
            wheel_joint=wheel_joint,
            rocker=rocker,
            rocker_joint=rocker_joint,
            rocker_kin=rk,
            rocker_damping=rocker_damping,
            links=links,
        )

    if visuals and scene_graph is not None:
        _add_visuals(plant, vehicle, chassis, driver, rack, corners)

    plant.Finalize()

    # Design pose: chassis at the origin, uprights at their wheel centres.
    if not fixed_chassis:
        plant.SetDefaultFloatingBaseBodyPose(chassis, RigidTransform())
    for ci in corners.values():
        plant.SetDefaultFloatingBaseBodyPose(ci.upright, RigidTransform(ci.geometry.wheel_center))

    arb_rates = {}
    for axle_name in ("front", "rear"):
        a = getattr(vehicle, axle_name)
        arb_rates[axle_name] = arb_rate(a) if a.anti_roll_bar.enabled else 0.0
    layout = _layout(plant, chassis, corners, rack_joint, pinion_joint)
    return CarModel(
        vehicle=vehicle,
        plant=plant,
        scene_graph=scene_graph,
        time_step=time_step,
        compliant=compliant,
        chassis=chassis,
        corners=corners,
        rack_joint=rack_joint,
        pinion_joint=pinion_joint,
        rack_ratio=rack_ratio,
        column_stiffness=k_column,
        arb_rates=arb_rates,
        layout=layout,
        car_instance=car,
        steering_instance=steering_inst,
        driven_corners=tuple(driven),
    )


def _layout(plant, chassis, corners, rack_joint, pinion_joint) -> CarLayout:
    nq = plant.num_positions()
    lay = CarLayout(nq=nq, nv=plant.num_velocities())
    if chassis.is_floating_base_body():
        fj = chassis.floating_positions_start()
        lay.chassis_q = list(range(fj, fj + 7))
        vj = chassis.floating_velocities_start_in_v()
        lay.chassis_v = [nq + i for i in range(vj, vj + 6)]
    lay.chassis_body = int(chassis.index())
    for c, ci in corners.items():
        lay.wheel_spin_q[c] = ci.wheel_joint.position_start()
        lay.wheel_spin_v[c] = nq + ci.wheel_joint.velocity_start()
        lay.wheel_spin_vdof[c] = ci.wheel_joint.velocity_start()
        lay.rocker_q[c] = ci.rocker_joint.position_start()
        lay.rocker_v[c] = nq + ci.rocker_joint.velocity_start()
        lay.rocker_vdof[c] = ci.rocker_joint.velocity_start()
        lay.wheel_body[c] = int(ci.wheel.index())
        lay.upright_body[c] = int(ci.upright.index())
        lay.upright_q[c] = ci.upright.floating_positions_start()
    lay.rack_q = rack_joint.position_start()
    lay.rack_v = nq + rack_joint.velocity_start()
    lay.pinion_q = pinion_joint.position_start()
    lay.pinion_v = nq + pinion_joint.velocity_start()
    return lay


# ----------------------------------------------------------------------------
# Visual geometry (for Meshcat): simple shapes, registered once.

_CARBON = np.array([0.12, 0.12, 0.14, 1.0])
_RED = np.array([0.80, 0.05, 0.05, 1.0])
_TIRE = np.array([0.08, 0.08, 0.08, 1.0])
_METAL = np.array([0.7, 0.7, 0.72, 1.0])
_HELMET = np.array([0.95, 0.85, 0.10, 1.0])
_SUIT = np.array([0.10, 0.15, 0.35, 1.0])
_WHITE = np.array([0.95, 0.95, 0.95, 1.0])
_HUB_MOTOR = np.array([0.15, 0.45, 0.75, 1.0])

# Tire size drawn (the built-in 10" tire: 0.26 m unloaded radius, 7 in wide).
# Looks only: the tire model takes its size from the .tir file.
_TIRE_RADIUS = 0.26
_TIRE_WIDTH = 0.178
_RIM_RADIUS = 0.13


def _add_visuals(plant, vehicle, chassis, driver, rack, corners) -> None:
    """Simple shapes that make the car recognisable in Meshcat.

    Everything is placed in vehicle coordinates (x forward from the front axle,
    y left, z up from the ground) or relative to the hardpoints, so the parts
    sit where the suspension's own points are. The two-force links, coilovers
    and ARB drop links are not bodies; the viewer draws those itself
    (:mod:`fst_drake.viewer.car_overlay`).
    """

    def box(body, a, b, name, rgba):
        # An axis-aligned box between opposite corners ``a`` and ``b`` (body frame).
        a, b = np.asarray(a, float), np.asarray(b, float)
        lo, hi = np.minimum(a, b), np.maximum(a, b)
        plant.RegisterVisualGeometry(body, RigidTransform(0.5 * (lo + hi)), Box(*(hi - lo)), name, rgba)

    def rod(body, a, b, radius, name, rgba):
        # A cylinder from point ``a`` to point ``b`` (body frame).
        a, b = np.asarray(a, float), np.asarray(b, float)
        d = b - a
        R = RotationMatrix.MakeFromOneVector(d / np.linalg.norm(d), 2)
        plant.RegisterVisualGeometry(
            body, RigidTransform(R, 0.5 * (a + b)), Cylinder(radius, float(np.linalg.norm(d))), name, rgba
        )

    def both_sides(p):
        p = np.asarray(p, float)
        return p, p * np.array([1.0, -1.0, 1.0])

    wb = -vehicle.rear.hardpoints.wheel_center[0]

    # --- monocoque: nose, front bulkhead (open on top, so the rockers and
    # coilovers show), cockpit, dash, side pods, rear frame ----------------------
    box(chassis, [0.25, -0.17, 0.12], [0.55, 0.17, 0.34], "nose", _RED)
    # The nose ends at x = 0.75 m, the acceleration event's timing point (its default).
    box(chassis, [0.55, -0.11, 0.14], [0.75, 0.11, 0.28], "nose_tip", _RED)
    box(chassis, [-0.25, -0.25, 0.07], [0.25, 0.25, 0.33], "front_bulkhead", _RED)
    box(chassis, [-1.05, -0.27, 0.06], [-0.25, 0.27, 0.40], "cockpit", _RED)
    box(chassis, [-0.42, -0.25, 0.33], [-0.25, 0.25, 0.50], "dash", _RED)
    for side, s in (("left", 1.0), ("right", -1.0)):
        box(chassis, [-1.00, s * 0.27, 0.08], [-0.35, s * 0.42, 0.34], f"sidepod_{side}", _CARBON)
        # The car's number on a white roundel on each side pod (FS rules).
        box(chassis, [-0.80, s * 0.4205, 0.13], [-0.60, s * 0.4210, 0.30], f"number_plate_{side}", _WHITE)
    box(chassis, [-1.30, -0.25, 0.07], [-1.05, 0.25, 0.55], "accumulator", _RED)
    box(chassis, [-wb - 0.28, -0.22, 0.07], [-1.30, 0.22, 0.29], "rear_frame", _CARBON)
    box(chassis, [-1.30, -0.45, 0.035], [0.40, 0.45, 0.055], "floor", _CARBON)

    # --- roll hoops and the main hoop's bracing --------------------------------
    for side, s in (("left", 1.0), ("right", -1.0)):
        rod(chassis, [-1.05, s * 0.24, 0.40], [-1.05, s * 0.20, 0.98], 0.014, f"main_hoop_{side}", _METAL)
        rod(chassis, [-1.05, s * 0.20, 0.95], [-1.60, s * 0.15, 0.29], 0.010, f"main_hoop_brace_{side}", _METAL)
        rod(chassis, [-0.40, s * 0.24, 0.48], [-0.40, s * 0.16, 0.62], 0.012, f"front_hoop_{side}", _METAL)
    rod(chassis, [-1.05, 0.20, 0.98], [-1.05, -0.20, 0.98], 0.014, "main_hoop_top", _METAL)
    rod(chassis, [-0.40, 0.16, 0.62], [-0.40, -0.16, 0.62], 0.012, "front_hoop_top", _METAL)

    # --- wings (front low and wide, rear high behind the rear axle) -----------
    box(chassis, [0.42, -0.68, 0.05], [0.74, 0.68, 0.07], "front_wing", _CARBON)
    box(chassis, [0.42, -0.68, 0.10], [0.57, 0.68, 0.12], "front_wing_flap", _CARBON)
    box(chassis, [-wb - 0.48, -0.50, 0.95], [-wb - 0.23, 0.50, 0.99], "rear_wing", _CARBON)
    box(chassis, [-wb - 0.26, -0.50, 1.03], [-wb - 0.12, 0.50, 1.06], "rear_wing_flap", _CARBON)
    for side, s in (("left", 1.0), ("right", -1.0)):
        box(chassis, [0.40, s * 0.68, 0.04], [0.75, s * 0.70, 0.22], f"front_endplate_{side}", _RED)
        box(chassis, [-wb - 0.50, s * 0.50, 0.78], [-wb - 0.10, s * 0.52, 1.12], f"rear_endplate_{side}", _RED)
        rod(
            chassis,
            [-wb - 0.20, s * 0.10, 0.29],
            [-wb - 0.33, s * 0.10, 0.96],
            0.012,
            f"rear_wing_pylon_{side}",
            _CARBON,
        )

    # --- steering wheel, rack, anti-roll bars ----------------------------------
    rod(chassis, [-0.46, 0.0, 0.52], [-0.44, 0.0, 0.53], 0.12, "steering_wheel", _CARBON)
    plant.RegisterVisualGeometry(
        rack,
        RigidTransform(RotationMatrix.MakeXRotation(math.pi / 2), [0, 0, 0]),
        Cylinder(0.012, 0.40),
        "rack",
        _METAL,
    )
    for axle_name in ("front", "rear"):
        axle = getattr(vehicle, axle_name)
        if axle.anti_roll_bar.enabled:
            left, right = both_sides(axle.hardpoints.arb_bar_pivot)
            rod(chassis, left, right, 0.008, f"{axle_name}_arb_bar", _METAL)

    # --- driver: helmet with visor above the cockpit, shoulders in it ---------
    plant.RegisterVisualGeometry(driver, RigidTransform([-0.20, 0, 0.42]), Sphere(0.125), "helmet", _HELMET)
    box(driver, [-0.12, -0.08, 0.40], [-0.085, 0.08, 0.46], "visor", _CARBON)
    box(driver, [-0.30, -0.19, 0.02], [-0.05, 0.19, 0.28], "shoulders", _SUIT)

    # --- corners ---------------------------------------------------------------
    for c, ci in corners.items():
        g = ci.geometry
        wc = g.wheel_center
        # The upright frame is vehicle-aligned at design with its origin at the
        # wheel centre, so hardpoint - wheel centre is the point on the upright.
        rel = {k: g.points[k] - wc for k in ("lower_outboard", "upper_outboard", "steer_outboard", "pushrod_outboard")}
        rod(ci.upright, rel["lower_outboard"], rel["upper_outboard"], 0.015, f"{c}_upright", _METAL)
        rod(ci.upright, [0, 0, 0], rel["steer_outboard"], 0.010, f"{c}_steering_arm", _METAL)
        rod(ci.upright, [0, 0, 0], rel["pushrod_outboard"] + [0, 0, 1e-3], 0.008, f"{c}_pushrod_mount", _METAL)
        if vehicle.hub_motor_mass(c) > 0.0:
            # A hub motor with its planetary gear: a drum inside the rim, on the spin axis.
            axis = g.R_wheel[:, 1] * (1.0 if g.left else -1.0)  # outboard
            rod(ci.upright, -0.045 * axis, 0.025 * axis, 0.075, f"{c}_hub_motor", _HUB_MOTOR)

        # Wheel: the cylinder's axis is z; the wheel's spin axis is its y.
        X_spin = RigidTransform(RotationMatrix.MakeXRotation(math.pi / 2), [0, 0, 0])
        plant.RegisterVisualGeometry(ci.wheel, X_spin, Cylinder(_TIRE_RADIUS, _TIRE_WIDTH), f"{c}_tire", _TIRE)
        plant.RegisterVisualGeometry(ci.wheel, X_spin, Cylinder(_RIM_RADIUS, _TIRE_WIDTH + 0.004), f"{c}_rim", _METAL)
        # Two spokes across the rim so the wheel's spin can be seen.
        plant.RegisterVisualGeometry(
            ci.wheel, RigidTransform(), Box(2 * _RIM_RADIUS - 0.01, _TIRE_WIDTH + 0.01, 0.03), f"{c}_spoke_x", _RED
        )
        plant.RegisterVisualGeometry(
            ci.wheel, RigidTransform(), Box(0.03, _TIRE_WIDTH + 0.01, 2 * _RIM_RADIUS - 0.01), f"{c}_spoke_z", _RED
        )

        # Rocker: its frame is at the pivot, vehicle-aligned at design; one arm
        # to each of the pushrod, coilover and ARB drop-link ends.
        pivot = g.points["rocker_pivot"]
        plant.RegisterVisualGeometry(ci.rocker, RigidTransform(), Sphere(0.015), f"{c}_rocker_pivot", _METAL)
        for end in ("pushrod_inboard", "coilover_rocker", "arb_droplink_rocker"):
            rod(ci.rocker, [0, 0, 0], g.points[end] - pivot, 0.008, f"{c}_rocker_{end}", _METAL)
