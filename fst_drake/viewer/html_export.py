"""A replay as one self-contained HTML page: mail it, open it, no server needed.

Meshcat's ``StaticHtml()`` writes the viewer's JavaScript, every object and the
animation into a single page; its playback panel (play, pause, scrub, speed)
works offline. The page is about 2.2 MB of viewer plus the animation, so the
replay's frame rate is what keeps it small.
"""

from __future__ import annotations

import os
from pathlib import Path

from fst_drake.events.run_folder import RunFolder
from fst_drake.viewer.replay import DEFAULT_FPS, Replay, record_replay
from fst_drake.viewer.server import start_meshcat


def write_html(html: str, out: Path) -> int:
    """Write the page atomically (a half-written page would open as a blank one); returns bytes."""
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = out.with_name(out.name + ".partial")
    data = html.encode("utf-8")
    tmp.write_bytes(data)
    os.replace(tmp, out)
    return len(data)


def export_html(run_path: Path, out: Path, fps: float = DEFAULT_FPS, follow: bool = True) -> tuple[int, Replay]:
    """Record the run folder's replay on a private localhost Meshcat and save it as ``out``.

    Returns the page's size in bytes and the replay. The Meshcat is only a
    recorder here; it is dropped when the caller drops the replay.
    """
    run = RunFolder(run_path)
    meshcat = start_meshcat("localhost", quiet=True)
    replay = record_replay(meshcat, run, fps=fps, follow=follow)
    size = write_html(meshcat.StaticHtml(), out)
    return size, replay
