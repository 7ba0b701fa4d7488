"""The static settle against statics: weight, symmetry, CG share, upright free bodies."""

from __future__ import annotations

import json

import numpy as np
import pytest

from fst_drake.cli.main import main
from fst_drake.plant.geometry import LINK_NAMES
from fst_drake.plant.link_forces import LinkForces
from fst_drake.plant.tire_wrench import tire_wrenches
from tests.conftest import SCENARIOS

G = 9.81


@pytest.fixture(scope="module")
def static_run(tmp_path_factory):
    from fst_drake.events.runner import run_scenario

    out = tmp_path_factory.mktemp("static") / "run"
    # Every plant step kept (output.full_rate_loads; a run's channels are otherwise streamed, with
    # the states at the samples only): the uprights' equilibrium pairs two consecutive steps.
    folder, run = run_scenario(
        SCENARIOS / "static.yaml", out=out, progress=False, overrides=["output.full_rate_loads=true"]
    )
    assert run.stream is None and len(run.full_times) > len(run.times)
    return folder, run


def test_static_run_writes_a_whole_folder(static_run):
    folder, run = static_run
    summary = json.loads((folder / "summary.json").read_text())
    assert summary["status"] == "ok" and summary["results"]["settled"]
    for name in ("timeseries.csv", "states.npz", "scenario.yaml", "vehicle/vehicle.yaml"):
        assert (folder / name).exists()
    assert not folder.with_name(folder.name + ".partial").exists()
    links = summary["results"]["link_forces_N"]
    for c in ("fl", "fr"):
        for l in ("upper_front", "upper_rear", "lower_front", "lower_rear", "tie_rod", "pushrod"):
            assert f"{c}_{l}_N" in links
    assert "rl_toe_rod_N" in links and "rr_pushrod_N" in links


def test_loads_add_up_to_the_weight_and_follow_the_cg(static_run):
    _, run = static_run
    v = run.vehicle
    r = run.results
    loads = r["wheel_loads_N"]
    weight = v.total_mass * run.cd.plant.gravity_field().gravity_vector()[2] * -1
    assert sum(loads.values()) == pytest.approx(weight, rel=0.002)
    assert loads["fl_Fz_N"] == pytest.approx(loads["fr_Fz_N"], rel=0.005)
    assert loads["rl_Fz_N"] == pytest.approx(loads["rr_Fz_N"], rel=0.005)
    # Front share from the CG by moments about the rear contact line (the wheel
    # centres' x at design; the settle moves them by well under a millimetre).
    masses = [
        (v.chassis.sprung.mass, v.chassis.sprung.cg[0]),
        (v.chassis.driver.mass, v.chassis.driver.cg[0]),
        (v.steering.rack_mass, v.front.hardpoints.steer_inboard[0]),
    ]
    for a in (v.front, v.rear):
        masses.append((2 * (a.unsprung.upright_mass + a.unsprung.wheel_mass), a.hardpoints.wheel_center[0]))
        masses.append((2 * a.rocker.mass, a.hardpoints.rocker_pivot[0]))
    m = sum(mi for mi, _ in masses)
    x_cg = sum(mi * xi for mi, xi in masses) / m
    x_f, x_r = v.front.hardpoints.wheel_center[0], v.rear.hardpoints.wheel_center[0]
    share = (x_cg - x_r) / (x_f - x_r)
    assert r["front_share"] == pytest.approx(share, abs=0.005)


def test_every_upright_is_in_equilibrium(static_run):
    _, run = static_run
    car = run.cd.car
    nq = car.layout.nq
    xs = run.full_states
    lf = LinkForces(car)
    T = lf.from_constraints(xs[-2, :nq], xs[-1, nq:])
    dirs = lf.directions(xs[-2, :nq])
    row = {k: float(v[-1]) for k, v in run.channels.items()}
    wrench = tire_wrenches(car, xs[-1], row)
    g = car.plant.gravity_field().gravity_vector()
    for c in ("fl", "fr", "rl", "rr"):
        ci = car.corners[c]
        F = np.zeros(3)
        for name in LINK_NAMES:
            i = lf.links.index(ci.links[name])
            F += -T[i] * dirs[i]  # tension pulls the upright toward the inboard end
        F += wrench[c][1]
        F += (ci.upright.default_mass() + ci.wheel.default_mass()) * g
        assert np.linalg.norm(F) < 1.0, (c, F)


@pytest.mark.slow
def test_static_command_line(tmp_path, capsys):
    status = main(["run", str(SCENARIOS / "static.yaml"), "--out", str(tmp_path / "s"), "--quiet"])
    out = capsys.readouterr().out
    assert status == 0 and "static: ok" in out
    # Never overwrite an existing run folder.
    status = main(["run", str(SCENARIOS / "static.yaml"), "--out", str(tmp_path / "s"), "--quiet"])
    assert status == 2


def test_rigid_car_static_link_forces_match_the_compliant_car(static_run):
    """Each upright hangs on six links: statically determinate, so at rest the rigid
    car's link forces (from the uprights' equations of motion) must equal the
    compliant car's (from the constraint law) for the same tire forces. The
    vertical load path (pushrod) must agree closely; the wishbone legs also carry
    the lateral force each tire holds from the settle (the two cars' track
    changes differ by the links' stretch), which differs by some newtons."""
    from fst_drake.events.registry import get_event
    from fst_drake.events.runner import simulate
    from fst_drake.events.scenario import load_scenario
    from fst_drake.vehicle.vehicle import load_vehicle

    _, compliant = static_run
    sc = load_scenario(SCENARIOS / "static.yaml", ["compliant_links=false"])
    rigid = simulate(sc, load_vehicle())
    rigid.results = get_event("static").results(rigid)
    a = compliant.results["link_forces_N"]
    b = rigid.results["link_forces_N"]
    for name, fa in a.items():
        if "pushrod" in name or "rod" in name:
            assert b[name] == pytest.approx(fa, rel=0.01, abs=3.0), name
        else:
            assert b[name] == pytest.approx(fa, abs=25.0), name


def test_a_settle_still_moving_at_the_end_is_diverged_not_ok():
    """Issue 13 item 8: status ``ok`` with ``settled: false`` was a settle that did not settle."""
    from types import SimpleNamespace

    import numpy as np

    from fst_drake.events import static
    from fst_drake.events.static import StaticDef

    sc = SimpleNamespace(static=StaticDef(settle_speed_tol=1e-3, min_time=1.5), duration=4.0)
    layout = SimpleNamespace(nq=3, nv=3, wheel_spin_v={"fl": 5})
    stop = static.make_stop_condition(sc, SimpleNamespace(car=SimpleNamespace(layout=layout)))
    moving = np.array([0, 0, 0, 0.02, 0.0, 50.0])  # a body still at 0.02 m/s; the wheel's spin is ignored
    rest = np.array([0, 0, 0, 1e-4, 0.0, 50.0])
    assert stop(2.0, moving, None) is None
    status, reason = stop(4.0, moving, None)
    assert status == "diverged" and "did not settle within 4 s" in reason and "0.02" in reason
    assert stop(2.0, rest, None)[0] == "ok"
