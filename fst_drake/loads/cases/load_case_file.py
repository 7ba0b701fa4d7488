"""Schema of a named load-case file (``models/fst05e/load_cases.yaml``).

Each case is the car's steady acceleration in g and its speed (for the aero):

- ``ax_g``: longitudinal, positive forward (ISO 8855): braking is negative;
- ``ay_g``: lateral, positive to the left: a left-hand corner is positive;
- ``az_g``: the vertical load factor, 1 = the car's weight on flat ground,
  3 = a 3 g bump on all four wheels;
- ``speed_mps``: for drag and downforce;
- ``radius_m`` (optional): the steady turn's path radius (default ``v^2 / |ay|``);
- ``steer_deg`` (optional): the mean front road-wheel steer, if known; by default it is
  solved from the tires' balance (:class:`~fst_drake.loads.cases.quasi_static.SteadyTurnModel`);
- ``steering_wheel_deg`` (optional): the steering-wheel angle, if known (measured), + left. It does
  not change the steady turn's equations: it is the solve's starting point and so picks which of
  the turn's solutions is meant when a front axle can be before or past its peak lateral force at
  the same ax, ay, speed and radius.

``tire_limit`` caps each tire's horizontal force at its friction ellipse
(peak mu from the .tir file at that tire's load); a case the tires cannot carry
is then reported as limited rather than silently exceeded.
"""

# No ``from __future__ import annotations``: Drake's yaml_load_typed reads the
# dataclass field types and needs real types.

import dataclasses as dc
from pathlib import Path

from fst_drake.errors import InputError
from fst_drake.vehicle.yaml_io import load_typed, nonnegative, number, optional, read_yaml


@dc.dataclass
class LoadCaseDef:
    """One quasi-static load case."""

    description: str = optional("")
    ax_g: float = number(0.0, "g", "longitudinal acceleration, + forward", optional=True)
    ay_g: float = number(0.0, "g", "lateral acceleration, + left", optional=True)
    az_g: float = number(1.0, "g", "vertical load factor, 1 = weight", optional=True)
    speed_mps: float = nonnegative(0.0, "m/s", optional=True)
    tire_limit: bool = optional(True)
    radius_m: float = nonnegative(0.0, "m", optional=True)  # steady turn's path radius (0: v^2 / |ay|)
    steer_deg: float | None = optional(None)  # front road-wheel steer (mean); None: from the tires' balance
    steering_wheel_deg: float | None = optional(None)  # measured steering wheel: the solve's start (its branch)


@dc.dataclass
class LoadCasesFile:
    cases: dict[str, LoadCaseDef] = dc.field(default_factory=dict)


def load_cases(path: Path) -> dict[str, LoadCaseDef]:
    """Read and check a load-case file; the cases in file order."""
    path = Path(path)
    if not path.is_file():
        raise InputError(path, None, "load-case file not found")
    data = read_yaml(path)
    f = load_typed(path, LoadCasesFile, data=data)
    if not f.cases:
        raise InputError(path, "cases", "expected at least one named case")
    # The typed loader does not keep the file's order; the reports should.
    order = [str(k) for k in data["cases"]]
    f.cases = {k: f.cases[k] for k in order}
    for name, c in f.cases.items():
        if not c.az_g > 0.0:
            raise InputError(
                path, f"cases.{name}.az_g", f"expected a vertical load factor > 0 (1 = the car's weight), got {c.az_g}"
            )
        for key in ("ax_g", "ay_g"):
            if abs(getattr(c, key)) > 5.0:
                raise InputError(
                    path, f"cases.{name}.{key}", f"expected an acceleration in g (|a| < 5), got {getattr(c, key)}"
                )
        if not name.replace("_", "").replace("-", "").isalnum():
            raise InputError(path, f"cases.{name}", "expected a name of letters, digits, '_' or '-' (it names files)")
    return f.cases
