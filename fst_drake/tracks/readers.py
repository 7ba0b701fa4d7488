"""Track files into :class:`~fst_drake.tracks.track.Track`, the format found from the file's content.

Formats (:func:`detect`):

- ``tum``: the TUM racetrack-database CSV, ``# x_m,y_m,w_tr_right_m,w_tr_left_m``
  (a closed centre line with the widths to each edge);
- ``cone_csv``: the FSDS / eufs_sim cone CSV, ``tag,x,y,direction,x_variance,
  y_variance,xy_covariance``, header optional; blue = left edge, yellow =
  right, orange and big_orange = timing; ``car_start`` a start pose;
- ``fssim``: AMZ fssim's YAML, ``cones_left``, ``cones_right``,
  ``cones_orange``, ``cones_orange_big``, ``tk_device``,
  ``starting_pose_front_wing`` (the lists in driving order, the first cone
  repeated at the end to close the loop);
- ``pacsim``: PacSim's YAML, ``track: {left, right, time_keeping, unknown,
  lanesFirstWithLastConnected, start}``, each cone ``{position, class}``;
- ``usm_arcs``: USM-Lap's JSON, ``shape`` a list of ``{length, curvature}``
  arcs (left positive), no widths (the FS minimum, 3 m, is taken);
- ``segments``: the project's own YAML of lines, arcs and slaloms
  (:mod:`fst_drake.tracks.segments`).

Cones of a colour a format does not define are ignored, with a count on
stderr. Errors are :class:`~fst_drake.errors.InputError` naming the file and
the row.
"""

from __future__ import annotations

import json
import math
import sys
from pathlib import Path

import numpy as np
import yaml

from fst_drake.errors import InputError
from fst_drake.tracks.centreline import ConeMap, centre_line
from fst_drake.tracks.track import Track
from fst_drake.vehicle.yaml_io import _FLOAT_12

# Cone maps run to thousands of lines: libyaml's safe loader when there is one,
# reading 1e5 as a number as the project's loader does.
_Base = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


class _TrackLoader(_Base):  # type: ignore[misc, valid-type]
    pass


_TrackLoader.add_implicit_resolver("tag:yaml.org,2002:float", _FLOAT_12, list("-+0123456789"))


def parse_yaml(text: str):
    """Parse YAML safely (no tag constructs Python objects)."""
    return yaml.load(text, Loader=_TrackLoader)


CONE_CSV_TAGS = {"blue": "left", "yellow": "right", "orange": "timing", "big_orange": "timing"}
# USM-Lap files give no width: the FS rules' minimum track width, m.
USM_WIDTH_M = 3.0


def _warn_ignored(file: str, counts: dict[str, int]) -> None:
    if counts:
        what = ", ".join(f"{n} {c}" for c, n in sorted(counts.items()))
        print(
            f"fst-drake: {file}: ignored cones of a colour that marks no edge or timing line: {what}", file=sys.stderr
        )


def detect(path: Path, text: str) -> tuple[str, object]:
    """The format of a track file from its content (see the module docstring) and the parsed
    YAML if it is YAML; InputError if none fits."""
    head = text.lstrip()
    first = head.splitlines()[0].strip() if head else ""
    if first.startswith("#") and "x_m" in first and "w_tr_right_m" in first:
        return "tum", None
    if head.startswith("{"):
        return "usm_arcs", None
    cols = first.split(",")
    if len(cols) >= 3 and (
        cols[0].strip() == "tag"
        or cols[0].strip() in CONE_CSV_TAGS
        or cols[0].strip() in ("car_start", "midpoint", "unknown")
    ):
        return "cone_csv", None
    try:
        data = parse_yaml(text)
    except yaml.YAMLError:
        data = None
    if isinstance(data, dict):
        if "cones_left" in data or "cones_right" in data:
            return "fssim", data
        if isinstance(data.get("track"), dict) and ("left" in data["track"] or "right" in data["track"]):
            return "pacsim", data
        if "segments" in data:
            return "segments", data
    raise InputError(
        path,
        None,
        "expected a track file (TUM centre-line CSV, FSDS/eufs cone CSV, fssim or "
        "PacSim cone YAML, USM-Lap arcs JSON, or fst-drake segments YAML), got none of these",
    )


