"""Run the virtual K&C rig on a vehicle and write its folder (``kc.csv``, ``kc.json``, ``plots/``).

Two plants of the same car, as ``build_car`` makes them with the chassis held:

- rigid links for the kinematic tests (bump, roll, steer), posed exactly by
  :mod:`fst_drake.plant.mechanism` (a K&C figure is a small difference of
  positions; link compliance under the static load would blur it);
- compliant links for the compliance tests, simulated to rest
  (:mod:`fst_drake.kc.compliance_tests`).
"""

from __future__ import annotations

import dataclasses as dc
import time
from pathlib import Path

from fst_drake import output
from fst_drake.errors import InputError
from fst_drake.kc.compliance_tests import ComplianceProgramme, ComplianceRig
from fst_drake.kc.kinematic_tests import KinematicProgramme, run_kinematics
from fst_drake.kc.summary import CONVENTIONS, compliance_summary, kinematic_summary
from fst_drake.plant.mechanism import AssemblyError, rigid_car
from fst_drake.vehicle.vehicle import DEFAULT_VEHICLE_DIR, Vehicle, load_vehicle

_CORNER_NAMES = {"fl": "front-left", "fr": "front-right", "rl": "rear-left", "rr": "rear-right"}

# Leading CSV columns: what the row is and its inputs.
_LEADING = [
    "test",
    "point",
    "links",
    "bump_input_m",
    "roll_input_deg",
    "steering_wheel_deg",
    "fy_input_N",
    "braking_input_N",
    "traction_input_N",
    "mz_input_Nm",
    "rack_m",
]


@dc.dataclass
class KcResult:
    """Everything the rig measured."""

    vehicle: Vehicle
    rows: list[dict]
    summary: dict
    assumptions: dict
    timings_s: dict


def run_rig(
    vehicle: Vehicle,
    kinematics: KinematicProgramme | None = None,
    compliance: ComplianceProgramme | None = None,
    compliant_links: bool = True,
) -> KcResult:
    """Every test on ``vehicle``; ``compliance=None`` runs the default compliance programme.

    Pass ``ComplianceProgramme(tests=())`` to skip the (simulated) compliance
    tests. ``compliant_links=False`` runs them on rigid links (for comparison).
    """
    timings = {}
    t0 = time.perf_counter()
    car = rigid_car(vehicle)
    try:
        rows, extras = run_kinematics(car, kinematics)
    except AssemblyError as exc:
        axle = "front" if exc.corner[0] == "f" else "rear"
        raise InputError(
            vehicle.file_of(axle),
            "hardpoints",
            f"the rig cannot pose the {_CORNER_NAMES[exc.corner]} corner: {exc.detail}",
        ) from None
    summary, assumptions = kinematic_summary(rows, extras, vehicle)
    timings["kinematics"] = time.perf_counter() - t0
    programme = compliance or ComplianceProgramme()
    if programme.tests:
        t1 = time.perf_counter()
        rig = ComplianceRig(vehicle, extras["design_pad_z"], compliant=compliant_links)
        crow = rig.run(programme)
        rows += crow
        summary.update(compliance_summary(crow))
        timings["compliance"] = time.perf_counter() - t1
        timings["compliance_simulated_s"] = rig.rig.sim_time
    assumptions["pads"] = (
        "held at the design contact heights, floating horizontally; kinematics on rigid "
        "links with the springs' forces by virtual work, compliance on the compliant "
        "links simulated to rest with the steering wheel held at centre"
    )
    return KcResult(vehicle=vehicle, rows=rows, summary=summary, assumptions=assumptions, timings_s=timings)


def write_csv(path: Path, rows: list[dict]) -> None:
    """One row per rig point; columns are the union over all tests (empty where not measured)."""
    names = [k for k in _LEADING if any(k in r for r in rows)]
    for r in rows:
        names += [k for k in r if k not in names]
    output.write_csv(path, rows, names)


def write_folder(result: KcResult, out: Path, plots: bool = True) -> Path:
    """Write ``out`` (as ``out.partial``, renamed when complete); ``out`` must not exist."""
    out = Path(out)
    partial = output.begin_folder(out, "K&C folder")
    write_csv(partial / "kc.csv", result.rows)
    doc = {"vehicle": result.vehicle.files.name, "vehicle_folder": str(result.vehicle.folder)}
    doc.update({k: float(v) for k, v in result.summary.items()})
    doc["assumptions"] = result.assumptions
    doc["conventions"] = CONVENTIONS
    doc["run_time_s"] = dict(result.timings_s)
    output.write_json(partial / "kc.json", doc)
    if plots:
        from fst_drake.kc.plots import write_plots

        write_plots(result.rows, partial / "plots")
    partial.rename(out)
    return out


def default_out(vehicle: Vehicle) -> Path:
    stamp = time.strftime("%Y%m%d-%H%M%S")
    return Path("runs") / f"kc-{Path(vehicle.folder).name}-{stamp}"


def run_kc(vehicle_dir: Path | None = None, out: Path | None = None) -> tuple[Path, KcResult]:
    """``fst-drake kc``: load the car, run every test, write the folder."""
    t0 = time.perf_counter()
    if out is not None and Path(out).exists():
        raise InputError(str(out), None, "already exists; choose another --out (a K&C folder is never overwritten)")
    vehicle = load_vehicle(vehicle_dir or DEFAULT_VEHICLE_DIR)
    out = Path(out) if out is not None else default_out(vehicle)
    result = run_rig(vehicle)
    t1 = time.perf_counter()
    result.timings_s["total_before_writing"] = t1 - t0
    folder = write_folder(result, out)
    result.timings_s["writing"] = time.perf_counter() - t1
    return folder, result
