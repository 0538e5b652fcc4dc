// The layer view: one z layer of the grid seen from above (x to the right, y up), drawn on a
// 2D canvas, so the piece can be edited without WebGL too. Click a square to add or remove
// that cell. Floor connectors are drawn on layer 0; the layer below shows faintly.

import { key } from "./model.js";

export class LayerView {
  constructor(canvas, model, colourOf) {
    this.canvas = canvas;
    this.model = model;
    this.colourOf = colourOf;          // (cell) -> css colour
    this.z = 0;
    this.extent = { min: [0, 0, 0], max: [7, 7, 5] };
    this.hover = null;
    this.enabled = true;
    const dpr = window.devicePixelRatio || 1;
    canvas.width = canvas.clientWidth * dpr;
    canvas.height = canvas.clientHeight * dpr;
    canvas.addEventListener("mousemove", (e) => { this.hover = this.cellAt(e); this.draw(); });
    canvas.addEventListener("mouseleave", () => { this.hover = null; this.draw(); });
    canvas.addEventListener("click", (e) => {
      const c = this.cellAt(e);
      if (c && this.enabled) this.model.toggle(c);
    });
  }
  setExtent(extent) { this.extent = extent; this.draw(); }
  setLayer(z) { this.z = Math.max(0, Math.min(this.extent.max[2], z)); this.draw(); return this.z; }
  _geometry() {
    const nx = this.extent.max[0] - this.extent.min[0] + 1;
    const ny = this.extent.max[1] - this.extent.min[1] + 1;
    const pad = 18 * (window.devicePixelRatio || 1);
    const size = Math.min((this.canvas.width - 2 * pad) / nx, (this.canvas.height - 2 * pad) / ny);
    return { nx, ny, pad, size };
  }
  // Client coordinates (CSS px) of the centre of square (x, y): for tests and tools.
  clientPoint(x, y) {
    const g = this._geometry();
    const r = this.canvas.getBoundingClientRect();
    const f = r.width / this.canvas.width;
    const px = g.pad + (x - this.extent.min[0] + 0.5) * g.size;
    const py = this.canvas.height - g.pad - (y - this.extent.min[1] + 0.5) * g.size;
    return [r.left + px * f, r.top + py * f];
  }
  cellAt(e) {
    const g = this._geometry();
    const r = this.canvas.getBoundingClientRect();
    const f = this.canvas.width / r.width;
    const px = (e.clientX - r.left) * f;
    const py = (e.clientY - r.top) * f;
    const x = Math.floor((px - g.pad) / g.size) + this.extent.min[0];
    const y = Math.floor((this.canvas.height - g.pad - py) / g.size) + this.extent.min[1];
    if (x < this.extent.min[0] || x > this.extent.max[0] || y < this.extent.min[1] || y > this.extent.max[1]) return null;
    return [x, y, this.z];
  }
  draw() {
    const ctx = this.canvas.getContext("2d");
    const g = this._geometry();
    const H = this.canvas.height;
    const dpr = window.devicePixelRatio || 1;
    ctx.clearRect(0, 0, this.canvas.width, H);
    const below = new Set(this.model.list().filter((c) => c[2] === this.z - 1).map(key));
    for (let i = 0; i < g.nx; i++) {
      for (let j = 0; j < g.ny; j++) {
        const x = this.extent.min[0] + i;
        const y = this.extent.min[1] + j;
        const px = g.pad + i * g.size;
        const py = H - g.pad - (j + 1) * g.size;
        const c = [x, y, this.z];
        ctx.fillStyle = "#2c323d";
        ctx.fillRect(px + 1, py + 1, g.size - 2, g.size - 2);
        if (this.z === 0) {  // a floor connector under every square of the floor layer
          ctx.beginPath();
          ctx.arc(px + g.size / 2, py + g.size / 2, g.size * 0.22, 0, 2 * Math.PI);
          ctx.strokeStyle = "#596273";
          ctx.lineWidth = 1.5 * dpr;
          ctx.stroke();
        }
        if (below.has(key([x, y, this.z - 1]))) {
          ctx.fillStyle = "rgba(200,183,154,0.25)";
          ctx.fillRect(px + 4 * dpr, py + 4 * dpr, g.size - 8 * dpr, g.size - 8 * dpr);
        }
        if (this.model.has(c)) {
          ctx.fillStyle = this.colourOf(c);
          ctx.fillRect(px + 2, py + 2, g.size - 4, g.size - 4);
        }
        if (this.hover && this.hover[0] === x && this.hover[1] === y && this.enabled) {
          ctx.strokeStyle = "#f2a65a";
          ctx.lineWidth = 2 * dpr;
          ctx.strokeRect(px + 2, py + 2, g.size - 4, g.size - 4);
        }
      }
    }
    ctx.fillStyle = "#9aa3b2";
    ctx.font = `${10 * dpr}px sans-serif`;
    ctx.fillText("x →", this.canvas.width - g.pad - 22 * dpr, H - 5 * dpr);
    ctx.fillText("y ↑", 3 * dpr, g.pad - 5 * dpr);
    ctx.fillText(`${this.extent.min[0]},${this.extent.min[1]}`, g.pad, H - 5 * dpr);
  }
}
