"""Write the project's own FS track layouts, autocross.yaml and endurance.yaml, as segment lists.

Run from the repository's root: ``python models/tracks/make_tracks.py``. The
layouts are drawn by hand to the FS rules' course limits (README.md here);
this script only does the arithmetic a hand layout needs: the endurance loop's
two closing straights (``FREE``) solved so the loop ends where it starts, and
the checks (straights, turn diameters, hairpins, slalom spacing, the lane not
touching itself) before the files are written.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[2]))
from fst_drake.tracks.segments import arcs_of, chain_end, track_from_segments  # noqa: E402

HERE = Path(__file__).resolve().parent
FREE = "FREE"

# FS rules (FSG handbook / FS rules D: autocross and endurance course): the limits checked below.
MAX_STRAIGHT_M = 80.0
TURN_DIAMETER_M = (23.0, 45.0)  # constant turns
MIN_HAIRPIN_OUTSIDE_DIAMETER_M = 9.0
SLALOM_SPACING_M = (7.5, 12.0)
MIN_WIDTH_M = 3.0

AUTOCROSS = {
    "name": "fst-drake autocross",
    "closed": False,
    "width_m": 4.0,
    "start": [0.0, 0.0, 0.0],
    "start_s_m": 6.0,  # the first 6 m are the staging area behind the start line
    "segments": [
        {"line": 56.0},
        {"arc": [12.0, 90.0]},
        {"line": 30.0},
        {"slalom": [5, 10.0, 9.0]},
        {"line": 20.0},
        {"arc": [15.0, -90.0]},
        {"line": 40.0},
        {"arc": [5.5, 180.0]},  # hairpin
        {"line": 60.0},
        {"arc": [20.0, 90.0]},
        {"line": 50.0},
        {"arc": [11.5, -90.0]},
        {"line": 25.0},
        {"arc": [15.0, 90.0]},
        {"line": 70.0},  # the finish 30 m before its end: room to stop
    ],
}

ENDURANCE = {
    "name": "fst-drake endurance",
    "closed": True,
    "width_m": 4.0,
    "start": [0.0, 0.0, 0.0],
    "segments": [
        {"line": FREE},
        {"arc": [18.0, 90.0]},
        {"line": 50.0},
        {"arc": [11.5, -90.0]},
        {"line": 30.0},
        {"arc": [6.0, 180.0]},  # hairpin
        {"line": 40.0},
        {"slalom": [5, 10.0, 9.0]},
        {"line": 20.0},
        {"arc": [15.0, 90.0]},
        {"line": FREE},
        {"arc": [12.0, 90.0]},
    ],
}


def solve_free(layout: dict) -> dict:
    """The two FREE straights' lengths that close the loop (the end displacement is linear in them)."""
    segs = layout["segments"]
    free = [i for i, s in enumerate(segs) if s.get("line") == FREE]
    if not free:
        return layout

    def end_with(lengths):
        trial = [dict(s) for s in segs]
        for i, L in zip(free, lengths):
            trial[i] = {"line": L}
        return chain_end(arcs_of({"segments": trial}, "layout"))[0]

    e0 = end_with([1.0, 1.0])
    J = np.column_stack([end_with([2.0, 1.0]) - e0, end_with([1.0, 2.0]) - e0])
    lengths = np.array([1.0, 1.0]) + np.linalg.solve(J, -e0)
    out = dict(layout)
    out["segments"] = [dict(s) for s in segs]
    for i, L in zip(free, lengths):
        out["segments"][i] = {"line": round(float(L), 4)}
    return out


def check_rules(layout: dict) -> None:
    w = layout["width_m"]
    assert w >= MIN_WIDTH_M, "narrower than the rules' minimum"
    for s in layout["segments"]:
        kind, v = next(iter(s.items()))
        if kind == "line":
            assert 0 < v <= MAX_STRAIGHT_M, f"straight of {v} m"
        elif kind == "arc":
            r, a = v
            if abs(a) >= 150.0:  # a hairpin
                assert 2 * (r + w / 2) >= MIN_HAIRPIN_OUTSIDE_DIAMETER_M, f"hairpin {v}"
            else:
                assert TURN_DIAMETER_M[0] <= 2 * r <= TURN_DIAMETER_M[1], f"constant turn {v}"
        elif kind == "slalom":
            assert SLALOM_SPACING_M[0] <= v[1] <= SLALOM_SPACING_M[1], f"slalom {v}"


def write(layout: dict, path: Path, comment: str) -> None:
    import yaml

    check_rules(layout)
    track = track_from_segments(layout, str(path))  # checks closure and clearance
    text = yaml.safe_dump(layout, sort_keys=False, default_flow_style=None)
    path.write_text(
        f"# {comment}\n# Written by models/tracks/make_tracks.py (see README.md); "
        f"{track.length:.1f} m of centre line.\n" + text
    )
    print(f"{path.name}: {track.length:.1f} m, {len(track.cones_left) + len(track.cones_right)} edge cones")


if __name__ == "__main__":
    ac = dict(AUTOCROSS)
    L = sum(chain_length for chain_length, _ in arcs_of(ac, "autocross"))
    ac["finish_s_m"] = round(L - 30.0, 3)
    write(ac, HERE / "autocross.yaml", "FS autocross layout of the project's own making, open, standing start.")
    write(
        solve_free(ENDURANCE),
        HERE / "endurance.yaml",
        "FS endurance layout of the project's own making, a closed loop driven with flying laps.",
    )
