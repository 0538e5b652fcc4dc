// The assembly side: the build job (its progress by server-sent events), the replay of its
// trace with play / pause, the timeline and the live counts, and the way back to the editor.

import { api } from "./api.js";
import { plan, redraw, refuse } from "./editor.js";
import { planColour, SPARE_COLOUR } from "./palette.js";
import { Replay } from "./replay.js";
import { $, esc, goal, layers, model, S, status } from "./state.js";

// ---- assembly --------------------------------------------------------------------------
export async function assemble() {
  editMode();
  const body = { goal: goal(), type: $("type").value, seed: Number($("seed").value) || 0, strategy: $("strategy").value };
  $("btn-assemble").disabled = true;
  S.finished = false; S.result = null;
  $("c-outcome").textContent = "–";
  try {
    if (!S.plan) await plan();
    if (!S.plan) return;
    const job = await api("/api/build", body);
    S.job = { id: job.id || job.job, state: "running" };
    status($("job-status"), "planning, laying out the start metamodules, assembling…");
    await follow(job.job, job.events);
  } catch (e) {
    status($("job-status"), esc(e.message), "bad");
    if (e.status === 422) refuse(e.message);
  } finally {
    $("btn-assemble").disabled = false;
  }
}

function follow(id, url) {
  return new Promise((resolve) => {
    const src = new EventSource(url);
    const show = (d) => {
      const p = d.progress;
      $("job-bar").style.width = `${Math.round(100 * p.fraction)}%`;
      status($("job-status"), `assembling: ${p.seeds_filled}/${p.seeds_total || "?"} seeds filled, ${p.moves} moves, ${p.collisions} collisions, ${p.simulated_s.toFixed(0)} s simulated`);
    };
    src.addEventListener("progress", (ev) => show(JSON.parse(ev.data)));
    src.addEventListener("failed", (ev) => {
      src.close();
      const d = JSON.parse(ev.data);
      status($("job-status"), `failed: ${esc(d.error)}`, "bad");
      resolve();
    });
    src.addEventListener("done", async (ev) => {
      src.close();
      show(JSON.parse(ev.data));
      const doc = await api(`/api/jobs/${id}`);
      S.job = { id, state: doc.state, files: doc.files, traceEvents: doc.trace.length };
      S.result = doc.result;
      const r = doc.result;
      const how = r.outcome === "assembled" ? "" : ` (${esc(r.outcome)})`;
      status($("job-status"), `${r.success ? "assembled" : "not assembled"}${how}: ${r.metamodules} metamodules, ${r.moves} moves, ${r.collisions} collisions, ${r.simulated_s.toFixed(0)} s simulated`, r.success ? "good" : "bad");
      $("dl-trace").disabled = $("dl-video").disabled = false;
      const replay = await api(doc.files.replay);
      startReplay(replay, doc.trace);
      resolve();
    });
  });
}

function startReplay(doc, trace) {
  S.replay = new Replay(doc);
  const seedOf = new Map();
  for (const e of trace) if (e.event === "settled") seedOf.set(e.id, e.seed);
  S.mode = "replay";
  wide = true;
  $("btn-edit").hidden = false;
  $("mode-add").disabled = $("mode-remove").disabled = $("btn-undo").disabled = $("btn-redo").disabled = true;
  layers.enabled = false;
  if (S.view && S.meshes) {
    S.view.editable = false;
    S.view.pin(null);
    S.robots.create(S.replay.ids, doc.hemispheres, (id) => seedOf.has(id) ? planColour(seedOf.get(id)) : SPARE_COLOUR);
    S.robots.outline(doc.seeds.flatMap((s) => s.cells));
    S.view.setFloor(doc.floor.min, doc.floor.max);
    const goalMax = model.size ? model.bounds(0).max : [0, 0, 0];
    S.view.frame([doc.floor.min[0], doc.floor.min[1], 0], [doc.floor.max[0], doc.floor.max[1], goalMax[2] + 1]);
  }
  redraw();
  $("btn-play").disabled = $("timeline").disabled = false;
  seek(0);
  play(true);
}

export function editMode() {
  if (S.mode === "edit") return;
  S.mode = "edit"; S.playing = false;
  $("btn-edit").hidden = true;
  $("mode-add").disabled = $("mode-remove").disabled = $("btn-undo").disabled = $("btn-redo").disabled = false;
  layers.enabled = true;
  if (S.view) { S.view.editable = true; S.robots.clear(); }
  redraw(true);
}

let wide = true;
export function focus() {               // toggle: the piece alone, or everything (the replay's floor)
  if (!S.view) return;
  const b = model.bounds(0);
  const floor = S.mode === "replay" && S.replay ? S.replay.doc.floor : null;
  if (floor && !wide) S.view.frame([floor.min[0], floor.min[1], 0], [floor.max[0], floor.max[1], b.max[2] + 1]);
  else S.view.frame([b.min[0], b.min[1], 0], b.max);
  wide = !wide;
}

export function seek(t) {
  if (!S.replay) return;
  S.t = Math.max(0, Math.min(S.replay.end, t));
  if (S.view && S.robots && S.mode === "replay") for (const id of S.replay.ids) S.robots.setPoses(id, S.replay.poses(id, S.t));
  const c = S.replay.counts(S.t);
  $("c-moves").textContent = c.moves;
  $("c-collisions").textContent = c.collisions;
  $("c-seeds").textContent = `${c.seeds}/${S.replay.doc.seeds.length}`;
  $("clock").textContent = `t = ${S.t.toFixed(1)} s of ${S.replay.end.toFixed(1)} s simulated`;
  $("timeline").value = String(Math.round(1000 * S.t / Math.max(1e-9, S.replay.end)));
  if (S.t < S.replay.end) {
    $("c-outcome").textContent = "–";
  } else {
    S.finished = true;
    if (S.result) {
      $("c-outcome").textContent = S.result.success ? "assembled" : (/dead-lock|no progress/.test(S.result.outcome) ? "dead-lock" : "not built");
      $("c-outcome").title = S.result.outcome;
    }
  }
}

export function play(on) {
  if (S.t >= (S.replay ? S.replay.end : 0) && on) seek(0);
  S.playing = on;
  $("btn-play").textContent = on ? "❚❚ Pause" : "▶ Play";
}

let last = performance.now();
export function tick(now) {
  const dt = (now - last) / 1000;
  last = now;
  if (S.playing && S.replay) {
    seek(S.t + dt * Number($("speed").value));
    if (S.t >= S.replay.end) play(false);
  }
  requestAnimationFrame(tick);
}

