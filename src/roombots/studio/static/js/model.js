// The edited piece: a set of integer cells (x, y, z; 110 mm cubes, z = 0 on the floor) with
// undo / redo. Every change is one history entry: a click adds or removes one cell; loading a
// piece replaces the whole set in one entry.

export const key = (c) => `${c[0]},${c[1]},${c[2]}`;
export const unkey = (k) => k.split(",").map(Number);

export class VoxelModel {
  constructor() {
    this.cells = new Set();
    this.undoStack = [];
    this.redoStack = [];
    this.listeners = [];
  }
  onChange(fn) { this.listeners.push(fn); }
  _emit() { for (const fn of this.listeners) fn(this); }
  has(c) { return this.cells.has(key(c)); }
  list() { return [...this.cells].map(unkey).sort((a, b) => a[0] - b[0] || a[1] - b[1] || a[2] - b[2]); }
  get size() { return this.cells.size; }

  _apply(before, after) {
    this.undoStack.push({ before, after });
    this.redoStack = [];
    this.cells = new Set(after);
    this._emit();
  }
  add(c) {
    if (c[2] < 0 || this.has(c)) return false;
    this._apply([...this.cells], [...this.cells, key(c)]);
    return true;
  }
  remove(c) {
    if (!this.has(c)) return false;
    const k = key(c);
    this._apply([...this.cells], [...this.cells].filter((v) => v !== k));
    return true;
  }
  toggle(c) { return this.has(c) ? this.remove(c) : this.add(c); }
  replace(cells) { this._apply([...this.cells], cells.map(key)); }
  undo() {
    const step = this.undoStack.pop();
    if (!step) return false;
    this.redoStack.push(step);
    this.cells = new Set(step.before);
    this._emit();
    return true;
  }
  redo() {
    const step = this.redoStack.pop();
    if (!step) return false;
    this.undoStack.push(step);
    this.cells = new Set(step.after);
    this._emit();
    return true;
  }
  bounds(margin = 0) {
    const cs = this.list();
    if (!cs.length) return { min: [0, 0, 0], max: [0, 0, 0] };
    const min = [0, 1, 2].map((i) => Math.min(...cs.map((c) => c[i])) - margin);
    const max = [0, 1, 2].map((i) => Math.max(...cs.map((c) => c[i])) + margin);
    return { min, max };
  }
}
