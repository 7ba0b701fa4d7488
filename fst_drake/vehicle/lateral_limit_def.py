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

import dataclasses as dc
import hashlib

from fst_drake.errors import InputError
from fst_drake.vehicle.yaml_io import optional, positive

FILE_NAME = "lateral_limit.yaml"
# The parts of a car whose content the measurement depends on (vehicle.yaml's files).
_PARTS = ("chassis", "front", "rear", "steering", "materials", "aero", "powertrain", "brakes")


# The file's schema (no ``from __future__ import annotations`` here: Drake's YAML loader reads the types).
@dc.dataclass
class LimitPoint:
    radius_m: float = positive(unit="m")
    speed_mps: float = positive(unit="m/s", doc="the CG's speed at the limit")
    lateral_limit_mps2: float = positive(unit="m/s^2", doc="the most the car held: v^2/r of its CG, over a window")
    computed_mps2: float = positive(unit="m/s^2", doc="the computed envelope's lateral limit at that speed")

    @property
    def ratio(self) -> float:
        return self.lateral_limit_mps2 / self.computed_mps2


@dc.dataclass
class LateralLimit:
    vehicle_hash: str = ""
    points: list[LimitPoint] = dc.field(default_factory=list)
    method: str = optional("")
    measured: str = optional("")  # when, with which code, on which machine
    file: str = optional("")  # where it was read from (not in the file)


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


def parse(data, file: str) -> LateralLimit:
    """The file's content into a :class:`LateralLimit` (one line naming file and key on bad input)."""
    from pathlib import Path

    from fst_drake.vehicle.yaml_io import load_typed

    if isinstance(data, dict) and "file" in data:
        raise InputError(file, "file", "unknown key (the file's own name is not written in it)")
    ll = load_typed(Path(file), LateralLimit, data=data, display=file)
    if len(ll.vehicle_hash) != 64:
        raise InputError(file, "vehicle_hash", f"expected a SHA-256 in hex, got {ll.vehicle_hash!r}")
    if not ll.points:
        raise InputError(file, "points", "expected a list of measured points")
    ll.points.sort(key=lambda p: p.speed_mps)
    ll.file = file
    return ll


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
