"""The studio in a real browser: the distribution's headless Chromium, driven by Playwright,
against the real server. It builds the small library piece (the stool; the cube while only
the shipped recipes stand in for the planner) by clicking cells, plans it, assembles it, runs
the replay to the end and checks the page against the API. Set ROOMBOTS_STUDIO_SCREENSHOT to
a path to keep the final screenshot (docs/images/studio.png is taken so)."""

from __future__ import annotations

import io
import json
import os
import shutil
import urllib.error
import urllib.request
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from server_process import StudioServer

CHROMIUM = "/usr/bin/chromium"
FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
         "--disable-component-update", "--disable-sync", "--no-first-run"]

pytestmark = pytest.mark.skipif(not Path(CHROMIUM).exists(),
                                reason=f"{CHROMIUM} is absent (Debian: apt-get install chromium)")


def _get(url: str) -> Any:
    with urllib.request.urlopen(url, timeout=30) as r:
        return json.load(r)


def _post(url: str, body: dict[str, Any]) -> Any:
    req = urllib.request.Request(url, data=json.dumps(body).encode(), headers={"Content-Type": "application/json"})
    with urllib.request.urlopen(req, timeout=120) as r:
        return json.load(r)


def _not_blank(png: bytes) -> None:
    import imageio.v3 as iio

    img = iio.imread(io.BytesIO(png))[:, :, :3].astype(float)
    h, w = img.shape[:2]
    view = img[int(0.1 * h):int(0.9 * h), int(0.2 * w):int(0.75 * w)]  # the 3D view
    assert view.std() > 12.0, "the 3D view is (nearly) one colour"
    assert len(np.unique(view.reshape(-1, 3).round(-1), axis=0)) > 40


@pytest.fixture(scope="module")
def server(tmp_path_factory: pytest.TempPathFactory):
    s = StudioServer(tmp_path_factory.mktemp("browser-jobs"))
    yield s
    s.stop()


def _ring(cells: list[tuple[int, ...]], d: int) -> list[tuple[int, int]]:
    """Floor cells at Chebyshev distance d from the piece's footprint box."""
    x0, x1 = min(c[0] for c in cells), max(c[0] for c in cells)
    y0, y1 = min(c[1] for c in cells), max(c[1] for c in cells)
    return [(x, y) for x in range(x0 - d, x1 + d + 1) for y in range(y0 - d, y1 + d + 1)
            if max(x0 - x, x - x1, y0 - y, y - y1) == d]


def _visible_floor_spot(page: Any, cells: list[tuple[int, ...]]) -> list[int]:
    """An empty floor cell near the piece whose connector lies on the 3D canvas (the camera frames
    the piece, so a fixed offset can fall outside the view of a small one)."""
    for d in (2, 3):
        for x, y in _ring(cells, d):
            on_canvas = page.evaluate(
                f"(() => {{ const [px, py] = window.studio.viewPoint([{x}, {y}, -0.5]);"
                " const e = document.elementFromPoint(px, py); return !!e && e.tagName === 'CANVAS'; })()")
            if on_canvas:
                return [x, y, 0]
    raise AssertionError("no floor connector near the piece is on the 3D canvas")


