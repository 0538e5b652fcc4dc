// Roombots Studio page: wires the toolbar, the views, the files and the downloads. window.studio
// exposes the page's state for tools and the browser test.

import { api, download, goalYaml } from "./api.js";
import { assemble, editMode, focus, play, seek, tick } from "./assembly.js";
import { loadLibrary, openPiece, plan, redraw } from "./editor.js";
import { key } from "./model.js";
import { $, colourOf, esc, goal, layers, model, S, status } from "./state.js";

// ---- files ---------------------------------------------------------------------------
async function loadFile(file) {
  try {
    const g = await api("/api/goal/parse", { text: await file.text(), source: file.name });
    openPiece(g.name, g);
    status($("plan-status"), `loaded ${esc(file.name)}: ${g.cells.length} cells.`);
  } catch (e) {
    status($("plan-status"), esc(e.message), "bad");
  }
}

async function downloadRecipe() {
  const res = await fetch("/api/recipe", { method: "POST", headers: { "Content-Type": "application/json" },
    body: JSON.stringify({ goal: goal(), type: $("type").value }) });
  if (!res.ok) { status($("dl-status"), esc((await res.json()).error), "bad"); return; }
  download(`${goal().name}-${$("type").value}.yaml`, await res.blob());
}

async function downloadVideo() {
  $("dl-video").disabled = true;
  status($("dl-status"), "rendering the video on the server (reconfig animate)…");
  try {
    const v = await api(`/api/jobs/${S.job.id}/video`, {});
    for (;;) {
      const d = await api(`${v.url}?trace=false`);
      if (d.state === "failed") throw new Error(d.error);
      if (d.state === "done") break;
      await new Promise((r) => setTimeout(r, 1000));
    }
    S.video = v.file;
    status($("dl-status"), `video ready: <a href="${v.file}" download>${esc(v.file.split("/").pop())}</a>`, "good");
    const res = await fetch(v.file);
    download(`${goal().name}.mp4`, await res.blob());
  } catch (e) {
    status($("dl-status"), esc(e.message), "bad");
  } finally {
    $("dl-video").disabled = false;
  }
}

// ---- wiring ----------------------------------------------------------------------------
function setMode(m) {
  if (S.view) S.view.mode = m;
  $("mode-add").classList.toggle("on", m === "add");
  $("mode-remove").classList.toggle("on", m === "remove");
}

function setLayer(z) {
  S.layer = layers.setLayer(z);
  $("layer-z").textContent = `z = ${S.layer}`;
  redraw();
}

function wire() {
  $("btn-new").onclick = () => { editMode(); model.replace([]); $("goal-name").value = "my-piece"; };
  $("btn-load").onclick = () => $("file-input").click();
  $("file-input").onchange = (e) => { if (e.target.files[0]) loadFile(e.target.files[0]); e.target.value = ""; };
  $("btn-save").onclick = () => download(`${goal().name}.yaml`, new Blob([goalYaml(goal().name, model.list())], { type: "application/yaml" }));
  $("btn-plan").onclick = plan;
  $("btn-assemble").onclick = assemble;
  $("btn-undo").onclick = () => model.undo();
  $("btn-redo").onclick = () => model.redo();
  $("btn-edit").onclick = editMode;
  $("btn-focus").onclick = focus;
  $("mode-add").onclick = () => setMode("add");
  $("mode-remove").onclick = () => setMode("remove");
  $("layer-up").onclick = () => setLayer(S.layer + 1);
  $("layer-down").onclick = () => setLayer(S.layer - 1);
  $("btn-play").onclick = () => play(!S.playing);
  $("timeline").oninput = (e) => { play(false); seek(S.replay.end * Number(e.target.value) / 1000); };
  $("dl-recipe").onclick = downloadRecipe;
  $("dl-trace").onclick = () => { window.location.href = S.job.files.trace; };
  $("dl-video").onclick = downloadVideo;
  document.addEventListener("keydown", (e) => {
    if (e.target.tagName === "INPUT") return;
    if ((e.ctrlKey || e.metaKey) && e.key.toLowerCase() === "z") { e.shiftKey ? model.redo() : model.undo(); e.preventDefault(); }
    if ((e.ctrlKey || e.metaKey) && e.key.toLowerCase() === "y") { model.redo(); e.preventDefault(); }
  });
}

async function start3D() {
  const { hasWebGL, View3D } = await import("./view3d.js");
  if (!hasWebGL()) throw new Error("no WebGL");
  const { RobotLayer } = await import("./robots3d.js");
  S.view = new View3D($("view3d"));
  S.view.onPick = (cell, action) => (action === "add" ? model.add(cell) : model.remove(cell));
  S.meshes = await api("/api/meshes");
  S.robots = new RobotLayer(S.view, S.meshes);
  S.webgl = true;
}

async function main() {
  wire();
  try { await start3D(); } catch (e) {
    $("nowebgl").hidden = false;
    $("hint").hidden = true;
    console.warn("3D view off:", e.message);
  }
  const lib = await loadLibrary();
  const first = lib.find((p) => p.name === "stool") || lib[0];
  if (first) openPiece(first.name, await api(`/api/furniture/${encodeURIComponent(first.name)}`));
  setLayer(0);
  requestAnimationFrame(tick);
  S.ready = true;
}

window.studio = {
  model, S,
  state: () => ({
    ready: S.ready, webgl: S.webgl, mode: S.mode, cells: model.list(), name: goal().name,
    plan: S.plan, refusal: S.refusal ? S.refusal.message : null,
    colours: S.view ? S.view.drawnColours() : Object.fromEntries(model.list().map((c) => [key(c), colourOf(c)])),
    job: S.job, result: S.result, library: S.library.map((p) => p.name),
    replay: S.replay ? { t: S.t, end: S.replay.end, finished: S.finished, playing: S.playing, ...S.replay.counts(S.t),
      shown: { moves: Number($("c-moves").textContent), collisions: Number($("c-collisions").textContent) } } : null,
  }),
  layerPoint: (x, y) => layers.clientPoint(x, y),
  viewPoint: (p) => (S.view ? S.view.clientPoint(p) : null),
  setLayer,
};

main();

