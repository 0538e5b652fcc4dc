// Shared state of the page: the edited piece, the plan, the job and its replay, and the small
// helpers every part uses.

import { goalDocument } from "./api.js";
import { LayerView } from "./layers.js";
import { key, VoxelModel } from "./model.js";
import { EDIT_COLOUR, planColour, REFUSED_COLOUR } from "./palette.js";

export const $ = (id) => document.getElementById(id);
export const model = new VoxelModel();
export const S = {
  plan: null, planOf: new Map(), refusal: null, job: null, result: null, replay: null,
  t: 0, playing: false, finished: false, mode: "edit", library: [], view: null, robots: null,
  meshes: null, webgl: false, ready: false, layer: 0, extent: { min: [0, 0, 0], max: [7, 7, 4] },
};

export function colourOf(c) {
  const k = key(c);
  if (S.refusal && S.refusal.cells.has(k)) return REFUSED_COLOUR;
  if (S.planOf.has(k)) return planColour(S.planOf.get(k));
  return EDIT_COLOUR;
}

export const layers = new LayerView($("layers"), model, colourOf);

export function status(el, text, cls = "") { el.className = `status ${cls}`; el.innerHTML = text; }
export const esc = (s) => String(s).replace(/[&<>"]/g, (ch) => ({ "&": "&amp;", "<": "&lt;", ">": "&gt;", '"': "&quot;" })[ch]);

export function goal() { return goalDocument($("goal-name").value.trim() || "piece", model.list()); }
