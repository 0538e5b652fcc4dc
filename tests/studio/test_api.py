"""The studio's API with FastAPI's test client: every route, its documents checked against
their definitions (the goal file, the plan's partition into metamodules, the run's trace), and
the bad inputs (each a 4xx JSON error of one line, the server still serving afterwards)."""

from __future__ import annotations

import json
from typing import Any

from fastapi.testclient import TestClient
from studio_helpers import one_line, wait

from roombots.robot.shapes import classify

PIECE_KEYS = {"name", "cells", "metamodules", "description"}


def test_library_lists_pieces_with_their_cell_counts(client: TestClient) -> None:
    doc = client.get("/api/furniture").json()
    assert doc["furniture"]
    for piece in doc["furniture"]:
        assert set(piece) >= PIECE_KEYS
        goal = client.get(f"/api/furniture/{piece['name']}").json()
        assert goal["format"] == "roombots-goal/1"
        assert len({tuple(c) for c in goal["cells"]}) == piece["cells"] == 4 * piece["metamodules"]


def test_unknown_piece_is_404(client: TestClient) -> None:
    r = client.get("/api/furniture/no-such-piece")
    assert r.status_code == 404
    assert "no-such-piece" in one_line(r)


def test_plan_partitions_the_goal_into_metamodule_paths(client: TestClient) -> None:
    goal = client.get("/api/furniture/cube").json()
    r = client.post("/api/plan", json={"goal": goal, "type": "SRZ"})
    assert r.status_code == 200, r.text
    plan = r.json()
    assert plan["goal"] == "cube" and plan["type"] == "SRZ"
    assert plan["metamodules"] == len(plan["seeds"]) == len(goal["cells"]) // 4
    seen: list[tuple[int, ...]] = []
    for seed in plan["seeds"]:
        cells = [tuple(c) for c in seed["cells"]]
        assert len(cells) == 4
        # consecutive cells are lattice neighbours: a metamodule is a path of 4 cells
        steps = zip(cells, cells[1:], strict=False)
        assert all(sum(abs(a - b) for a, b in zip(p, q, strict=True)) == 1 for p, q in steps)
        assert classify(cells).value == seed["shape"]
        assert tuple(seed["foot"]["cell"]) == cells[0]
        seen.extend(cells)
    assert sorted(seen) == sorted(tuple(c) for c in goal["cells"])  # disjoint, covering


def test_plan_of_a_moved_goal_moves_with_it(client: TestClient) -> None:
    goal = client.get("/api/furniture/cube").json()
    moved = {**goal, "cells": [[x + 3, y - 2, z] for x, y, z in goal["cells"]]}
    a = client.post("/api/plan", json={"goal": goal, "type": "SRZ"}).json()
    b = client.post("/api/plan", json={"goal": moved, "type": "SRZ"}).json()
    assert [[[x + 3, y - 2, z] for x, y, z in s["cells"]] for s in a["seeds"]] == [s["cells"] for s in b["seeds"]]


def test_layers_goal_plans_like_its_cells(client: TestClient) -> None:
    goal = client.get("/api/furniture/cube").json()
    cells = {tuple(c) for c in goal["cells"]}
    layers = [["".join("#" if (x, y, z) in cells else "." for x in range(3)) for y in range(3)] for z in range(2)]
    a = client.post("/api/plan", json={"goal": goal, "type": "SRZ"}).json()
    b = client.post("/api/plan", json={"goal": {"format": "roombots-goal/1", "name": "cube", "layers": layers},
                                       "type": "SRZ"}).json()
    assert a["seeds"] == b["seeds"]


def test_refusals_are_422_with_the_planners_reason(client: TestClient) -> None:
    goal = client.get("/api/furniture/cube").json()
    r = client.post("/api/plan", json={"goal": {**goal, "cells": goal["cells"][:-2]}, "type": "SRZ"})
    assert r.status_code == 422 and "14 cells" in one_line(r)
    r = client.post("/api/plan", json={"goal": {**goal, "cells": [[0, 0, -1], [0, 0, 0], [0, 0, 1], [0, 0, 2]]},
                                       "type": "SRZ"})
    assert r.status_code == 422 and "floor" in one_line(r)
    r = client.post("/api/plan", json={"goal": goal, "type": "XYZ"})
    assert r.status_code == 422 and "XYZ" in one_line(r)


