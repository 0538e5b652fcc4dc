// Replay of a run: keyframed hemisphere poses (GET /api/jobs/{id}/files/replay), interpolated
// at any time (position linearly, orientation by slerp), and the live counters: moves (every
// move_start), collisions (every abort) and seeds filled up to that time.

function lower(times, t) {       // number of entries <= t in a sorted array
  let lo = 0, hi = times.length;
  while (lo < hi) { const mid = (lo + hi) >> 1; if (times[mid] <= t) lo = mid + 1; else hi = mid; }
  return lo;
}

function slerp(a, b, f) {
  let dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
  const s = dot < 0 ? -1 : 1;
  dot *= s;
  if (dot > 0.9995) {
    const q = a.map((v, i) => v + f * (s * b[i] - v));
    const n = Math.hypot(...q);
    return q.map((v) => v / n);
  }
  const th = Math.acos(dot);
  const wa = Math.sin((1 - f) * th) / Math.sin(th);
  const wb = s * Math.sin(f * th) / Math.sin(th);
  return a.map((v, i) => wa * v + wb * b[i]);
}

export class Replay {
  constructor(doc) {
    this.doc = doc;
    this.end = doc.end_t;
    this.ids = Object.keys(doc.tracks).map(Number).sort((a, b) => a - b);
    this.times = {};
    for (const id of this.ids) this.times[id] = doc.tracks[id].map((k) => k[0]);
    const of = (kind) => doc.counters.filter((c) => c[1] === kind).map((c) => c[0]).sort((a, b) => a - b);
    this.moveTimes = of("move");
    this.collisionTimes = of("collision");
    this.seedTimes = of("seed");
  }
  counts(t) {
    return { moves: lower(this.moveTimes, t), collisions: lower(this.collisionTimes, t), seeds: lower(this.seedTimes, t) };
  }
  // Poses of metamodule id's eight hemispheres at time t: [[px, py, pz, qx, qy, qz, qw], ...].
  poses(id, t) {
    const keys = this.doc.tracks[id];
    const k = lower(this.times[id], t);
    if (k === 0) return keys[0][1];
    if (k >= keys.length) return keys[keys.length - 1][1];
    const [t0, a] = keys[k - 1];
    const [t1, b] = keys[k];
    const f = t1 > t0 ? (t - t0) / (t1 - t0) : 1;
    return a.map((pa, h) => {
      const pb = b[h];
      const pos = [0, 1, 2].map((i) => pa[i] + f * (pb[i] - pa[i]));
      return pos.concat(slerp(pa.slice(3), pb.slice(3), f));
    });
  }
}
