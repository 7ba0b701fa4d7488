"""The events, found by name: the one place the runner, viewer, sweep and benchmarks ask.

An event is the module ``fst_drake.events.<name>`` with a module-level ``EVENT``
(an :class:`~fst_drake.events.base.Event`); see :mod:`fst_drake.events.base`.
Looking one up imports only its module; listing them imports every module of
the package once.
"""

from __future__ import annotations

import dataclasses as dc
import functools
import importlib
import pkgutil

import fst_drake.events as _package
from fst_drake.events.base import Event


class UnknownEvent(LookupError):
    """No event of that name: the message lists the ones there are."""


@functools.cache
def event_names() -> tuple[str, ...]:
    """The names of every registered event, sorted."""
    names = []
    for info in pkgutil.iter_modules(_package.__path__):
        if info.ispkg or info.name.startswith("_"):
            continue
        module = importlib.import_module(f"{_package.__name__}.{info.name}")
        if isinstance(getattr(module, "EVENT", None), Event):
            names.append(info.name)
    return tuple(sorted(names))


def get_event(name: str) -> Event:
    """The event called ``name``; :class:`UnknownEvent` names the known ones."""
    if not isinstance(name, str) or not name.isidentifier():
        raise UnknownEvent(f"expected one of {', '.join(event_names())}, got {name!r}")
    try:
        module = importlib.import_module(f"{_package.__name__}.{name}")
    except ModuleNotFoundError as exc:
        if exc.name != f"{_package.__name__}.{name}":
            raise  # the event's module exists but something it imports does not
        raise UnknownEvent(f"expected one of {', '.join(event_names())}, got {name!r}") from None
    event = getattr(module, "EVENT", None)
    if not isinstance(event, Event):
        raise UnknownEvent(f"expected one of {', '.join(event_names())}, got {name!r}")
    if event.name != name:
        raise TypeError(f"{module.__name__}.EVENT.name is {event.name!r}; it must be the module's name {name!r}")
    if any(isinstance(f.type, str) for f in dc.fields(event.settings)):
        # Drake's YAML loader reads a dataclass's field types as written.
        raise TypeError(
            f"{module.__name__}: the fields of {event.settings.__name__} are annotated as text; "
            "declare it in a module without 'from __future__ import annotations'"
        )
    return event


def all_events() -> list[Event]:
    """Every registered event, by name."""
    return [get_event(n) for n in event_names()]