def test_build_plan_assemble_in_chromium(server: StudioServer, tmp_path: Path) -> None:
    sync_api = pytest.importorskip("playwright.sync_api", reason="playwright is not installed (pip install '.[test]')")
    url = server.url
    names = [p["name"] for p in _get(url + "api/furniture")["furniture"]]
    piece = "stool" if "stool" in names else "cube"
    goal = _get(url + f"api/furniture/{piece}")
    cells = sorted(tuple(c) for c in goal["cells"])
    errors: list[str] = []
    with sync_api.sync_playwright() as p:
        browser = p.chromium.launch(executable_path=CHROMIUM, args=FLAGS, headless=True)
        page = browser.new_page(viewport={"width": 1440, "height": 860})
        page.on("pageerror", lambda e: errors.append(str(e)))
        page.goto(url)
        page.wait_for_function("window.studio && window.studio.state().ready", timeout=60_000)
        state = page.evaluate("window.studio.state()")
        assert state["library"] == names and page.locator(".thumb canvas").count() == len(names)
        assert state["cells"], "a default piece is shown on first load"
        _not_blank(page.screenshot())

        page.click("#btn-new")
        assert page.evaluate("window.studio.state().cells") == []
        for z in sorted({c[2] for c in cells}):
            page.evaluate(f"window.studio.setLayer({z})")
            for x, y, _ in (c for c in cells if c[2] == z):
                px, py = page.evaluate(f"window.studio.layerPoint({x}, {y})")
                page.mouse.click(px, py)
        assert sorted(tuple(c) for c in page.evaluate("window.studio.state().cells")) == cells

        # one cell in 3D: a click on an empty floor connector far from the piece adds it; undo, redo, undo
        spot = _visible_floor_spot(page, cells)
        px, py = page.evaluate(f"window.studio.viewPoint([{spot[0]}, {spot[1]}, -0.5])")
        page.mouse.click(px, py)
        with_spot = page.evaluate("window.studio.state().cells")
        assert tuple(spot) in {tuple(c) for c in with_spot}
        page.fill("#goal-name", piece)
        page.click("#btn-plan")  # a cell too many: the planner's refusal, shown next to the cells
        page.wait_for_function("window.studio.state().refusal", timeout=120_000)
        req = urllib.request.Request(url + "api/plan", headers={"Content-Type": "application/json"}, data=json.dumps(
            {"goal": {"format": "roombots-goal/1", "name": piece, "cells": with_spot}, "type": "SRZ"}).encode())
        with pytest.raises(urllib.error.HTTPError) as refused:
            urllib.request.urlopen(req, timeout=120)
        assert refused.value.code == 422
        reason = json.load(refused.value)["error"]
        assert page.evaluate("window.studio.state().refusal") == reason
        assert page.locator("#refusal").is_visible() and reason in page.locator("#refusal").inner_text()
        page.click("#btn-undo")
        page.click("#btn-redo")
        assert len(page.evaluate("window.studio.state().cells")) == len(cells) + 1
        page.click("#btn-undo")
        assert sorted(tuple(c) for c in page.evaluate("window.studio.state().cells")) == cells

        page.fill("#goal-name", piece)
        page.select_option("#type", "SRZ")
        page.click("#btn-plan")
        page.wait_for_function("window.studio.state().plan || window.studio.state().refusal", timeout=120_000)
        state = page.evaluate("window.studio.state()")
        assert state["refusal"] is None
        plan = _post(url + "api/plan", {"goal": goal, "type": "SRZ"})
        assert state["plan"]["seeds"] == plan["seeds"]
        drawn = state["colours"]
        seed_colours = []
        for seed in plan["seeds"]:  # one colour per metamodule, as drawn in the 3D view
            shades = {drawn[",".join(map(str, c))] for c in seed["cells"]}
            assert len(shades) == 1
            seed_colours.append(shades.pop())
        assert len(set(seed_colours)) == len(seed_colours)
        assert page.locator("#plan-list li").count() == len(plan["seeds"])

        page.select_option("#speed", "60")
        page.click("#btn-assemble")
        page.wait_for_function("window.studio.state().replay", timeout=600_000)
        page.wait_for_function("window.studio.state().replay.finished", timeout=300_000)
        state = page.evaluate("window.studio.state()")
        job = _get(url + f"api/jobs/{state['job']['id']}?trace=false")
        assert job["state"] == "done"
        assert state["result"] == job["result"]
        assert state["replay"]["shown"]["moves"] == job["result"]["moves"]
        assert state["replay"]["shown"]["collisions"] == job["result"]["collisions"]
        page.click("#btn-focus")
        page.wait_for_timeout(500)
        png = page.screenshot()
        _not_blank(png)
        browser.close()
    assert errors == []
    (tmp_path / "studio.png").write_bytes(png)
    keep = os.environ.get("ROOMBOTS_STUDIO_SCREENSHOT")
    if keep:
        shutil.copy(tmp_path / "studio.png", keep)


def test_without_webgl_the_layer_view_still_edits(server: StudioServer, tmp_path: Path) -> None:
    sync_api = pytest.importorskip("playwright.sync_api", reason="playwright is not installed (pip install '.[test]')")
    with sync_api.sync_playwright() as p:
        browser = p.chromium.launch(executable_path=CHROMIUM, args=[*FLAGS, "--disable-webgl", "--disable-3d-apis"],
                                    headless=True)
        page = browser.new_page(viewport={"width": 1280, "height": 800})
        page.goto(server.url)
        page.wait_for_function("window.studio && window.studio.state().ready", timeout=60_000)
        state = page.evaluate("window.studio.state()")
        assert state["webgl"] is False and page.locator("#nowebgl").is_visible()
        assert "WebGL" in page.locator("#nowebgl").inner_text()
        assert state["cells"] and page.locator(".thumb").count() == len(state["library"])
        page.click("#btn-new")
        px, py = page.evaluate("window.studio.layerPoint(2, 3)")
        page.mouse.click(px, py)
        assert page.evaluate("window.studio.state().cells") == [[2, 3, 0]]
        page.click("#btn-undo")
        assert page.evaluate("window.studio.state().cells") == []

        # load a goal file (layers form), plan it, save it and download its recipe
        piece = page.evaluate("window.studio.state().library")[0]
        goal = _get(server.url + f"api/furniture/{piece}")
        cells = {tuple(c) for c in goal["cells"]}
        top = max(c[2] for c in cells)
        span = [max(c[i] for c in cells) + 1 for i in range(2)]
        layers = [["".join("#" if (x, y, z) in cells else "." for x in range(span[0])) for y in range(span[1])]
                  for z in range(top + 1)]
        path = tmp_path / f"{piece}.yaml"
        path.write_text("format: roombots-goal/1\nname: " + piece + "\nlayers:\n"
                        + "".join(f"  - {json.dumps(rows)}\n" for rows in layers))
        page.set_input_files("#file-input", str(path))
        page.wait_for_function(f"window.studio.state().cells.length === {len(cells)}")
        assert {tuple(c) for c in page.evaluate("window.studio.state().cells")} == cells
        with page.expect_download() as saved:
            page.click("#btn-save")
        text = Path(saved.value.path()).read_text()
        assert text.startswith("format: roombots-goal/1") and text.count("- [") == len(cells)
        page.click("#btn-plan")
        page.wait_for_function("window.studio.state().plan || window.studio.state().refusal", timeout=300_000)
        assert page.evaluate("window.studio.state().refusal") is None
        with page.expect_download() as recipe:
            page.click("#dl-recipe")
        assert "seeds:" in Path(recipe.value.path()).read_text()
        browser.close()
