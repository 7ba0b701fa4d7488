"""Link envelopes and the greedy set cover of the governing instants, on made-up runs;
and the run-folder commands on a short skid pad."""

from __future__ import annotations

import csv

import numpy as np
import pytest

from fst_drake.cli.main import main
from fst_drake.loads.runs.envelopes import LINK_COLUMNS, governing_cases, link_extremes


class FakeRun:
    """The part of a RunFolder the envelopes read."""

    def __init__(self, name: str, forces: np.ndarray):
        self.name = name
        self.channels = {ch: forces[:, j] for j, ch in enumerate(LINK_COLUMNS)}
        self.channels["time_s"] = np.arange(len(forces)) * 0.01

    def has(self, ch: str) -> bool:
        return ch in self.channels

    @property
    def time(self):
        return self.channels["time_s"]


def _runs():
    rng = np.random.default_rng(1)
    a = rng.uniform(-100.0, 100.0, (50, 24))
    b = rng.uniform(-100.0, 100.0, (40, 24))
    # Instant 10 of run A: every front link at its largest tension; instant 30 of run B: every rear
    # link at its largest compression; instant 20 of run A nearly so (96 %) for the rear ones too.
    a[10, :12] = 1000.0
    b[30, 12:] = -2000.0
    a[20, 12:] = -1920.0
    # One link's largest compression on its own, elsewhere.
    b[5, 0] = -700.0
    return [FakeRun("A", a), FakeRun("B", b)]


def test_extremes_and_their_instants():
    ext = link_extremes(_runs())
    e = ext[LINK_COLUMNS[0]]
    assert e["tension"].force_N == 1000.0 and (e["tension"].run, e["tension"].sample) == (0, 10)
    assert e["compression"].force_N == -700.0 and (e["compression"].run, e["compression"].sample) == (1, 5)
    assert ext[LINK_COLUMNS[20]]["compression"].force_N == -2000.0


def test_greedy_cover_takes_the_instants_that_envelope_many_links():
    runs = _runs()
    ext = link_extremes(runs)
    cases = governing_cases(runs, ext, cover=0.95, min_force_N=500.0)
    # The front tensions at A/10, the rear compressions at B/30 (or A/20, within 95 %),
    # and the one lone compression at B/5: three instants cover all 25 big extremes.
    assert len(cases) == 3
    covered = {(e.link, e.kind) for c in cases for e in c.covers}
    big = {(ch, k) for ch, d in ext.items() for k, e in d.items() if e is not None and abs(e.force_N) >= 500.0}
    assert covered == big and len(big) == 25
    assert (cases[0].run, cases[0].sample) == (0, 10) or len(cases[0].covers) == 12
    # Asking for the exact extremes: the rear ones must come from B/30 itself.
    exact = governing_cases(runs, ext, cover=1.0, min_force_N=500.0)
    assert any((c.run, c.sample) == (1, 30) and len(c.covers) == 12 for c in exact)


@pytest.mark.slow
def test_loads_and_compare_commands_on_a_run_folder(skidpad_run, tmp_path, capsys):
    folder, run, _, _ = skidpad_run
    out = tmp_path / "loads"
    assert main(["loads", str(folder), "--out", str(out)]) == 0
    text = capsys.readouterr().out
    assert "governing case" in text and "buckling safety factor" in text
    with (out / "load_cases.csv").open() as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == 24
    # Each extreme is the run's own: the largest tension of a link is its channel's maximum.
    for r in rows:
        col = run.channels[r["link"]]
        if r["tension_N"] and float(r["tension_N"]) > 0:
            assert float(r["tension_N"]) == pytest.approx(float(np.max(col)), rel=1e-6)
            assert r["tension_run"] == folder.name
    with (out / "governing_cases.csv").open() as f:
        cases = list(csv.DictReader(f))
    assert cases
    for c in cases:
        hp = out / f"case_{c['case']}.csv"
        assert hp.is_file()
        with hp.open() as f:
            pts = list(csv.DictReader(f))
        # 24 links x 2 ends + 4 tires + 4 x (2 coilover ends, 2 drop-link ends, 1 pivot).
        assert len(pts) == 24 * 2 + 4 + 4 * 5
        # A link's two ends receive equal and opposite forces.
        links = [p for p in pts if p["point"] in ("inboard", "outboard")]
        for a, b in zip(links[0::2], links[1::2]):
            assert float(a["Fx_N"]) == pytest.approx(-float(b["Fx_N"]), abs=1e-6)
    for corner in ("fl", "fr", "rl", "rr"):
        assert (out / "plots" / f"envelope_{corner}.png").is_file()
    # A run against itself: no difference anywhere.
    cmp = tmp_path / "cmp"
    assert main(["compare", str(folder), str(folder), "--out", str(cmp), "--by", "distance", "--no-plots"]) == 0
    with (cmp / "comparison_summary.csv").open() as f:
        summary = list(csv.DictReader(f))
    assert summary and all(float(r["max_abs_diff"]) < 1e-9 for r in summary)
    assert main(["compare", str(folder), str(tmp_path), "--out", str(tmp_path / "bad")]) == 2
