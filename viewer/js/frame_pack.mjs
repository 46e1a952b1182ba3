// Compact transfer of parsed frames from the worker to the page. Cloning tens
// of thousands of player objects between threads costs seconds for a whole game;
// packing the players of a batch into one Float32Array (moved, not copied) and
// rebuilding a frame's player objects only when it is drawn costs next to nothing.
// Float32 keeps the log's 4 decimals for positions (|x| < 60) and stamina.

const F = {
  side: 0, unum: 1, type: 2, state: 3, x: 4, y: 5, vx: 6, vy: 7, body: 8, neck: 9,
  px: 10, py: 11, viewQuality: 12, viewWidth: 13, focusDist: 14, focusDir: 15,
  stamina: 16, effort: 17, recovery: 18, capacity: 19, focusSide: 20, focusUnum: 21,
  nCounts: 22, counts: 23,
};
const MAX_COUNTS = 12;
export const STRIDE = F.counts + MAX_COUNTS;

const NUMERIC = ['unum', 'type', 'state', 'x', 'y', 'vx', 'vy', 'body', 'neck', 'px', 'py', 'viewWidth',
  'focusDist', 'focusDir', 'stamina', 'effort', 'recovery', 'capacity', 'focusUnum'];

const enc = (v) => (v === null || v === undefined ? NaN : v);
const dec = (v) => (Number.isNaN(v) ? null : v);
const sideCode = (s) => (s === 'l' ? 0 : s === 'r' ? 1 : NaN);
const sideName = (c) => (c === 0 ? 'l' : c === 1 ? 'r' : null);

// frames (parser output) -> { meta: [...], data: Float32Array, offsets, sizes }; send
// with postMessage(batch, [batch.data.buffer]).
export function packFrames(frames) {
  let n = 0;
  for (const f of frames) n += f.players.length;
  const data = new Float32Array(n * STRIDE);
  const meta = [];
  let o = 0;
  for (const f of frames) {
    meta.push({
      index: f.index, time: f.time, stopped: f.stopped, line: f.line, mode: f.mode,
      teams: f.teams, ball: f.ball, offset: o, size: f.players.length,
    });
    for (const p of f.players) {
      const b = o * STRIDE;
      data[b + F.side] = sideCode(p.side);
      for (const k of NUMERIC) data[b + F[k]] = enc(p[k]);
      data[b + F.viewQuality] = p.viewQuality === 'l' ? 0 : 1;
      data[b + F.focusSide] = sideCode(p.focusSide);
      const c = p.counts || [];
      const nc = Math.min(c.length, MAX_COUNTS);
      data[b + F.nCounts] = p.counts ? nc : -1;
      for (let k = 0; k < nc; k++) data[b + F.counts + k] = c[k];
      o++;
    }
  }
  return { meta, data };
}

function unpackPlayer(data, b) {
  const p = { side: sideName(data[b + F.side]) };
  for (const k of NUMERIC) p[k] = dec(data[b + F[k]]);
  p.viewQuality = data[b + F.viewQuality] === 0 ? 'l' : 'h';
  p.focusSide = sideName(data[b + F.focusSide]);
  const nc = data[b + F.nCounts];
  p.counts = nc < 0 ? null : Array.from(data.subarray(b + F.counts, b + F.counts + nc));
  return p;
}

// A frame whose players are rebuilt from the packed batch on each access.
class PackedFrame {
  constructor(m, data) {
    this.index = m.index;
    this.time = m.time;
    this.stopped = m.stopped;
    this.line = m.line;
    this.mode = m.mode;
    this.teams = m.teams;
    this.ball = m.ball;
    this.m_data = data.subarray(m.offset * STRIDE, (m.offset + m.size) * STRIDE);
  }

  get players() {
    const out = [];
    for (let b = 0; b < this.m_data.length; b += STRIDE) out.push(unpackPlayer(this.m_data, b));
    return out;
  }

  // Positions only, without building objects (heat maps over a whole game).
  forEachPosition(fn) {
    const d = this.m_data;
    for (let b = 0; b < d.length; b += STRIDE) fn(sideName(d[b + F.side]), d[b + F.state], d[b + F.x], d[b + F.y]);
  }
}

export function unpackFrames(batch) {
  return batch.meta.map((m) => new PackedFrame(m, batch.data));
}
