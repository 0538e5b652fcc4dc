// Library thumbnails: an isometric drawing of the cells on a 2D canvas (no WebGL needed).
// The viewer stands at +x +y above the floor, so cubes are painted from far (small x + y, low
// z) to near; each shows its top, +x and +y faces.

const COS30 = Math.cos(Math.PI / 6);

function project(p) { return [(p[0] - p[1]) * COS30, (p[0] + p[1]) * 0.5 - p[2]]; }

function faces(c) {
  const [x, y, z] = c;
  const h = 0.5;
  return [
    { shade: 1.0, pts: [[x - h, y - h, z + h], [x + h, y - h, z + h], [x + h, y + h, z + h], [x - h, y + h, z + h]] },
    { shade: 0.78, pts: [[x + h, y - h, z - h], [x + h, y + h, z - h], [x + h, y + h, z + h], [x + h, y - h, z + h]] },
    { shade: 0.6, pts: [[x - h, y + h, z - h], [x + h, y + h, z - h], [x + h, y + h, z + h], [x - h, y + h, z + h]] },
  ];
}

function shadeOf(hex, f) {
  const n = parseInt(hex.slice(1), 16);
  const ch = [(n >> 16) & 255, (n >> 8) & 255, n & 255].map((v) => Math.round(v * f));
  return `rgb(${ch[0]},${ch[1]},${ch[2]})`;
}

export function drawThumb(canvas, cells, colourOf = () => "#c8b79a") {
  const ctx = canvas.getContext("2d");
  ctx.clearRect(0, 0, canvas.width, canvas.height);
  if (!cells.length) return;
  const order = cells.map((c, i) => ({ c, i })).sort((a, b) =>
    (a.c[0] + a.c[1]) - (b.c[0] + b.c[1]) || a.c[2] - b.c[2]);
  const all = cells.flatMap((c) => faces(c).flatMap((f) => f.pts.map(project)));
  const xs = all.map((p) => p[0]);
  const ys = all.map((p) => p[1]);
  const [x0, x1, y0, y1] = [Math.min(...xs), Math.max(...xs), Math.min(...ys), Math.max(...ys)];
  const pad = 6;
  const s = Math.min((canvas.width - 2 * pad) / (x1 - x0), (canvas.height - 2 * pad) / (y1 - y0));
  const ox = (canvas.width - s * (x1 - x0)) / 2 - s * x0;
  const oy = (canvas.height - s * (y1 - y0)) / 2 - s * y0;
  ctx.lineJoin = "round";
  for (const { c, i } of order) {
    for (const f of faces(c)) {
      ctx.beginPath();
      f.pts.map(project).forEach((p, k) => (k ? ctx.lineTo : ctx.moveTo).call(ctx, ox + s * p[0], oy + s * p[1]));
      ctx.closePath();
      ctx.fillStyle = shadeOf(colourOf(c, i), f.shade);
      ctx.fill();
      ctx.strokeStyle = "rgba(20,22,28,0.55)";
      ctx.lineWidth = 0.8;
      ctx.stroke();
    }
  }
}
