"""What a sweep is: its ``--vary`` specs and the definition stored in ``sweep.json``.

A definition is everything that decides which points a sweep runs and what each
point computes: the scenario, the vehicle, the fixed ``--set`` overrides, the
varied keys and their ranges, the design (grid or ``--sample N`` Latin
hypercube with its seed), and the content hashes of the scenario and vehicle
files. Two definitions that differ in any of these are different sweeps, and a
restart into a folder holding another sweep is refused (see ``folder``).
"""

from __future__ import annotations

import hashlib
import math
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

from fst_drake.errors import InputError

# Significant digits of a varied value, in --set text and in sweep.csv. Twelve
# drops linspace's float noise (0.7000000000000001 -> 0.7) yet keeps far more
# resolution than any physical parameter needs; the run sees exactly the value
# the table shows.
VALUE_DIGITS = 12


def format_value(x: float) -> str:
    """A varied value as ``--set`` text: ``400`` (read as a whole number), ``0.7``, ``1.5e-05``."""
    return f"{x:.{VALUE_DIGITS}g}"


def round_value(x: float) -> float:
    """The value a point's run actually receives (its ``--set`` text read back)."""
    return float(format_value(x))


@dataclass(frozen=True)
class VarySpec:
    """One ``--vary KEY=START:STOP[:N]``: a key any ``--set`` accepts and its range.

    ``n`` is the number of grid values (``linspace(start, stop, n)``); it is
    ``None`` for a Latin hypercube, whose sample count is ``--sample``.
    """

    key: str
    start: float
    stop: float
    n: int | None = None

    def text(self) -> str:
        tail = f":{self.n}" if self.n is not None else ""
        return f"{self.key}={format_value(self.start)}:{format_value(self.stop)}{tail}"


def parse_vary(item: str, sampled: bool) -> VarySpec:
    """Parse ``KEY=START:STOP:N`` (a grid) or ``KEY=START:STOP`` (with ``--sample``)."""
    if "=" not in item:
        raise InputError("--vary", item, "expected KEY=START:STOP:N")
    key, _, rng = item.partition("=")
    key = key.strip()
    if not key:
        raise InputError("--vary", item, "expected KEY=START:STOP:N (the key is missing)")
    parts = [p.strip() for p in rng.split(":")]
    want = "KEY=START:STOP (with --sample, the sample count is --sample)" if sampled else "KEY=START:STOP:N"
    if len(parts) != (2 if sampled else 3):
        raise InputError("--vary", item, f"expected {want}")
    try:
        start, stop = float(parts[0]), float(parts[1])
    except ValueError:
        raise InputError("--vary", item, f"expected numbers for START and STOP ({want})") from None
    if not (math.isfinite(start) and math.isfinite(stop)):
        raise InputError("--vary", item, "expected finite numbers for START and STOP")
    if start == stop:
        raise InputError("--vary", item, "expected START and STOP to differ (use --set for a fixed value)")
    n = None
    if not sampled:
        try:
            n = int(parts[2])
        except ValueError:
            raise InputError("--vary", item, f"expected a whole number N of values, got {parts[2]!r}") from None
        if n < 2:
            raise InputError("--vary", item, f"expected N >= 2 values (use --set for a fixed value), got {n}")
    return VarySpec(key=key, start=start, stop=stop, n=n)


def _hash_inputs(scenario: Path, vehicle: Path) -> dict[str, str]:
    """SHA-256 of the scenario file and of the vehicle folder (names and contents).

    Part of the definition so a restart after someone edited a vehicle file does
    not mix results of two different cars in one table.
    """
    veh = hashlib.sha256()
    for p in sorted(vehicle.rglob("*")):
        if p.is_file():
            veh.update(str(p.relative_to(vehicle)).encode() + b"\0")
            veh.update(hashlib.sha256(p.read_bytes()).digest())
    return {"scenario": hashlib.sha256(scenario.read_bytes()).hexdigest(), "vehicle": veh.hexdigest()}


