"""The car's measured lateral limit: ``lateral_limit.yaml`` in the vehicle folder, written by a command.

``fst-drake measure-limit`` drives the multibody car round a few fixed radii
to its limit (the ``lateral_limit`` event, ISO 4138's steady-state circular
test taken to the limit) and writes, per radius, the speed at the limit, the
lateral acceleration the car held there and the computed envelope's at that
speed. The lap events and ``fst-drake lapsim`` scale the computed envelope's
lateral limit by ``measured / computed`` (interpolated in speed, held beyond
the measured speeds) when the file is of this car: it records a hash of the
car it measured (:func:`vehicle_hash`: every part as loaded, after any
``--set``, and the bytes of its tire files), and a car whose files changed
since gets the computed envelope, saying why.

The file is data the command writes, not a description to edit: measure again
after changing the car (or the simulator's model of it).
"""

from __future__ import annotations

import dataclasses as dc
import hashlib

from fst_drake.errors import InputError

FILE_NAME = "lateral_limit.yaml"
# The parts of a car whose content the measurement depends on (vehicle.yaml's files).
_PARTS = ("chassis", "front", "rear", "steering", "materials", "aero", "powertrain", "brakes")


@dc.dataclass
class LimitPoint:
    radius_m: float
    speed_mps: float  # the CG's speed at the limit
    lateral_limit_mps2: float  # the most the car held (v^2/r of its CG, over the event's window)
    computed_mps2: float  # the computed envelope's lateral limit at that speed

    @property
    def ratio(self) -> float:
        return self.lateral_limit_mps2 / self.computed_mps2


@dc.dataclass
class LateralLimit:
    vehicle_hash: str
    points: list[LimitPoint]
    method: str = ""
    measured: str = ""  # when, with which code, on which machine
    file: str = ""  # where it was read from


def vehicle_hash(vehicle) -> str:
    """SHA-256 of the car's content: every part's dataclass (by ``repr``, exact for floats) and its
    tire files' bytes. Not the simulator's code (a measurement is kept across code changes), nor two
    settings the events set themselves: the traction control (the events that launch from rest switch
    it on; it only cuts the drive of a wheel spinning up, which a steady turn at the limit does not
    have) and the accumulator's power limit (an endurance's energy strategy: the grip is the same; the
    FST 05e drew 9-38 kW at its limits on 8-50 m, so under a lower limit the fast radii's speeds are
    the power's, which the point mass does not model in a turn)."""
    import copy

    h = hashlib.sha256()
    parts = [getattr(vehicle, p) for p in _PARTS]
    pt = vehicle.powertrain
    if pt is not None:
        pt = copy.copy(pt)
        pt.traction_control = None
        if getattr(pt, "accumulator", None) is not None:
            pt.accumulator = copy.copy(pt.accumulator)
            pt.accumulator.power_limit_W = None
        parts[_PARTS.index("powertrain")] = pt
    h.update(repr(parts).encode())
    for axle in ("front", "rear"):
        try:
            h.update(hashlib.sha256(vehicle.tire_path(axle).read_bytes()).digest())
        except OSError:
            h.update(b"no tire file")
    return h.hexdigest()


def _number(data, key: str, file: str) -> float:
    v = data.get(key) if isinstance(data, dict) else None
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not v > 0:
        raise InputError(file, key, f"expected a positive number, got {v!r}")
    return float(v)


def parse(data, file: str) -> LateralLimit:
    """The file's content into a :class:`LateralLimit` (one line naming file and key on bad input)."""
    if not isinstance(data, dict):
        raise InputError(file, None, "expected a mapping (vehicle_hash, points, ...)")
    h = data.get("vehicle_hash")
    if not isinstance(h, str) or len(h) != 64:
        raise InputError(file, "vehicle_hash", f"expected a SHA-256 in hex, got {h!r}")
    rows = data.get("points")
    if not isinstance(rows, list) or not rows:
        raise InputError(file, "points", "expected a list of measured points")
    points = []
    for i, row in enumerate(rows):
        f = f"{file}: points[{i}]"
        points.append(
            LimitPoint(
                radius_m=_number(row, "radius_m", f),
                speed_mps=_number(row, "speed_mps", f),
                lateral_limit_mps2=_number(row, "lateral_limit_mps2", f),
                computed_mps2=_number(row, "computed_mps2", f),
            )
        )
    points.sort(key=lambda p: p.speed_mps)
    return LateralLimit(
        vehicle_hash=h,
        points=points,
        method=str(data.get("method", "")),
        measured=str(data.get("measured", "")),
        file=file,
    )


def read(folder) -> LateralLimit | None:
    """The vehicle folder's measured lateral limit, None without the file."""
    from pathlib import Path

    from fst_drake.vehicle.yaml_io import read_yaml

    path = Path(folder) / FILE_NAME
    if not path.is_file():
        return None
    return parse(read_yaml(path), str(path))


def render(ll: LateralLimit, header: str) -> str:
    """The file's text: a comment header, then the fields (plain YAML)."""
    lines = [f"# {line}" if line else "#" for line in header.splitlines()]
    lines.append(f"vehicle_hash: {ll.vehicle_hash}")
    lines.append(f"method: {_quote(ll.method)}")
    lines.append(f"measured: {_quote(ll.measured)}")
    lines.append("points:")
    for p in ll.points:
        lines.append(
            f"  - {{radius_m: {p.radius_m:.6g}, speed_mps: {p.speed_mps:.6g}, "
            f"lateral_limit_mps2: {p.lateral_limit_mps2:.6g}, computed_mps2: {p.computed_mps2:.6g}}}"
            f"   # {p.ratio:.4f} of the computed"
        )
    return "\n".join(lines) + "\n"


def _quote(s: str) -> str:
    return '"' + s.replace("\\", "\\\\").replace('"', '\\"') + '"'
