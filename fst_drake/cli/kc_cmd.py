"""``fst-drake kc``: the virtual K&C rig on a vehicle; writes kc.csv, kc.json and plots."""

from __future__ import annotations

import sys
from pathlib import Path

# Figures echoed to the terminal (all of them are in kc.json).
_ECHO = (
    "camber_gain_{a}_deg_per_mm",
    "bump_steer_{a}_deg_per_mm",
    "roll_centre_height_{a}_m",
    "roll_stiffness_{a}_Nm_per_deg",
    "roll_stiffness_{a}_no_arb_Nm_per_deg",
    "motion_ratio_{a}",
    "wheel_rate_{a}_N_per_mm",
    "heave_spring_wheel_rate_{a}_N_per_mm",
    "unsprung_mass_{a}_kg",
    "hub_motor_mass_{a}_kg",
    "compliance_steer_{a}_deg_per_kN",
)


def register(sub) -> None:
    p = sub.add_parser(
        "kc",
        help="measure the suspension's kinematics and compliance on a virtual K&C rig",
        description="Hold the chassis still and drive the wheel pads: parallel bump, opposite (roll) travel "
        "and a steering sweep on the rigid car; lateral, longitudinal and aligning loads on the "
        "compliant car. Writes kc.csv (every rig point), kc.json (the summary figures) and "
        "plots/ to a new folder.",
    )
    p.add_argument("--vehicle", type=Path, default=None, help="vehicle folder (default: the built-in FST 05e)")
    p.add_argument(
        "--out", type=Path, default=None, help="folder to create (default: runs/kc-<vehicle>-<time>); never overwritten"
    )
    p.set_defaults(func=_run)


def _run(args) -> int:
    from fst_drake.kc.run import run_kc
    from fst_drake.output import RUNS_DIR, check_writable

    check_writable(args.out if args.out is not None else RUNS_DIR / "x")
    from fst_drake.kc.sim_rig import NotSettled

    try:
        folder, result = run_kc(args.vehicle, args.out)
    except NotSettled as exc:
        print(f"fst-drake: the K&C rig did not come to rest: {exc}", file=sys.stderr)
        return 1
    s = result.summary
    print(f"K&C of {result.vehicle.files.name}")
    for axle in ("front", "rear"):
        for key in _ECHO:
            name = key.format(a=axle)
            if name in s:
                print(f"  {name}: {s[name]:.4g}")
    for name in ("ackermann_pct", "steering_ratio", "anti_dive_front_pct", "anti_squat_rear_pct"):
        print(f"  {name}: {s[name]:.4g}")
    total = sum(v for k, v in result.timings_s.items() if k in ("total_before_writing", "writing"))
    print(f"folder: {folder}  ({total:.1f} s)")
    return 0