def test_bad_documents_are_4xx_json_errors_of_one_line(client: TestClient) -> None:
    goal = client.get("/api/furniture/cube").json()
    bad: list[tuple[Any, int, str]] = [
        (b"{not json", 400, "not valid JSON"),
        ({"goal": goal}, 422, "type"),
        ({"goal": {**goal, "format": "roombots-goal/9"}, "type": "SRZ"}, 422, "goal.format"),
        ({"goal": {**goal, "cells": [[0, 0, 500]]}, "type": "SRZ"}, 422, "out of range"),
        ({"goal": {**goal, "cells": [[0, 0]]}, "type": "SRZ"}, 422, "goal.cells[0]"),
        ({"goal": {**goal, "cells": [[0, 0, 1.5]]}, "type": "SRZ"}, 422, "goal.cells[0][2]"),
        ({"goal": {**goal, "layers": [["#"]]}, "type": "SRZ"}, 422, "exactly one of cells and layers"),
        ({"goal": goal, "type": "SRZ", "extra": 1}, 422, "unknown key"),
    ]
    for body, status, words in bad:
        r = (client.post("/api/plan", content=body, headers={"content-type": "application/json"})
             if isinstance(body, bytes) else client.post("/api/plan", json=body))
        assert r.status_code == status, (body, r.text)
        assert words in one_line(r), (words, r.text)


def test_a_10_mb_body_is_413_and_the_server_keeps_serving(client: TestClient) -> None:
    big = b'{"goal": {"cells": [' + b"[0, 0, 0], " * 1_000_000 + b"[0, 0, 0]]}}"
    assert len(big) > 10_000_000
    r = client.post("/api/plan", content=big, headers={"content-type": "application/json"})
    assert r.status_code == 413 and "larger than" in one_line(r)

    def chunks():  # no Content-Length: the limit holds while the body streams in
        for _ in range(100):
            yield b" " * 100_000

    r = client.post("/api/plan", content=chunks(), headers={"content-type": "application/json"})
    assert r.status_code == 413
    assert client.get("/api/furniture").status_code == 200


def test_goal_parse_reads_yaml_cells_and_layers(client: TestClient) -> None:
    text = "format: roombots-goal/1\nname: bar\nlayers:\n  - ['####']\n"
    doc = client.post("/api/goal/parse", json={"text": text, "source": "bar.yaml"}).json()
    assert doc["cells"] == [[0, 0, 0], [1, 0, 0], [2, 0, 0], [3, 0, 0]]
    r = client.post("/api/goal/parse", json={"text": "format: [", "source": "bad.yaml"})
    assert r.status_code == 400 and one_line(r).startswith("bad.yaml: line")
    r = client.post("/api/goal/parse", json={"text": "format: roombots-goal/1\nname: x\n", "source": "x.yaml"})
    assert r.status_code == 400 and one_line(r).startswith("x.yaml: ")


def test_recipe_download_is_the_plans_recipe(client: TestClient) -> None:
    import yaml

    goal = client.get("/api/furniture/cube").json()
    r = client.post("/api/recipe", json={"goal": goal, "type": "SRZ"})
    assert r.status_code == 200 and "attachment" in r.headers["content-disposition"]
    recipe = yaml.safe_load(r.text)
    plan = client.post("/api/plan", json={"goal": goal, "type": "SRZ"}).json()
    shapes = [s["shape"] for s in recipe.get("variants", {}).get("SRZ", recipe["seeds"])]
    assert shapes == [s["shape"] for s in plan["seeds"]]


def test_build_job_reports_its_trace_and_result(client: TestClient, built: dict[str, Any]) -> None:
    doc, goal = built["job"], built["goal"]
    result = doc["result"]
    for key in ("success", "outcome", "metamodules", "moves", "collisions", "simulated_s", "final_cells"):
        assert key in result
    trace = doc["trace"]
    end = trace[-1]
    assert end["event"] == "run_end"
    assert result["moves"] == end["moves"] == sum(e["event"] == "move_start" for e in trace)
    assert result["collisions"] == end["collisions"] == sum(e["event"] == "abort" for e in trace)
    assert doc["progress"]["moves"] == result["moves"]
    if result["success"]:
        assert sorted(map(tuple, result["final_cells"])) == sorted(map(tuple, goal["cells"]))
    files = doc["files"]
    lines = client.get(files["trace"]).text.splitlines()
    assert [json.loads(s) for s in lines] == trace
    assert client.get(files["result"]).json() == result
    assert client.get(files["recipe"]).status_code == 200
    assert client.get(files["replay"]).json()["end_t"] == max(e["t"] for e in trace)


def test_job_events_stream_ends_with_the_final_state(client: TestClient, built: dict[str, Any]) -> None:
    ident = built["job"]["id"]
    with client.stream("GET", f"/api/jobs/{ident}/events") as r:
        assert r.headers["content-type"].startswith("text/event-stream")
        text = "".join(r.iter_text())
    events = [block for block in text.split("\n\n") if block.strip()]
    assert events[-1].startswith("event: done")
    assert json.loads(events[-1].split("data: ", 1)[1])["state"] == "done"


