"""Time spent in each Python system's callbacks during a real run (benchmark use only).

:func:`instrument` wraps ``LeafSystem``'s ``Declare*OutputPort`` and
``Declare*UpdateEvent`` methods so that every callback a system declares after
the call is timed; the time is *exclusive* (a callback that evaluates another
system's output, e.g. the drive reaction reading the motor torques, does not
count that system's time twice). The clock is this process's CPU time, so time
the process spent waiting for a core shared with other work is not counted. A
wrapped call costs about a microsecond, about 1 % of a plant step. Call it before the diagram is built and after
every pydrake module the process will use is imported (``import pydrake.all``):
pybind11 refuses to register a module's overloads on a patched class.
"""

from __future__ import annotations

import time
from collections import defaultdict

_TOTALS: dict[int, float] = defaultdict(float)
_CALLS: dict[int, int] = defaultdict(int)
_SYSTEMS: dict[int, object] = {}
_STACK: list[float] = []  # child time accumulated per open frame
_INSTALLED = False

_METHODS = (
    "DeclareVectorOutputPort",
    "DeclareAbstractOutputPort",
    "DeclarePeriodicDiscreteUpdateEvent",
    "DeclareInitializationDiscreteUpdateEvent",
    "DeclarePeriodicUnrestrictedUpdateEvent",
    "DeclarePeriodicPublishEvent",
    "DeclareForcedDiscreteUpdateEvent",
)


def _timed(system, fn):
    key = id(system)
    _SYSTEMS[key] = system
    clock = time.process_time  # CPU time: robust on a machine shared with other work

    def wrapper(*args):
        _STACK.append(0.0)
        t0 = clock()
        try:
            return fn(*args)
        finally:
            dt = clock() - t0
            child = _STACK.pop()
            _TOTALS[key] += dt - child
            _CALLS[key] += 1
            if _STACK:
                _STACK[-1] += dt

    return wrapper


def instrument() -> None:
    """Make every Python system declared from now on time its callbacks."""
    global _INSTALLED
    if _INSTALLED:
        return
    from pydrake.systems.framework import LeafSystem

    for name in _METHODS:
        original = getattr(LeafSystem, name, None)
        if original is None:
            continue

        def patched(self, *args, __original=original, **kwargs):
            # The calc / update callable is the last positional argument that is a
            # plain Python function or bound method (allocators come before it).
            args = list(args)
            for i in range(len(args) - 1, -1, -1):
                a = args[i]
                if callable(a) and (hasattr(a, "__code__") or hasattr(a, "__func__")):
                    args[i] = _timed(self, a)
                    break
            return __original(self, *args, **kwargs)

        setattr(LeafSystem, name, patched)
    _INSTALLED = True


def reset() -> None:
    """Forget the times so far (call just before the timed part of a run)."""
    _TOTALS.clear()
    _CALLS.clear()


def totals() -> dict[str, float]:
    """Exclusive seconds per system name since the last :func:`reset`, largest first."""
    out: dict[str, float] = defaultdict(float)
    for key, t in _TOTALS.items():
        system = _SYSTEMS[key]
        name = system.get_name()
        if not name or "@" in name:  # Drake's default name: the class and an address
            name = type(system).__name__
        out[name] += t
    return dict(sorted(out.items(), key=lambda kv: -kv[1]))
