"""``fst-drake run SCENARIO --view``: watch the car in Meshcat while it is simulated.

The run command creates the Meshcat here and hands it to
:func:`fst_drake.events.runner.run_scenario`, whose car diagram adds Drake's
``MeshcatVisualizer``: the plant's bodies move as the simulation steps. The
event's layout is drawn on the ground before the run starts. When the run
folder is written the same page turns into its replay (links coloured by
force, tire force arrows, CG trail, playback controls) and stays served until
Ctrl-C.

The links, coilovers, ARBs, tire arrows and the CG trail are drawn live too,
by :mod:`fst_drake.viewer.live_overlay`, the system the command passes to
``run_scenario(..., extra=live_overlay_extra(meshcat))``.
"""

from __future__ import annotations

import sys
from pathlib import Path

from pydrake.geometry import Meshcat

from fst_drake.viewer.layout import draw_layout
from fst_drake.viewer.options import DEFAULT_HOST
from fst_drake.viewer.server import serve_until_interrupted, start_meshcat, wait_for_browser, web_url

# When run from a terminal, give the person a moment to open the page before
# the car starts moving (a short run is over in a few seconds).
BROWSER_WAIT_S = 15.0
# The car is staged at the origin: look at it from behind and to its right.
LIVE_CAMERA = ([-3.2, -3.6, 2.2], [-0.8, 0.0, 0.3])  # camera, target (m, world)


def open_live_view(
    scenario_path: Path,
    overrides: list[str],
    host: str = DEFAULT_HOST,
    port: int | None = None,
    wait_s: float | None = None,
) -> Meshcat:
    """Start Meshcat, print its URL, draw the scenario's layout; returns the Meshcat for run_scenario.

    ``wait_s`` (default: BROWSER_WAIT_S on a terminal, 0 otherwise) waits for a
    browser to connect before returning.
    """
    meshcat = start_meshcat(host, port, quiet=True)  # the URL is printed below
    print(f"meshcat: {web_url(meshcat, host)}", flush=True)
    from fst_drake.events.registry import get_event
    from fst_drake.events.scenario import load_scenario

    scenario = load_scenario(scenario_path, overrides)  # the same settings the run simulates
    draw_layout(meshcat, get_event(scenario.event).layout(scenario.settings))
    meshcat.SetCameraPose(*LIVE_CAMERA)
    if wait_s is None:
        wait_s = BROWSER_WAIT_S if sys.stdin.isatty() and sys.stdout.isatty() else 0.0
    if wait_s > 0 and meshcat.GetNumActiveConnections() == 0:
        print(f"open it in a browser; the run starts when one connects (or in {wait_s:.0f} s)", flush=True)
        wait_for_browser(meshcat, wait_s)
    return meshcat


def show_finished_run(meshcat: Meshcat, folder: Path, serve: bool = True):
    """Replace the live scene by the run folder's replay and, with ``serve``, keep serving until Ctrl-C."""
    from fst_drake.events.run_folder import RunFolder
    from fst_drake.viewer.replay import record_replay

    replay = record_replay(meshcat, RunFolder(folder))
    print(f"meshcat: the replay of {folder} is at {meshcat.web_url()}", flush=True)
    if serve:
        serve_until_interrupted(meshcat)
    return replay