def test_build_refuses_before_queueing(client: TestClient) -> None:
    goal = client.get("/api/furniture/cube").json()
    r = client.post("/api/build", json={"goal": {**goal, "cells": goal["cells"][:3]}, "type": "SRZ"})
    assert r.status_code == 422 and "3 cells" in one_line(r)
    r = client.post("/api/build", json={"goal": goal, "type": "SRZ", "seed": -1})
    assert r.status_code == 422 and "seed" in one_line(r)
    r = client.post("/api/build", json={"goal": goal, "type": "SRZ", "strategy": "fastest"})
    assert r.status_code == 422 and "strategy" in one_line(r)


def test_unknown_jobs_files_and_routes(client: TestClient, built: dict[str, Any]) -> None:
    assert client.get("/api/jobs/0000").status_code == 404
    assert client.get("/api/jobs/0000/events").status_code == 404
    ident = built["job"]["id"]
    r = client.get(f"/api/jobs/{ident}/files/passwords")
    assert r.status_code == 404 and "unknown" in one_line(r)
    r = client.get(f"/api/jobs/{ident}/files/video.mp4")
    assert r.status_code == 409 and "not written yet" in one_line(r)
    assert client.get("/api/nothing-here").status_code == 404
    r = client.delete("/api/furniture")
    assert r.status_code == 405 and one_line(r)


def test_video_job_renders_the_trace(client: TestClient, built: dict[str, Any]) -> None:
    ident = built["job"]["id"]
    r = client.post(f"/api/jobs/{ident}/video", params={"format": "gif", "frames": 4})
    assert r.status_code == 202
    vdoc = wait(client, r.json()["job"])
    assert vdoc["state"] == "done", vdoc["error"]
    gif = client.get(r.json()["file"])
    assert gif.status_code == 200 and gif.content[:6] in (b"GIF87a", b"GIF89a")
    assert client.post("/api/jobs/0000/video").status_code == 404
    assert client.post(f"/api/jobs/{ident}/video", params={"format": "avi"}).status_code == 422
    assert client.post(f"/api/jobs/{ident}/video", params={"frames": 0}).status_code == 422


def test_robots_and_meshes(client: TestClient) -> None:
    import numpy as np
    from scipy.spatial.transform import Rotation

    names = [r["name"] for r in client.get("/api/robots").json()["robots"]]
    assert {"module", "PAR", "SRS", "PER", "SRZ", "quad6"} <= set(names)
    doc = client.get("/api/robots/quad6").json()
    assert len(doc["modules"]) == 6 and len(doc["hemispheres"]) == 24
    # every module's cube A and cube B centres sit on lattice cells, all different
    centres = []
    for m in doc["modules"]:
        for hemi, centre in (("outer0", (0, 0, 0)), ("outer1", (1, 0, 0))):
            p = doc["hemispheres"][f"{m}/{hemi}"]
            c = Rotation.from_quat(p[3:]).apply(centre) + np.array(p[:3])
            assert np.allclose(c, np.round(c), atol=1e-3)
            centres.append(tuple(np.round(c).astype(int)))
    assert len(set(centres)) == 12
    assert client.get("/api/robots/robot-x").status_code == 404
    meshes = client.get("/api/meshes").json()["hemispheres"]
    assert set(meshes) == {"outer0", "inner0", "inner1", "outer1"}
    v = np.array(meshes["outer1"]["vertices"]).reshape(-1, 3)
    assert np.all(np.abs(v - (1, 0, 0)) <= 0.5 + 1e-6)  # inside cube B's cell
    assert np.all((v - (1, 0, 0)).sum(axis=1) >= -1e-4)  # on outer1's side of the cut (rounding 1e-5)


def test_openapi_documents_every_route(client: TestClient) -> None:
    paths = set(client.get("/openapi.json").json()["paths"])
    for route in ("/api/furniture", "/api/furniture/{name}", "/api/plan", "/api/build", "/api/jobs/{ident}",
                  "/api/robots", "/api/robots/{name}", "/api/recipe", "/api/goal/parse", "/api/meshes"):
        assert route in paths
    assert client.get("/api/info").json()["types"] == ["PAR", "SRS", "PER", "SRZ"]
    page = client.get("/")
    assert page.status_code == 200 and "importmap" in page.text
    assert client.get("/static/vendor/three.module.js").status_code == 200
    docs = client.get("/docs")
    assert docs.status_code == 200 and "/static/vendor/swagger-ui/swagger-ui-bundle.js" in docs.text
    assert client.get("/static/vendor/swagger-ui/swagger-ui-bundle.js").status_code == 200
