// The editor side: the extent of the grid, drawing the piece in both views, the library, the
// plan and the refusal.

import { api } from "./api.js";
import { editMode } from "./assembly.js";
import { key } from "./model.js";
import { planColour } from "./palette.js";
import { $, colourOf, esc, goal, layers, model, S, status } from "./state.js";
import { drawThumb } from "./thumbs.js";

function computeExtent() {
  const b = model.bounds(1);
  const min = [Math.min(0, b.min[0]), Math.min(0, b.min[1]), 0];
  const max = [Math.max(7, b.max[0]), Math.max(7, b.max[1]), Math.max(4, b.max[2])];
  return { min, max };
}

export function redraw(reframe = false) {
  const ext = computeExtent();
  const grew = ext.min.some((v, i) => v !== S.extent.min[i]) || ext.max.some((v, i) => v !== S.extent.max[i]);
  S.extent = ext;
  layers.setExtent(ext);
  $("cell-count").textContent = model.size % 4 ? `${model.size} cells (not a multiple of 4)`
    : `${model.size} cells · ${model.size / 4} metamodules`;
  if (!S.view) return;
  if (grew || reframe) S.view.setFloor([ext.min[0], ext.min[1]], [ext.max[0], ext.max[1]]);
  if (reframe) S.view.frame(ext.min, model.size ? model.bounds(0).max : ext.max);
  S.view.setLayer(S.layer, ext.min, ext.max);
  S.view.setCells(S.mode === "edit" ? model.list() : [], colourOf);
  const badges = [];
  if (S.plan && S.mode === "edit") {
    S.plan.seeds.forEach((s, i) => {
      const p = [0, 1, 2].map((a) => s.cells.reduce((sum, c) => sum + c[a], 0) / s.cells.length);
      badges.push({ text: String(i + 1), colour: planColour(i), point: p });
    });
  }
  S.view.setBadges(badges);
}

export function clearPlan() {
  S.plan = null; S.planOf = new Map(); S.refusal = null;
  $("plan-list").innerHTML = "";
  $("refusal").hidden = true;
  if (S.view) S.view.pin(null);
  $("dl-recipe").disabled = true;
}

model.onChange(() => {
  clearPlan();
  status($("plan-status"), "Press <b>Plan</b> to decompose the piece into metamodules.");
  redraw();
});


// ---- library -------------------------------------------------------------------------
export async function loadLibrary() {
  const lib = await api("/api/furniture");
  $("planner").textContent = `planner: ${lib.planner}`;
  S.library = lib.furniture;
  const box = $("library");
  box.innerHTML = "";
  for (const piece of lib.furniture) {
    const g = await api(`/api/furniture/${encodeURIComponent(piece.name)}`);
    const card = document.createElement("div");
    card.className = "thumb";
    card.dataset.name = piece.name;
    card.title = piece.description || piece.name;
    const cv = document.createElement("canvas");
    cv.width = 220; cv.height = 160;
    card.append(cv);
    card.insertAdjacentHTML("beforeend", `<div class="name">${esc(piece.name)}</div><div class="meta">${piece.cells} cells · ${piece.metamodules} metamodules</div>`);
    drawThumb(cv, g.cells);
    card.addEventListener("click", () => openPiece(piece.name, g));
    box.append(card);
  }
  return lib.furniture;
}

export function openPiece(name, g) {
  editMode();
  $("goal-name").value = name;
  model.replace(g.cells);
  for (const c of document.querySelectorAll(".thumb")) c.classList.toggle("on", c.dataset.name === name);
  redraw(true);
}

// ---- plan ----------------------------------------------------------------------------
export async function plan() {
  editMode();
  const type = $("type").value;
  status($("plan-status"), `planning ${model.size} cells for ${type}…`);
  try {
    const doc = await api("/api/plan", { goal: goal(), type });
    S.plan = doc; S.refusal = null; S.planOf = new Map();
    doc.seeds.forEach((s, i) => s.cells.forEach((c) => S.planOf.set(key(c), i)));
    $("plan-list").innerHTML = doc.seeds.map((s, i) =>
      `<li><span class="swatch" style="background:${planColour(i)}">${i + 1}</span>${esc(s.shape)} · foot (${s.foot.cell.join(", ")})</li>`).join("");
    status($("plan-status"), `${doc.metamodules} metamodules of ${esc(doc.type)}, seeding order numbered${doc.planner ? ` <span class="small">(${esc(doc.planner)})</span>` : ""}.`, "good");
    $("dl-recipe").disabled = false;
  } catch (e) {
    refuse(e.message);
  }
  redraw();
}

export function refuse(message) {
  const found = [...message.matchAll(/\[(-?\d+),\s*(-?\d+),\s*(-?\d+)\]/g)].map((m) => [+m[1], +m[2], +m[3]]);
  const own = found.filter((c) => model.has(c));
  S.refusal = { message, cells: new Set(own.map(key)) };
  status($("plan-status"), esc(message), "bad");
  const el = $("refusal");
  el.textContent = message;
  el.hidden = false;
  const anchor = own.length ? own[0] : model.bounds(0).max;
  if (S.view) S.view.pin(el, anchor); else { el.style.left = "20px"; el.style.top = "60px"; }
}

