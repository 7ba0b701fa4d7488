"""The run folder: written once by the runner, read by every analysis, the viewer and the sweep.

A run folder holds

- ``summary.json``: ``format_version``, the status and its reason, the event,
  its results, the plant step, whether the links were compliant, the times
  (simulation and whole command), package versions and input hashes;
- ``timeseries.csv``: every channel against ``time_s``, one row per sample;
- ``states.npz``: the plant state [q, v] at the same instants (what a replay
  or a load analysis needs to pose every body as simulated);
- ``scenario.yaml`` and ``vehicle/``: the scenario and the car as used
  (overrides applied), so the car rebuilt from the folder is the one simulated;
- ``plots/``.

It is written as ``NAME.partial`` and renamed to ``NAME`` when complete, or to
``NAME.interrupted`` when the user stopped the run: a folder under its plain
name is always whole. A run that diverged is whole but cut short (status
``diverged``); analyses refuse incomplete runs unless asked
(:meth:`RunFolder.require_complete`). An existing folder is never overwritten.
"""

from __future__ import annotations

import hashlib
import itertools
import json
import platform
import zipfile
from collections.abc import Iterable, Iterator
from functools import cached_property
from pathlib import Path
from typing import Any

import numpy as np

from fst_drake.errors import InputError
from fst_drake.output import begin_folder, check_writable, default_output, read_columns, write_columns, write_json

# 2: summary.json carries format_version and command_time_s; the car in
# vehicle/ is always the car as used (overrides applied).
FORMAT_VERSION = 2
PARTIAL_SUFFIX = ".partial"
INTERRUPTED_SUFFIX = ".interrupted"
# Statuses of runs that did not get to the end of their event.
INCOMPLETE_STATUSES = ("interrupted", "diverged")
# Rows of timeseries.csv parsed at a time by the chunked readers (RunFolder.iter_columns): a few MB.
CHUNK_ROWS = 500


# ----------------------------------------------------------------------------
# Writing.


def default_folder(scenario_path: Path) -> Path:
    """``runs/<scenario>-<date>-<time>`` in the working directory."""
    return default_output(Path(scenario_path).stem)


def check_can_create(out: Path) -> None:
    """Refuse an ``out`` that exists or whose parent cannot be written, before any work starts."""
    out = Path(out)
    for final in (out, out.with_name(out.name + INTERRUPTED_SUFFIX)):
        if final.exists():
            raise InputError(final, None, "already exists; choose another --out (a run folder is never overwritten)")
    check_writable(out)


def begin(out: Path) -> Path:
    """Create ``out.partial`` (removing a stale one) and return it."""
    check_can_create(out)
    return begin_folder(out, "run folder")


def finish(partial: Path, out: Path, status: str) -> Path:
    """Rename the written ``partial`` to its final name: ``out``, or ``out.interrupted``."""
    out = Path(out)
    final = out.with_name(out.name + INTERRUPTED_SUFFIX) if status == "interrupted" else out
    Path(partial).rename(final)
    return final


def hash_file(path: Path) -> str:
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def package_versions() -> dict[str, str]:
    import importlib.metadata as md

    out = {"python": platform.python_version()}
    for pkg in ("fst-drake", "drake", "numpy", "pyyaml", "matplotlib"):
        try:
            out[pkg] = md.version(pkg)
        except md.PackageNotFoundError:
            pass
    return out


def write_data(
    folder: Path,
    scenario,
    vehicle,
    times: np.ndarray,
    channels: dict[str, np.ndarray],
    states: np.ndarray,
    nq: int,
    nv: int,
) -> None:
    """The run's data: channels, states at the sample instants, the scenario and car as used."""
    from pydrake.common.yaml import yaml_dump_typed

    from fst_drake.vehicle.vehicle import write_resolved_vehicle

    folder = Path(folder)
    write_columns(folder / "timeseries.csv", channels)
    np.savez_compressed(
        folder / "states.npz", time_s=np.asarray(times, float), x=np.asarray(states, float), nq=nq, nv=nv
    )
    (folder / "scenario.yaml").write_text(yaml_dump_typed(scenario))
    write_resolved_vehicle(vehicle, folder / "vehicle")


def write_summary(folder: Path, summary: dict[str, Any]) -> None:
    """``summary.json``, with the format version first."""
    write_json(Path(folder) / "summary.json", {"format_version": FORMAT_VERSION, **summary})


