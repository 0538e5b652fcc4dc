"""The studio's web app (FastAPI): the JSON API, the jobs' progress stream and the page.

Routes are documented by the framework's OpenAPI page (``/docs``, ``/openapi.json``) and in
docs/studio.md. Bodies are validated before any work; builds and videos run on the process
pool of :class:`~roombots.studio.jobmanager.JobManager`, never on a request thread.
"""

from __future__ import annotations

import asyncio
import json
import tempfile
from collections.abc import AsyncIterator
from contextlib import asynccontextmanager
from pathlib import Path
from typing import Any, Literal

from fastapi import FastAPI, Query
from fastapi.responses import FileResponse, HTMLResponse, PlainTextResponse, StreamingResponse
from fastapi.staticfiles import StaticFiles

from roombots.studio import backend, jobs, meshes
from roombots.studio.errors import NotFound
from roombots.studio.http_errors import BodyLimit, install
from roombots.studio.jobmanager import JobManager
from roombots.studio.options import StudioOptions
from roombots.studio.schemas import BuildRequest, GoalText, PlanRequest

STATIC = Path(__file__).parent / "static"
SSE_PERIOD_S = 0.5
"""Seconds between two progress events of a job's stream."""


def create_app(options: StudioOptions | None = None) -> FastAPI:
    """The studio app; its jobs run in ``options.workers`` processes."""
    opts = options or StudioOptions()
    root = opts.jobs_dir or Path(tempfile.mkdtemp(prefix="roombots-studio-"))
    manager = JobManager(root, opts.workers)

    @asynccontextmanager
    async def lifespan(_: FastAPI) -> AsyncIterator[None]:
        yield
        manager.close()

    app = FastAPI(title="Roombots Studio", version="1", lifespan=lifespan, docs_url=None, redoc_url=None,
                  description="Design furniture on the 110 mm grid, plan it, watch it assemble.")
    app.state.jobs = manager
    install(app)
    app.add_middleware(BodyLimit, limit=opts.max_body_bytes)
    app.mount("/static", StaticFiles(directory=STATIC), name="static")

    @app.get("/", response_class=HTMLResponse, include_in_schema=False)
    def index() -> HTMLResponse:
        return HTMLResponse((STATIC / "index.html").read_text(), headers={"Cache-Control": "no-cache"})

    @app.get("/docs", include_in_schema=False)
    def docs() -> HTMLResponse:
        from fastapi.openapi.docs import get_swagger_ui_html

        ui = "/static/vendor/swagger-ui"
        return get_swagger_ui_html(openapi_url="/openapi.json", title="Roombots Studio API",
                                   swagger_js_url=f"{ui}/swagger-ui-bundle.js", swagger_css_url=f"{ui}/swagger-ui.css",
                                   swagger_favicon_url=f"{ui}/favicon-32x32.png")

    @app.get("/api/info", summary="Planner, types and limits")
    def info() -> dict[str, Any]:
        from roombots.studio.schemas import COORDINATE_LIMIT, MAX_CELLS

        return {"planner": backend.planner_name(), "types": ["PAR", "SRS", "PER", "SRZ"],
                "strategies": ["greedy", "slope", "step"], "cell_m": 0.110,
                "coordinate_limit": COORDINATE_LIMIT, "max_cells": MAX_CELLS,
                "max_body_bytes": opts.max_body_bytes}

    @app.get("/api/furniture", summary="The furniture library")
    def furniture() -> dict[str, Any]:
        return {"furniture": backend.library(), "planner": backend.planner_name()}

    @app.get("/api/furniture/{name}", summary="A library piece's goal file as JSON")
    def furniture_goal(name: str) -> dict[str, Any]:
        return backend.library_goal(name)

    @app.post("/api/goal/parse", summary="Read a goal file's text (YAML or JSON, cells or layers)")
    def goal_parse(body: GoalText) -> dict[str, Any]:
        return backend.read_goal_text(body.text, body.source)

    @app.post("/api/plan", summary="Plan a goal (as `furniture plan --json`), or 422 with the reason")
    def plan(body: PlanRequest) -> dict[str, Any]:
        return backend.plan(body.goal, backend.parse_type(body.type))

    @app.post("/api/recipe", response_class=PlainTextResponse, summary="The planned recipe as YAML")
    def recipe(body: PlanRequest) -> PlainTextResponse:
        text = backend.recipe_yaml(body.goal, backend.parse_type(body.type))
        return PlainTextResponse(text, media_type="application/yaml", headers={
            "Content-Disposition": f'attachment; filename="{body.goal.name}-{body.type.upper()}.yaml"'})

    @app.post("/api/build", status_code=202, summary="Start assembling a goal; returns a job id")
    def build(body: BuildRequest) -> dict[str, Any]:
        recipe = backend.recipe_yaml(body.goal, backend.parse_type(body.type))  # refuse before queueing
        job = manager.submit("build", jobs.run_build, body.model_dump(), recipe)
        return {"job": job.id, "url": f"/api/jobs/{job.id}", "events": f"/api/jobs/{job.id}/events"}

    @app.get("/api/jobs/{ident}", summary="A job's state, progress, and when done its result and trace")
    def job(ident: str, trace: bool = Query(True, description="Include the trace events.")) -> dict[str, Any]:
        return manager.get(ident).document(with_trace=trace)

    @app.get("/api/jobs/{ident}/events", summary="Server-sent progress events of a job")
    async def job_events(ident: str) -> StreamingResponse:
        manager.get(ident)

        async def stream() -> AsyncIterator[str]:
            while True:
                doc = manager.get(ident).document(with_trace=False)
                final = doc["state"] in ("done", "failed")
                yield f"event: {doc['state'] if final else 'progress'}\ndata: {json.dumps(doc)}\n\n"
                if final:
                    return
                await asyncio.sleep(SSE_PERIOD_S)

        return StreamingResponse(stream(), media_type="text/event-stream",
                                 headers={"Cache-Control": "no-cache"})

    @app.get("/api/jobs/{ident}/files/{name}", summary="Download a job's file: trace, recipe, "
             "result, replay, video.mp4, video.gif")
    def job_file(ident: str, name: str) -> FileResponse:
        path = manager.file(ident, name)
        job = manager.get(ident)
        media = {".jsonl": "application/x-ndjson", ".json": "application/json", ".yaml": "application/yaml",
                 ".mp4": "video/mp4", ".gif": "image/gif"}[path.suffix]
        return FileResponse(path, media_type=media, filename=f"{job.kind}-{ident}-{path.name}")

    @app.post("/api/jobs/{ident}/video", status_code=202,
              summary="Render a build's trace to a video (`reconfig animate`); returns a job id")
    def job_video(ident: str, video_format: Literal["mp4", "gif"] = Query("mp4", alias="format"),
                  frames: int = Query(jobs.VIDEO_FRAMES, ge=2, le=600, description="Frames of the video.")
                  ) -> dict[str, Any]:
        if manager.get(ident).kind != "build":
            raise NotFound(f"job {ident}: not a build job")
        manager.file(ident, "result")  # NotReady until the build is done
        trace = manager.file(ident, "trace")
        vjob = manager.submit("video", jobs.run_video, str(trace), video_format, frames, parent=ident)
        return {"job": vjob.id, "url": f"/api/jobs/{vjob.id}",
                "file": f"/api/jobs/{vjob.id}/files/video.{video_format}"}

    @app.get("/api/robots", summary="The built-in robots")
    def robots() -> dict[str, Any]:
        return {"robots": meshes.robot_names()}

    @app.get("/api/robots/{name}", summary="A built-in robot's hemisphere poses (cells, quaternions)")
    def robot(name: str) -> dict[str, Any]:
        return meshes.robot_document(name)

    @app.get("/api/meshes", summary="The hemisphere solid as triangle meshes (cells, module frame)")
    def hemisphere_meshes() -> dict[str, Any]:
        return {"hemispheres": meshes.hemisphere_meshes(), "unit_m": 0.110}

    @app.get("/api/{rest:path}", include_in_schema=False)
    def unknown(rest: str) -> None:
        raise NotFound(f"/api/{rest}: no such route (see /docs)")

    return app
