"""In a real headless browser, the exported page and the live URL both show the car.

A screenshot passes when it holds a good patch of the car's red bodywork near
the middle of the window (the camera follows the car) with black tires and
carbon around it: not a blank page, not an error page, not an empty scene.
"""

from __future__ import annotations

import gc
import socket

import numpy as np
import pytest

from tests.viewer.browser import bbox, car_red_mask, dark_mask, delayed_page, load_rgb, screenshot


def assert_shows_the_car(png) -> None:
    img = load_rgb(png)
    h, w, _ = img.shape
    assert len(np.unique(img.reshape(-1, 3), axis=0)) > 500, "a flat page, not a rendered scene"
    red = car_red_mask(img)
    # The car fills a few percent of the window; its red alone at least 0.25 % of it.
    assert red.mean() > 0.0025, f"too little of the car's red ({red.sum()} pixels)"
    r0, r1, c0, c1 = bbox(red)
    centre = ((r0 + r1) / 2 / h, (c0 + c1) / 2 / w)
    assert 0.2 < centre[0] < 0.8 and 0.2 < centre[1] < 0.8, f"the red is not where the car should be: {centre}"
    pad = 40
    near = dark_mask(img)[max(r0 - pad, 0) : r1 + pad, max(c0 - pad, 0) : c1 + pad]
    assert near.sum() > 0.002 * h * w, f"no black tires or carbon around the red ({near.sum()} pixels)"


@pytest.mark.usefixtures("chromium")
def test_exported_html_renders_the_car(exported, tmp_path):
    html_path = exported[0]
    png = screenshot(html_path.resolve().as_uri(), tmp_path / "exported.png", budget_ms=300)
    assert_shows_the_car(png)


@pytest.mark.usefixtures("chromium")
def test_live_url_renders_the_car_and_the_server_stops(run_folder, tmp_path):
    from fst_drake.events.run_folder import RunFolder
    from fst_drake.viewer.replay import record_replay
    from fst_drake.viewer.server import start_meshcat

    meshcat = start_meshcat("localhost", quiet=True)
    url, port = meshcat.web_url(), meshcat.port()
    assert url.startswith("http://localhost:")
    replay = record_replay(meshcat, RunFolder(run_folder))
    try:
        # The scene's meshes reach the page over the websocket: 4 s was too short with the
        # suite's other worker busy (the shot caught the car's red before its black parts).
        with delayed_page(url, delay_s=10.0) as page:
            png = screenshot(page, tmp_path / "live.png", budget_ms=None, timeout_s=40.0)
        assert_shows_the_car(png)
    finally:
        # The replay's visualizer holds the Meshcat too; dropping both ends its server.
        del replay, meshcat
        gc.collect()
    with pytest.raises(OSError):
        socket.create_connection(("localhost", port), timeout=1.0).close()
