"""Headless Chromium for the viewer's tests: a screenshot of a page, and what is in it.

Debian's ``chromium`` renders WebGL in software (SwiftShader) with no display.
A Meshcat page animates forever, so the page is given a small budget of
virtual time (enough to load the scene and run the first frames) and a hard
wall-clock timeout.
"""

from __future__ import annotations

import contextlib
import http.server
import os
import shutil
import signal
import subprocess
import tempfile
import threading
import time
from pathlib import Path

import numpy as np

CHROMIUM_CANDIDATES = ("/usr/bin/chromium", "chromium", "chromium-browser", "google-chrome")
# Small enough for software WebGL on a busy 2-core machine, big enough to see the car.
WINDOW = (960, 600)


def find_chromium() -> str | None:
    for name in CHROMIUM_CANDIDATES:
        path = shutil.which(name)
        if path:
            return path
    return None


def screenshot(url: str, out: Path, budget_ms: int | None = 600, timeout_s: float = 120.0) -> Path:
    """Load ``url`` in headless Chromium and save a PNG of the window; raises if none was written.

    ``budget_ms`` is virtual time for a page that loads everything itself (an
    exported HTML file). A page fed over a websocket (a live Meshcat) never
    lets virtual time run out; pass None and let the page's own load event
    decide when the shot is taken (see :func:`delayed_page`). ``timeout_s`` only guards
    against a hung browser: software WebGL on a loaded 2-core machine (the suite runs on two
    workers) has taken over 45 s to render the exported file.
    """
    chromium = find_chromium()
    if chromium is None:
        raise RuntimeError("chromium not found")
    out = Path(out)
    with tempfile.TemporaryDirectory(prefix="fst-chromium-") as profile:
        cmd = [
            chromium,
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--disable-quic",
            "--no-first-run",
            "--disable-background-networking",
            "--disable-component-update",
            "--disable-sync",
            "--disable-dev-shm-usage",
            f"--user-data-dir={profile}",
            f"--window-size={WINDOW[0]},{WINDOW[1]}",
            # WebGL without a GPU: SwiftShader through ANGLE.
            "--enable-unsafe-swiftshader",
            "--use-angle=swiftshader",
            f"--screenshot={out}",
        ]
        cmd += (
            [f"--virtual-time-budget={budget_ms}"] if budget_ms is not None else [f"--timeout={int(timeout_s * 500)}"]
        )
        # Its own process group, so a hung browser and its helpers end together.
        proc = subprocess.Popen(
            cmd + [url], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, start_new_session=True
        )
        try:
            _, err = proc.communicate(timeout=timeout_s)
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.communicate()
            raise RuntimeError(f"chromium did not finish within {timeout_s:.0f} s") from None
    if not out.is_file():
        raise RuntimeError(f"chromium wrote no screenshot (exit {proc.returncode}): {err[-2000:]}")
    return out


@contextlib.contextmanager
def delayed_page(url: str, delay_s: float = 4.0):
    """A local page showing ``url`` full-window whose load event comes ``delay_s`` late.

    Chromium's ``--screenshot`` shoots when the page has loaded; a live Meshcat
    page has loaded long before its websocket has delivered the scene. The
    wrapper holds its own load back with a script that is served late, so the
    shot shows the scene. Yields the wrapper's URL; the little server stops on exit.
    """
    page = (
        f'<!DOCTYPE html><html><body style="margin:0;overflow:hidden">'
        # Sized in pixels: headless Chromium lays the page out in a smaller
        # viewport first, and the viewer would keep that first size.
        f'<iframe src="{url}" style="position:fixed;left:0;top:0;width:{WINDOW[0]}px;height:{WINDOW[1]}px;'
        f'border:0"></iframe>'
        f'<script src="/late.js"></script></body></html>'
    ).encode()

    class Handler(http.server.BaseHTTPRequestHandler):
        def do_GET(self):  # noqa: N802 (http.server's name)
            if self.path.startswith("/late.js"):
                time.sleep(delay_s)
                body, ctype = b"/* the page may load now */", "text/javascript"
            else:
                body, ctype = page, "text/html"
            self.send_response(200)
            self.send_header("Content-Type", ctype)
            self.send_header("Content-Length", str(len(body)))
            self.end_headers()
            self.wfile.write(body)

        def log_message(self, *args):
            pass

    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), Handler)
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    try:
        yield f"http://127.0.0.1:{server.server_address[1]}/"
    finally:
        server.shutdown()
        server.server_close()
        thread.join(timeout=5)


def load_rgb(path: Path) -> np.ndarray:
    from PIL import Image  # Pillow comes with matplotlib, a dependency

    with Image.open(path) as im:
        return np.asarray(im.convert("RGB"), dtype=np.int16)


def car_red_mask(img: np.ndarray) -> np.ndarray:
    """Pixels of the car's red bodywork, lit or in shade (strongly red, little green or blue)."""
    r, g, b = img[..., 0], img[..., 1], img[..., 2]
    return (r > 90) & (r > 3 * g) & (r > 3 * b)  # 3x: the orange cones (g = 0.45 r) are not red


def dark_mask(img: np.ndarray) -> np.ndarray:
    """Near-black pixels: tires, carbon."""
    return img.max(axis=2) < 40


def non_background_fraction(img: np.ndarray) -> float:
    """Share of pixels that are not Meshcat's empty grey (R = G, B a little higher, no colour)."""
    r, g, b = img[..., 0], img[..., 1], img[..., 2]
    greyish = (np.abs(r - g) < 8) & (b - r < 20) & (b - r > -8) & (r > 150)
    return float(1.0 - greyish.mean())


def bbox(mask: np.ndarray) -> tuple[int, int, int, int] | None:
    """(row0, row1, col0, col1) of a mask's pixels, or None if empty."""
    rows, cols = np.nonzero(mask)
    if not len(rows):
        return None
    return int(rows.min()), int(rows.max()), int(cols.min()), int(cols.max())
