"""Link envelopes and the greedy set cover of the governing instants, on made-up runs;
and the run-folder commands on a short skid pad."""

from __future__ import annotations

import csv
import tempfile
from pathlib import Path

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

    def iter_columns(self, names, rows=7):
        # Chunks as a run folder gives them, of a few samples: every chunk boundary a case can cross.
        for k in range(0, len(self.time), rows):
            yield {c: self.channels[c][k : k + rows] for c in names}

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


def _whole(runs, cover: float, min_force_N: float):
    """The extremes and the greedy cover over whole arrays at once (the loads analysis before it read runs
    in chunks), for the chunked one to equal."""
    forces = [np.column_stack([r.channels[c] for c in LINK_COLUMNS]) for r in runs]
    ext = {}
    for j, ch in enumerate(LINK_COLUMNS):
        best = {"tension": None, "compression": None}
        for r, F in enumerate(forces):
            k_max, k_min = int(np.nanargmax(F[:, j])), int(np.nanargmin(F[:, j]))
            if F[k_max, j] > 0 and (best["tension"] is None or F[k_max, j] > best["tension"][0]):
                best["tension"] = (F[k_max, j], r, k_max)
            if F[k_min, j] < 0 and (best["compression"] is None or F[k_min, j] < best["compression"][0]):
                best["compression"] = (F[k_min, j], r, k_min)
        ext[ch] = best
    targets = [(ch, v[0]) for ch, d in ext.items() for v in d.values() if v is not None and abs(v[0]) >= min_force_N]
    col = {ch: j for j, ch in enumerate(LINK_COLUMNS)}
    utils = [np.nan_to_num(np.column_stack([F[:, col[ch]] / f for ch, f in targets]), nan=0.0) for F in forces]
    remaining, cases = np.ones(len(targets), bool), []
    while remaining.any():
        best = None
        for r, u in enumerate(utils):
            m = u >= cover
            score = (m & remaining).sum(axis=1) + (np.clip(u, 0, 1) * remaining).sum(axis=1) / (len(targets) + 1.0)
            k = int(np.argmax(score))
            if best is None or score[k] > best[0]:
                best = (score[k], r, k, m[k])
        cases.append((best[1], best[2]))
        remaining &= ~best[3]
    return ext, cases


def test_read_in_chunks_the_extremes_and_cases_are_those_of_the_whole_arrays():
    rng = np.random.default_rng(7)
    # A steady stretch (many instants within 95 % of the extremes: near-ties everywhere) and spikes.
    a = 800.0 + rng.normal(0.0, 30.0, (300, 24)) * rng.choice([1.0, -1.0], 24)
    b = rng.uniform(-900.0, 900.0, (230, 24))
    b[117, 5] = 2500.0  # a lone extreme on a chunk boundary (7 x 16 + 5), and a NaN stretch
    a[40:60, 3] = np.nan
    runs = [FakeRun("A", a), FakeRun("B", b)]
    for cover in (0.95, 0.8, 1.0):
        ext, cases = _whole(runs, cover, 100.0)
        got_ext = link_extremes(runs)
        for ch, d in ext.items():
            for kind, v in d.items():
                e = got_ext[ch][kind]
                assert (e is None) == (v is None) and (e is None or (e.force_N, e.run, e.sample) == v), (ch, kind)
        got = governing_cases(runs, got_ext, cover=cover, min_force_N=100.0)
        assert [(c.run, c.sample) for c in got] == cases, cover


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


def _long_run_folder(folder, n: int):
    """A run folder's timeseries.csv and states.npz of n samples (link forces, filler channels), in the
    format the runner writes, without a simulation."""
    import json

    from fst_drake.events import run_folder
    from fst_drake.output import write_columns

    folder.mkdir()
    t = np.arange(n) * 0.005
    rng = np.random.default_rng(n)
    ch = {"time_s": t}
    for j, c in enumerate(LINK_COLUMNS):
        ch[c] = 1000.0 * np.sin(0.3 * t + j) + rng.normal(0.0, 5.0, n)
    for j in range(30):  # wider rows, as a real run's (about 180 channels)
        ch[f"other_{j}_m"] = rng.normal(0.0, 1.0, n)
    write_columns(folder / "timeseries.csv", ch)
    np.savez_compressed(folder / "states.npz", time_s=t, x=rng.normal(0.0, 1.0, (n, 90)), nq=47, nv=43)
    (folder / "summary.json").write_text(json.dumps({"format_version": run_folder.FORMAT_VERSION, "status": "ok"}))
    return run_folder.RunFolder(folder)


def _traced_peak(fn) -> int:
    import tracemalloc

    tracemalloc.start()
    try:
        fn()
        return tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()


def test_the_load_analysis_reads_a_long_run_in_bounded_memory(tmp_path):
    from fst_drake.loads.runs.envelopes import spool

    def analyse(run):
        def go():
            with tempfile.TemporaryDirectory() as tmp:
                forces = spool([run], Path(tmp))
                ext = link_extremes([run], forces)
                cases = governing_cases([run], ext, forces=forces)
            ks = [c.sample for c in cases] + [e.sample for d in ext.values() for e in d.values() if e]
            rows, states = run.rows_at(ks), run.states_at(ks)
            assert len(rows) == len(set(ks)) and all(len(s) == 90 for s in states.values())
            assert not {"channels", "_npz"} & set(run.__dict__)  # never the whole run

        return go

    # Many chunks of text (fst_drake.events.run_folder.CHUNK_ROWS) in each.
    short = _long_run_folder(tmp_path / "short", 1000)
    long = _long_run_folder(tmp_path / "long", 3000)
    p_short, p_long = _traced_peak(analyse(short)), _traced_peak(analyse(long))
    # Three times the samples, the same peak (a chunk of text and its numbers) ...
    assert p_long < 1.3 * p_short, (p_short, p_long)
    # ... where reading the runs whole grows with them.
    w_short = _traced_peak(lambda: short.channels)
    w_long = _traced_peak(lambda: long.channels)
    assert w_long > 2.5 * w_short and w_long > 3 * p_long, (w_short, w_long, p_long)
