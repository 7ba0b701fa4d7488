# ev4wd: a representative four-wheel-drive electric Formula Student car of
# today's top class (about 2020-2025).
#
# REPRESENTATIVE, NOT ANY TEAM'S CAR. What the top electric FS cars of these
# years share publicly fixes the layout: four hub motors each with its own
# planetary gear inside a 10-inch wheel, carbon monocoque, double wishbones
# with a pushrod at the front and a pullrod at the rear, a heave (third)
# spring at the front, and a full aero package (front and rear wings, an
# undertray) whose downforce depends on ride height. Every number is a
# representative value with its source or reasoning beside it (README.md).
# Replace the numbers with your team's measured values; keep the comments honest.
name: "ev4wd (representative 4WD hub-motor FS car)"
description: "4WD electric Formula Student car, 2020-2025 class; hub motors, pullrod rear, front heave spring, aero map"
chassis: chassis.yaml
front: suspension_front.yaml
rear: suspension_rear.yaml
steering: steering.yaml
materials: materials.yaml
aero: aero.yaml
powertrain: powertrain.yaml
brakes: brakes.yaml