def read_track(path: str | Path) -> Track:
    """Read any supported track file (the format from its content)."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise InputError(path, None, "file not found") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise InputError(path, None, f"cannot be read ({exc})") from None
    fmt, data = detect(path, text)
    reader = {
        "tum": read_tum,
        "cone_csv": read_cone_csv,
        "fssim": read_fssim,
        "pacsim": read_pacsim,
        "usm_arcs": read_usm,
        "segments": _read_segments,
    }[fmt]
    track = reader(path, text if data is None else data)
    track.source = str(path)
    if not track.name:
        track.name = path.stem
    return track


def _read_segments(path: Path, data) -> Track:
    from fst_drake.tracks.segments import track_from_segments

    return track_from_segments(data, str(path))


def _float_row(cols: list[str], n: int, file: Path, row: int, what: str, line: str = "") -> list[float]:
    got = line or ",".join(cols)
    try:
        vals = [float(c) for c in cols[:n]]
    except ValueError:
        raise InputError(file, f"row {row}", f"expected {what}, got {got!r}") from None
    if len(vals) < n or not all(math.isfinite(v) for v in vals):
        raise InputError(file, f"row {row}", f"expected {what}, got {got!r}")
    return vals


def read_tum(path: Path, text: str) -> Track:
    rows = []
    for i, line in enumerate(text.splitlines(), start=1):
        line = line.strip()
        if not line or line.startswith("#"):
            continue
        x, y, wr, wl = _float_row(line.split(","), 4, path, i, "x_m, y_m, w_tr_right_m, w_tr_left_m numbers")
        if wr <= 0 or wl <= 0:
            raise InputError(path, f"row {i}", f"expected positive widths, got {wr:g} and {wl:g} m")
        rows.append((x, y, wr, wl))
    if len(rows) < 3:
        raise InputError(path, None, f"expected at least 3 centre-line points, got {len(rows)}")
    a = np.array(rows)
    if np.hypot(*(a[-1, :2] - a[0, :2])) < 1e-6:
        a = a[:-1]
    return Track(name=path.stem, centre=a[:, :2], width_left=a[:, 3], width_right=a[:, 2], closed=True)


def read_cone_csv(path: Path, text: str) -> Track:
    left, right, timing, ll, rl = [], [], [], [], []
    start = None
    ignored: dict[str, int] = {}
    for i, line in enumerate(text.splitlines(), start=1):
        cols = [c.strip() for c in line.split(",")]
        if not line.strip() or cols[0] == "tag":
            continue
        x, y = _float_row(cols[1:], 2, path, i, "tag,x,y,... with numbers for x and y", line.strip())
        tag = cols[0]
        if tag == "car_start":
            start = (x, y)
            continue
        where = CONE_CSV_TAGS.get(tag)
        if where == "left":
            left.append((x, y))
            ll.append(f"row {i}")
        elif where == "right":
            right.append((x, y))
            rl.append(f"row {i}")
        elif where == "timing":
            timing.append((x, y))
        else:
            ignored[tag] = ignored.get(tag, 0) + 1
    _warn_ignored(str(path), ignored)
    cm = ConeMap(str(path), left, right, timing, ll, rl, ordered=False, start_xy=start)
    return centre_line(cm, name=path.stem)


def _xy_list(data, key: str, path: Path) -> list[tuple[float, float]]:
    v = data.get(key) or []
    out = []
    for i, p in enumerate(v):
        if not isinstance(p, (list, tuple)) or len(p) < 2 or not all(isinstance(c, (int, float)) for c in p[:2]):
            raise InputError(path, f"{key}[{i}]", f"expected [x, y] in metres, got {p!r}")
        out.append((float(p[0]), float(p[1])))
    return out


def read_fssim(path: Path, data) -> Track:
    left = _xy_list(data, "cones_left", path)
    right = _xy_list(data, "cones_right", path)
    timing = (
        _xy_list(data, "cones_orange_big", path)
        + _xy_list(data, "cones_orange", path)
        + _xy_list(data, "tk_device", path)
    )
    known = {"cones_left", "cones_right", "cones_orange_big", "cones_orange", "tk_device", "starting_pose_front_wing"}
    ignored = {k: len(v) for k, v in data.items() if k.startswith("cones_") and k not in known and v}
    _warn_ignored(str(path), ignored)
    pose = data.get("starting_pose_front_wing")
    start = (float(pose[0]), float(pose[1])) if isinstance(pose, list) and len(pose) >= 2 else None
    cm = ConeMap(
        str(path),
        left,
        right,
        timing,
        [f"cones_left[{i}]" for i in range(len(left))],
        [f"cones_right[{i}]" for i in range(len(right))],
        ordered=True,
        start_xy=start,
    )
    return centre_line(cm, name=path.stem)


PACSIM_EDGE = {"blue", "yellow", "small-orange"}
PACSIM_TIMING = {"big-orange", "timekeeping"}


def read_pacsim(path: Path, data) -> Track:
    tr = data["track"]
    out: dict[str, list] = {"left": [], "right": []}
    labels: dict[str, list] = {"left": [], "right": []}
    timing: list = []
    ignored: dict[str, int] = {}
    for lane in ("left", "right", "time_keeping", "unknown"):
        for i, cone in enumerate(tr.get(lane) or []):
            key = f"track.{lane}[{i}]"
            if not isinstance(cone, dict) or not isinstance(cone.get("position"), list) or len(cone["position"]) < 2:
                raise InputError(path, key, f"expected {{position: [x, y, z], class: ...}}, got {cone!r}")
            xy = (float(cone["position"][0]), float(cone["position"][1]))
            cls = str(cone.get("class", "unknown"))
            if cls in PACSIM_TIMING or lane == "time_keeping":
                timing.append(xy)
            elif lane in ("left", "right") and cls in PACSIM_EDGE:
                out[lane].append(xy)
                labels[lane].append(key)
            else:
                ignored[cls] = ignored.get(cls, 0) + 1
    _warn_ignored(str(path), ignored)
    closed = tr.get("lanesFirstWithLastConnected")
    start = tr.get("start", {}).get("position") if isinstance(tr.get("start"), dict) else None
    cm = ConeMap(
        str(path),
        out["left"],
        out["right"],
        timing,
        labels["left"],
        labels["right"],
        ordered=True,
        closed=None if closed is None else bool(closed),
        start_xy=(float(start[0]), float(start[1])) if start else None,
    )
    return centre_line(cm, name=path.stem)


def read_usm(path: Path, text: str) -> Track:
    try:
        data = json.loads(text)
    except json.JSONDecodeError as exc:
        raise InputError(path, f"line {exc.lineno}", f"expected JSON, got {exc.msg}") from None
    if not isinstance(data, dict) or not isinstance(data.get("shape"), list):
        raise InputError(
            path,
            "shape",
            "expected a USM-Lap track: a list of {length, curvature} arcs, got none "
            "(a competition file holds times, not a track)",
        )
    arcs = []
    for i, a in enumerate(data["shape"]):
        try:
            arcs.append((float(a["length"]), float(a["curvature"])))
        except (KeyError, TypeError, ValueError):
            raise InputError(path, f"shape[{i}]", f"expected {{length, curvature}}, got {a!r}") from None
    if len(arcs) < 1:
        raise InputError(path, "shape", "expected at least one arc, got none")
    closed = data.get("configuration") == "closed"
    pts, kap = integrate_arcs(np.array(arcs), closed)
    w = np.full(len(pts), 0.5 * USM_WIDTH_M)
    track = Track(name=str(data.get("print_name", path.stem)), centre=pts, width_left=w, width_right=w, closed=closed)
    return track


def integrate_arcs(arcs: np.ndarray, closed: bool, spacing_m: float = 0.5) -> tuple[np.ndarray, np.ndarray]:
    """Points of a chain of arcs (length, curvature, left positive) from (0, 0) heading +x.

    A closed chain that does not close as given (USM-Lap's FSG 2012 autocross
    turns -295 deg, not -360) is closed as USM-Lap closes it: the heading error
    spread over the arcs in proportion to |curvature| x length, then the
    position gap spread linearly along the length.
    """
    L, k = arcs[:, 0].copy(), arcs[:, 1].copy()
    if closed:
        turn = float(np.sum(L * k))
        target = 2 * math.pi * round(turn / (2 * math.pi)) if abs(turn) > math.pi else 0.0
        w = np.abs(k) * L
        if w.sum() > 0:
            k = k + (target - turn) * (w / w.sum()) / np.where(L > 0, L, 1.0)
    # Sub-steps of each arc at about spacing_m, heading integrated exactly.
    n = np.maximum(np.ceil(L / spacing_m).astype(int), 1)
    ds = np.repeat(L / n, n)
    kk = np.repeat(k, n)
    psi0 = np.concatenate([[0.0], np.cumsum(ds * kk)])
    psi_mid = psi0[:-1] + 0.5 * ds * kk
    # chord of an arc of length ds: ds sinc(k ds / 2)
    chord = ds * np.sinc(kk * ds / (2 * math.pi))
    steps = np.column_stack([chord * np.cos(psi_mid), chord * np.sin(psi_mid)])
    pts = np.vstack([[0.0, 0.0], np.cumsum(steps, axis=0)])
    kap = np.concatenate([kk, kk[-1:]])
    if closed:
        gap = pts[-1] - pts[0]
        s = np.concatenate([[0.0], np.cumsum(ds)])
        pts = pts - gap[None] * (s / s[-1])[:, None]
        pts, kap = pts[:-1], kap[:-1]
    return pts, kap
