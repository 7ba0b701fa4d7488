"""Sweep plots: one PNG per numeric result, a heat map for two parameters, text and failed rows left out."""

from __future__ import annotations

import pytest

from fst_drake.sweep.plots import numeric_result_columns, plot_sweep

KEYS = ["a", "b"]


def _rows():
    rows = []
    for i, (a, b) in enumerate([(0.0, 10.0), (0.0, 20.0), (1.0, 10.0), (1.0, 20.0)]):
        rows.append(
            {
                "point": f"p{i:04d}",
                "status": "ok",
                "reason": "",
                "wall_time_s": 1.0,
                "sim_time_s": 0.3,
                "worker": "w",
                "a": a,
                "b": b,
                "lap_s": str(5.0 + a + b / 10),
                "settled": "True",
                "load_N": 1e-14 * i,
                "ay_g": 1.2 + 0.01 * i,
                "error": "",
            }
        )
    rows[3].update(status="diverged", error="results incomplete: no laps")
    rows.append({"point": "p0004", "status": "failed", "reason": "bad input", "a": 2.0, "b": 10.0})
    return rows


def test_numeric_columns_skip_text_and_parameters():
    assert numeric_result_columns(_rows(), KEYS) == ["lap_s", "settled", "load_N", "ay_g"]


@pytest.mark.slow
def test_a_grid_and_a_sample_of_two_parameters_each_give_a_png_per_result(tmp_path):
    for is_grid in (True, False):
        files = plot_sweep(_rows(), KEYS, tmp_path / str(is_grid), is_grid=is_grid)
        # Constant results (settled everywhere, a load 1e-14 N off zero) are not plotted (issue 13 item 14).
        assert sorted(f.name for f in files) == ["ay_g.png", "lap_s.png"]
        assert all(f.stat().st_size > 1000 for f in files)
        import matplotlib.image as mpimg

        h, w = mpimg.imread(files[0]).shape[:2]
        assert w >= 1000 and h >= 400  # three panels, readable: not 320 x 260 thumbnails
    assert plot_sweep(_rows()[-1:], KEYS, tmp_path / "none", is_grid=True) == []


def test_labels_carry_the_units_of_the_names():
    from fst_drake.sweep.plots import label

    assert label("mean_lap_s") == "mean lap [s]"
    assert label("understeer_gradient_deg_per_g") == "understeer gradient [deg/g]"
    assert label("vehicle.front.hardpoints.x_m") == "vehicle.front.hardpoints.x [m]"
    assert label("wheel_loads_N.fl_Fz_N") == "wheel_loads_N.fl Fz [N]"
    assert label("vehicle.front.anti_roll_bar.rate") == "vehicle.front.anti_roll_bar.rate"