@dataclass
class SweepDefinition:
    """The identity of a sweep; stored in ``sweep.json`` and compared on restart."""

    scenario: str
    vehicle: str
    vary: list[VarySpec]
    sample: int | None = None
    seed: int | None = None
    overrides: list[str] = field(default_factory=list)
    inputs_sha256: dict[str, str] = field(default_factory=dict)

    @classmethod
    def build(
        cls, scenario: Path, vehicle: Path | None, vary: list[str], sample: int | None, seed: int, overrides: list[str]
    ) -> SweepDefinition:
        """Check the command-line pieces and make a definition with absolute paths.

        Paths are resolved so that the same sweep started from another working
        directory (or on a worker with the same shared file system) is the same.
        """
        from fst_drake.vehicle.vehicle import DEFAULT_VEHICLE_DIR

        scenario = Path(scenario)
        if not scenario.is_file():
            raise InputError(scenario, None, "scenario file not found")
        vdir = Path(vehicle) if vehicle is not None else DEFAULT_VEHICLE_DIR
        if not (vdir / "vehicle.yaml").is_file():
            raise InputError(vdir, None, "expected a vehicle folder containing vehicle.yaml")
        if not vary:
            raise InputError("--vary", None, "expected at least one --vary KEY=START:STOP:N")
        if sample is not None and sample < 1:
            raise InputError("--sample", str(sample), "expected a number of points >= 1")
        specs = [parse_vary(v, sampled=sample is not None) for v in vary]
        keys = [s.key for s in specs]
        dup = sorted({k for k in keys if keys.count(k) > 1})
        if dup:
            raise InputError("--vary", dup[0], "is varied twice")
        for o in overrides:
            if "=" not in o:
                raise InputError("--set", o, "expected KEY=VALUE")
            if o.split("=", 1)[0].strip() in keys:
                raise InputError("--set", o.split("=", 1)[0].strip(), "is also varied (--vary); give it once")
        return cls(
            scenario=str(scenario.resolve()),
            vehicle=str(vdir.resolve()),
            vary=specs,
            sample=sample,
            seed=seed if sample is not None else None,
            overrides=list(overrides),
            inputs_sha256=_hash_inputs(scenario.resolve(), vdir.resolve()),
        )

    @property
    def keys(self) -> list[str]:
        return [s.key for s in self.vary]

    def to_json(self) -> dict[str, Any]:
        d = asdict(self)
        d["vary"] = [asdict(s) for s in self.vary]
        return d

    @classmethod
    def from_json(cls, d: dict[str, Any]) -> SweepDefinition:
        return cls(
            scenario=d["scenario"],
            vehicle=d["vehicle"],
            vary=[VarySpec(**s) for s in d["vary"]],
            sample=d.get("sample"),
            seed=d.get("seed"),
            overrides=list(d.get("overrides", [])),
            inputs_sha256=dict(d.get("inputs_sha256", {})),
        )

    def differences(self, other: SweepDefinition) -> list[str]:
        """What differs, as short phrases naming this sweep's value and the other's."""
        out = []
        if self.scenario != other.scenario:
            out.append(f"scenario {self.scenario} here, {other.scenario} there")
        if self.vehicle != other.vehicle:
            out.append(f"vehicle {self.vehicle} here, {other.vehicle} there")
        if self.vary != other.vary:
            here = " ".join(s.text() for s in self.vary)
            there = " ".join(s.text() for s in other.vary)
            out.append(f"--vary {here} here, {there} there")
        if self.sample != other.sample:
            out.append(f"--sample {self.sample} here, {other.sample} there")
        if self.seed != other.seed:
            out.append(f"--seed {self.seed} here, {other.seed} there")
        if self.overrides != other.overrides:
            out.append(
                f"--set {' '.join(self.overrides) or '(none)'} here, {' '.join(other.overrides) or '(none)'} there"
            )
        for what in ("scenario", "vehicle"):
            if self.inputs_sha256.get(what) != other.inputs_sha256.get(what):
                out.append(f"the {what} files changed since that sweep started")
        return out
