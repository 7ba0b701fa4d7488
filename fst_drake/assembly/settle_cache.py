"""The settled car on disk: computed once, reused by every later command.

A dynamic event starts from the car settled on its tires (``events/initial.py``),
a simulation of a few seconds of its own. Its result depends only on the car's
content, the settle's settings and the code that simulates it, so it is stored
under a hash of exactly those:

- the resolved vehicle (every part's dataclass, by ``repr``: exact for floats)
  and the bytes of its tire files;
- the settle settings (link setting, time step, friction scale, the static
  event's tolerances and duration);
- the source of every module of the package that can take part in a settle
  (everything but the command line, the viewer, the K&C rig and the sweeps),
  and the Drake and numpy versions: a code change makes a new key.

Where: ``$FST_DRAKE_CACHE_DIR`` if set (``off`` turns the disk cache off), else
``$XDG_CACHE_HOME/fst-drake``, else ``~/.cache/fst-drake``; one ``.npz`` per key
under ``settle/``. An entry that cannot be read, or whose stored key, size or
values are wrong, is ignored (and rewritten by the caller); writes go to a
temporary file renamed into place, so a reader never sees half an entry.
"""

from __future__ import annotations

import hashlib
import os
import tempfile
from pathlib import Path

import numpy as np

ENV_DIR = "FST_DRAKE_CACHE_DIR"

_PACKAGE = Path(__file__).resolve().parents[1]
# Package folders no settle runs through.
_NOT_IN_A_SETTLE = ("cli", "viewer", "kc", "sweep", "loads")

_source_digest: str | None = None


def cache_dir() -> Path | None:
    """The settle cache's folder, or None when the disk cache is off."""
    env = os.environ.get(ENV_DIR)
    if env is not None:
        return None if env.strip().lower() in ("", "off", "none", "0") else Path(env) / "settle"
    base = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(base) / "fst-drake" / "settle"


def source_digest() -> str:
    """SHA-256 of the package's sources that can affect a settle (computed once per process)."""
    global _source_digest
    if _source_digest is None:
        h = hashlib.sha256()
        for p in sorted(_PACKAGE.rglob("*.py")):
            rel = p.relative_to(_PACKAGE)
            if rel.parts[0] in _NOT_IN_A_SETTLE:
                continue
            h.update(str(rel).encode() + b"\0" + p.read_bytes() + b"\0")
        _source_digest = h.hexdigest()
    return _source_digest


def _versions() -> str:
    import importlib.metadata as md

    out = [f"numpy {np.__version__}"]
    try:
        out.append(f"drake {md.version('drake')}")
    except md.PackageNotFoundError:  # a source build of Drake: its own version string
        import pydrake

        out.append(f"drake {getattr(pydrake, '__version__', '?')}")
    return ", ".join(out)


def settle_key(vehicle, settings: dict) -> str:
    """The cache key (hex SHA-256) of a settle of ``vehicle`` with ``settings``."""
    h = hashlib.sha256()
    parts = ("chassis", "front", "rear", "steering", "materials", "aero", "powertrain", "brakes")
    h.update(repr([getattr(vehicle, p) for p in parts]).encode())
    for axle in ("front", "rear"):
        try:
            h.update(hashlib.sha256(vehicle.tire_path(axle).read_bytes()).digest())
        except OSError:  # the settle itself will report the missing file
            h.update(b"no tire file")
    h.update(repr(sorted(settings.items())).encode())
    h.update(source_digest().encode())
    h.update(_versions().encode())
    return h.hexdigest()


def entry_path(key: str) -> Path | None:
    folder = cache_dir()
    return None if folder is None else folder / f"{key}.npz"


def load(key: str, size: int | None = None) -> np.ndarray | None:
    """The stored state for ``key`` (a vector of finite numbers, ``size`` of them if given), or None."""
    path = entry_path(key)
    if path is None or not path.is_file():
        return None
    try:
        with np.load(path, allow_pickle=False) as f:
            stored_key = str(f["key"])
            x = np.array(f["x"], float)
    except Exception:  # noqa: BLE001 (a damaged or foreign file: not a cache entry)
        return None
    if stored_key != key or x.ndim != 1 or (size is not None and len(x) != size) or not np.all(np.isfinite(x)):
        return None
    return x


def store(key: str, x: np.ndarray) -> Path | None:
    """Write the entry for ``key``; None (and nothing written) when the cache is off or not writable."""
    path = entry_path(key)
    if path is None:
        return None
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(prefix=f".{key[:12]}-", suffix=".npz", dir=path.parent)
        try:
            with os.fdopen(fd, "wb") as f:
                np.savez(f, key=np.array(key), x=np.asarray(x, float))
            os.replace(tmp, path)
        except BaseException:
            Path(tmp).unlink(missing_ok=True)
            raise
    except OSError:  # a read-only or full disk: the run goes on uncached
        return None
    return path
