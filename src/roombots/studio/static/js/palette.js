// Colours: one per metamodule in seeding order (the plan and the assembled piece agree), the
// editor's neutral cell colour, and the refusal's red.

export const PLAN_COLOURS = [
  "#4e79a7", "#f28e2b", "#59a14f", "#e15759", "#76b7b2", "#edc948", "#b07aa1", "#ff9da7",
  "#9c755f", "#8cd17d", "#499894", "#f1ce63", "#86bcb6", "#d37295", "#a0cbe8", "#ffbe7d",
];
export const EDIT_COLOUR = "#c8b79a";
export const REFUSED_COLOUR = "#e5534b";
export const SPARE_COLOUR = "#9aa3b2";
export const planColour = (i) => PLAN_COLOURS[i % PLAN_COLOURS.length];