def input_hashes(scenario_path: Path, vehicle) -> dict[str, str]:
    """SHA-256 of the scenario file and of every file of the vehicle folder."""
    inputs = {str(scenario_path): hash_file(scenario_path)}
    for p in sorted(vehicle.folder.rglob("*")):
        if p.is_file():
            inputs[str(p.relative_to(vehicle.folder.parent))] = hash_file(p)
    return inputs


# ----------------------------------------------------------------------------
# Reading.


def _parse_rows(lines: list[str], path: Path, ncol: int) -> np.ndarray:
    """Rows of a ``timeseries.csv`` as ``read_columns`` parses them (the same numbers), (n, ncol)."""
    try:
        data = np.genfromtxt(lines, delimiter=",", ndmin=2, dtype=float, missing_values="", filling_values=np.nan)
    except ValueError as exc:
        raise InputError(path, None, f"expected comma-separated numbers under a header row ({exc})") from None
    if data.shape[1] != ncol:
        raise InputError(path, None, f"expected {ncol} columns in every row, got {data.shape[1]}")
    return data


def _skip(f, nbytes: int, piece: int = 1 << 22) -> None:
    """Read past ``nbytes`` of a (compressed, not seekable at cost) stream, a few MB at a time."""
    while nbytes > 0:
        got = len(f.read(min(piece, nbytes)))
        if not got:
            break
        nbytes -= got


def read_timeseries(path: Path) -> dict[str, np.ndarray]:
    """Columns of a ``timeseries.csv`` by name (header row starting with ``time_s``)."""
    path = Path(path)
    if not path.is_file():
        raise InputError(path, None, "file not found (not a run folder?)")
    try:
        header, data = read_columns(path)
    except ValueError as exc:
        raise InputError(path, None, f"expected comma-separated numbers under a header row ({exc})") from None
    if not header or header[0] != "time_s":
        raise InputError(path, None, "expected a header row starting with time_s")
    if data.shape[1] != len(header):
        raise InputError(path, None, f"expected {len(header)} columns in every row, got {data.shape[1]}")
    return {name: data[:, j] for j, name in enumerate(header)}


