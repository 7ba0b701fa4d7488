"""Speed of the virtual K&C rig (``fst-drake kc``) on one core.

Times each phase on the built-in car (or ``--vehicle DIR``): loading the
vehicle, the kinematic tests (Newton poses of the rigid plant), the compliance
tests (the compliant SAP plant simulated to rest), writing kc.csv / kc.json and
the plots; then the whole command as a user runs it, in a fresh process
(imports included). Run: ``python benchmarks/bench_kc.py [--vehicle DIR] [--json FILE]``.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

# One core, as the brief measures it (and as the shared CI machine has to spare).
os.environ.setdefault("OMP_NUM_THREADS", "1")


def bench(vehicle_dir: Path | None) -> dict:
    t0 = time.perf_counter()
    from fst_drake.kc.run import run_rig, write_folder
    from fst_drake.vehicle.vehicle import DEFAULT_VEHICLE_DIR, load_vehicle

    t_import = time.perf_counter() - t0
    t1 = time.perf_counter()
    vehicle = load_vehicle(vehicle_dir or DEFAULT_VEHICLE_DIR)
    t_load = time.perf_counter() - t1
    result = run_rig(vehicle)
    n_kin = sum(1 for r in result.rows if r["links"] == "rigid")
    n_comp = len(result.rows) - n_kin
    with tempfile.TemporaryDirectory() as tmp:
        t2 = time.perf_counter()
        write_folder(result, Path(tmp) / "kc")
        t_write = time.perf_counter() - t2
        t3 = time.perf_counter()
        cmd = [sys.executable, "-m", "fst_drake.cli.main", "kc", "--out", str(Path(tmp) / "cli")]
        if vehicle_dir:
            cmd += ["--vehicle", str(vehicle_dir)]
        subprocess.run(cmd, check=True, capture_output=True)
        t_cli = time.perf_counter() - t3
    tm = result.timings_s
    return {
        "import_s": t_import,
        "load_vehicle_s": t_load,
        "kinematics_s": tm["kinematics"],
        "kinematic_points": n_kin,
        "kinematics_ms_per_point": 1000.0 * tm["kinematics"] / max(n_kin, 1),
        "compliance_s": tm.get("compliance", 0.0),
        "compliance_points": n_comp,
        "compliance_simulated_s": tm.get("compliance_simulated_s", 0.0),
        "compliance_real_time_factor": tm.get("compliance_simulated_s", 0.0) / max(tm.get("compliance", 1e-9), 1e-9),
        "write_csv_json_plots_s": t_write,
        "fst_drake_kc_command_s": t_cli,
    }


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--vehicle", type=Path, default=None)
    p.add_argument("--json", type=Path, default=None, help="also write the numbers here")
    args = p.parse_args(argv)
    res = bench(args.vehicle)
    for k, v in res.items():
        print(f"{k:32s} {v:10.3f}" if isinstance(v, float) else f"{k:32s} {v:10d}")
    if args.json:
        args.json.write_text(json.dumps(res, indent=2) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