class RunFolder:
    """One run folder, read lazily; every consumer reads runs through this class."""

    def __init__(self, path: Path | str):
        self.path = Path(path)
        if self.path.name.endswith(PARTIAL_SUFFIX):
            raise InputError(
                self.path, None, "not a finished run folder: still being written, or its run was killed (.partial)"
            )
        if not self.path.is_dir():
            raise InputError(self.path, None, "expected a run folder (made by fst-drake run)")
        p = self.path / "summary.json"
        try:
            summary = json.loads(p.read_text())
        except FileNotFoundError:
            raise InputError(self.path, "summary.json", "missing: not a run folder made by fst-drake run") from None
        except (OSError, ValueError) as exc:
            raise InputError(p, None, f"cannot be read as JSON ({exc})") from None
        if not isinstance(summary, dict):
            raise InputError(p, None, "expected a JSON object")
        version = summary.get("format_version")
        if version != FORMAT_VERSION:
            seen = "none (written before format versions)" if version is None else repr(version)
            raise InputError(
                p,
                "format_version",
                f"expected {FORMAT_VERSION}, got {seen}: run the scenario again with this version of fst-drake",
            )
        self.summary: dict[str, Any] = summary

    # --- what the summary says ---

    @property
    def name(self) -> str:
        return self.path.name

    @property
    def status(self) -> str:
        return str(self.summary.get("status", ""))

    @property
    def event(self) -> str:
        return str(self.summary.get("event", ""))

    @property
    def complete(self) -> bool:
        return self.status not in INCOMPLETE_STATUSES

    @property
    def compliant(self) -> bool:
        return bool(self.summary["compliant_links"])

    @property
    def time_step(self) -> float:
        return float(self.summary["time_step_s"])

    @property
    def results(self) -> dict[str, Any]:
        return self.summary.get("results") or {}

    def require_complete(self, allow_incomplete: bool = False) -> None:
        """Refuse a run that did not reach the end of its event, unless ``allow_incomplete``."""
        if not self.complete and not allow_incomplete:
            reason = self.summary.get("reason") or ""
            raise InputError(
                self.path,
                "status",
                f"the run is {self.status}{f' ({reason})' if reason else ''}; "
                "its last samples are not a result (--allow-incomplete to use it)",
            )

    def require_car(self, what: str) -> None:
        """Refuse a run of an event without the multibody car (the QSS lap) for ``what`` needs the car."""
        from fst_drake.events.registry import event_names, get_event

        if self.event in event_names() and not get_event(self.event).multibody:
            raise InputError(
                self.path,
                "event",
                f"a {self.event} run is the point-mass lap, without the multibody car: it has nothing to {what}",
            )

    # --- the data ---

    @cached_property
    def channels(self) -> dict[str, np.ndarray]:
        return read_timeseries(self.path / "timeseries.csv")

    @property
    def time(self) -> np.ndarray:
        return self.channels["time_s"]

    @cached_property
    def header(self) -> list[str]:
        """The channel names (``timeseries.csv``'s first row), read without the data."""
        if "channels" in self.__dict__:
            return list(self.channels)
        p = self.path / "timeseries.csv"
        if not p.is_file():
            raise InputError(p, None, "file not found (not a run folder?)")
        with p.open() as f:
            header = f.readline().strip().split(",")
        if not header or header[0] != "time_s":
            raise InputError(p, None, "expected a header row starting with time_s")
        return header

    def has(self, name: str) -> bool:
        return name in self.header

    def iter_columns(self, names: list[str], rows: int = CHUNK_ROWS) -> Iterator[dict[str, np.ndarray]]:
        """The named channels in chunks of ``rows`` samples, in order: a long run read a chunk at a time
        (the numbers of :attr:`channels`, which holds every channel of every sample at once)."""
        missing = [n for n in names if not self.has(n)]
        if missing:
            raise InputError(self.path / "timeseries.csv", None, f"no channel {missing[0]}")
        if "channels" in self.__dict__:  # read already
            n = len(self.time)
            for k in range(0, n, rows):
                yield {c: self.channels[c][k : k + rows] for c in names}
            return
        p = self.path / "timeseries.csv"
        header = self.header
        cols = [header.index(c) for c in names]
        with p.open() as f:
            f.readline()
            while lines := list(itertools.islice(f, rows)):
                data = _parse_rows(lines, p, len(header))
                yield {c: data[:, j] for c, j in zip(names, cols)}

    def rows_at(self, samples: Iterable[int]) -> dict[int, dict[str, float]]:
        """Every channel at each of the samples ``samples``, in one pass over the file."""
        want = sorted({int(k) for k in samples})
        out: dict[int, dict[str, float]] = {}
        if not want:
            return out
        base, i = 0, 0
        for chunk in self.iter_columns(self.header):
            n = len(chunk["time_s"])
            while i < len(want) and want[i] < base + n:
                k = want[i] - base
                out[want[i]] = {name: float(col[k]) for name, col in chunk.items()}
                i += 1
            base += n
            if i == len(want):
                break
        if i < len(want):
            raise InputError(self.path / "timeseries.csv", None, f"expected a sample {want[i]}, got {base} samples")
        return out

    def states_at(self, samples: Iterable[int]) -> dict[int, np.ndarray]:
        """The plant state [q, v] at each of the samples ``samples``, read from ``states.npz`` a row at a
        time (the numbers of :attr:`states`, which loads every sample's state at once)."""
        want = sorted({int(k) for k in samples})
        if not want:
            return {}
        if "_npz" in self.__dict__:
            return {k: self.states[k] for k in want}
        p = self.path / "states.npz"
        if not p.is_file():
            raise InputError(self.path, "states.npz", "missing: the run folder has no plant states")
        try:
            with zipfile.ZipFile(p) as z, z.open("x.npy") as f:
                version = np.lib.format.read_magic(f)
                read_header = (
                    np.lib.format.read_array_header_1_0 if version == (1, 0) else np.lib.format.read_array_header_2_0
                )
                shape, fortran, dtype = read_header(f)
                if fortran or len(shape) != 2:
                    return {k: self.states[k] for k in want}  # not row-major: the whole array
                width = shape[1] * dtype.itemsize
                out, at = {}, 0
                for k in want:
                    if k >= shape[0]:
                        raise InputError(p, "x", f"expected a state at sample {k}, got {shape[0]} states")
                    _skip(f, width * (k - at))
                    out[k] = np.frombuffer(f.read(width), dtype=dtype).astype(float)
                    at = k + 1
            nq, nv = self._dims
        except KeyError as exc:
            raise InputError(p, str(exc).strip("'\""), "missing from the saved states") from None
        except (OSError, ValueError, zipfile.BadZipFile) as exc:
            raise InputError(p, None, f"cannot be read ({exc})") from None
        if shape[1] != nq + nv:
            raise InputError(p, "x", f"expected rows of nq + nv = {nq + nv} numbers, got {shape}")
        return out

    def row(self, k: int) -> dict[str, float]:
        """Every channel at sample ``k``."""
        return {name: float(col[k]) for name, col in self.channels.items()}

    @cached_property
    def _npz(self) -> dict[str, Any]:
        p = self.path / "states.npz"
        if not p.is_file():
            raise InputError(self.path, "states.npz", "missing: the run folder has no plant states")
        try:
            with np.load(p) as z:
                out = {
                    "time_s": np.asarray(z["time_s"], float),
                    "x": np.asarray(z["x"], float),
                    "nq": int(z["nq"]),
                    "nv": int(z["nv"]),
                }
        except KeyError as exc:
            raise InputError(p, str(exc).strip("'\""), "missing from the saved states") from None
        except (OSError, ValueError) as exc:
            raise InputError(p, None, f"cannot be read ({exc})") from None
        x = out["x"]
        if x.ndim != 2 or x.shape[1] != out["nq"] + out["nv"]:
            raise InputError(p, "x", f"expected rows of nq + nv = {out['nq'] + out['nv']} numbers, got {x.shape}")
        if len(x) != len(self.time) or not np.allclose(out["time_s"], self.time, rtol=0.0, atol=1e-6):
            raise InputError(
                p, "x", f"expected {len(self.time)} states at the instants of timeseries.csv, got {len(x)}"
            )
        return out

    @property
    def states(self) -> np.ndarray:
        """Plant state [q, v] at each sample, (n, nq + nv)."""
        return self._npz["x"]

    @cached_property
    def _dims(self) -> tuple[int, int]:
        """(nq, nv) of the saved states, read without the states themselves."""
        if "_npz" in self.__dict__:
            return self._npz["nq"], self._npz["nv"]
        p = self.path / "states.npz"
        if not p.is_file():
            raise InputError(self.path, "states.npz", "missing: the run folder has no plant states")
        try:
            with np.load(p) as z:  # an npz member is read when asked for: these two are one number each
                return int(z["nq"]), int(z["nv"])
        except KeyError as exc:
            raise InputError(p, str(exc).strip("'\""), "missing from the saved states") from None
        except (OSError, ValueError) as exc:
            raise InputError(p, None, f"cannot be read ({exc})") from None

    @property
    def nq(self) -> int:
        return self._dims[0]

    @property
    def nv(self) -> int:
        return self._dims[1]

    def positions(self, i: int) -> np.ndarray:
        """The plant's generalized positions q at sample ``i``."""
        return self.states[i, : self.nq]

    @cached_property
    def scenario(self):
        """The scenario as the run used it (``scenario.yaml``), typed as its event declares."""
        from fst_drake.events.scenario import parse_scenario
        from fst_drake.vehicle.yaml_io import read_yaml

        p = self.path / "scenario.yaml"
        return parse_scenario(read_yaml(p), str(p))

    def layout(self):
        """What was on the ground in this run (its event's layout, from its own settings)."""
        from fst_drake.events.registry import get_event

        return get_event(self.event).layout(self.scenario.settings)

    @cached_property
    def vehicle(self):
        """The car as the run used it (``vehicle/``)."""
        from fst_drake.vehicle.vehicle import load_vehicle

        vdir = self.path / "vehicle"
        if not vdir.is_dir():
            raise InputError(self.path, "vehicle", "missing: the run folder has no copy of its vehicle")
        return load_vehicle(vdir)

    @cached_property
    def car(self):
        """The plant of the run's car (same vehicle, link setting and step), for posing its states."""
        from pydrake.systems.framework import DiagramBuilder

        from fst_drake.plant.builder import build_car

        car = build_car(
            DiagramBuilder(), self.vehicle, time_step=self.time_step, compliant=self.compliant, visuals=False
        )
        if car.layout.nq != self.nq or car.layout.nv != self.nv:
            raise InputError(
                self.path,
                "states.npz",
                f"expected states of the car in vehicle/ (nq = "
                f"{car.layout.nq}, nv = {car.layout.nv}), got nq = "
                f"{self.nq}, nv = {self.nv}",
            )
        return car
