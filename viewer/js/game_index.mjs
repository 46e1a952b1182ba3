// Navigation and summary data derived from parsed frames: play-mode changes,
// goals, cycle -> frame lookup, and position heat maps. Grows incrementally as
// frames arrive from the worker. Shared by the page, the snapshot tool and tests.

import { STATE } from './rcg_parser.mjs';

// Frames before a goal at which "next goal" lands, so the attack can be watched.
export const GOAL_LEAD_FRAMES = 20;

// A goal that is scored gives a new goal_X mode; a score that rises without one
// (a log from another tool, penalty shoot-outs) still counts, unless a goal of
// the same side was seen within this many frames.
const SCORE_CHANGE_WINDOW = 60;

export class GameIndex {
  constructor() {
    this.frameCount = 0;
    this.modeChanges = [];   // frame indices where the play mode differs from the frame before
    this.goals = [];         // { frame, side, kind: 'goal'|'penalty' }
    this.cycleFirst = new Map(); // show time -> first frame index with that time
    this.minTime = Infinity;
    this.maxTime = -Infinity;
    this.m_prev = null;
  }

  add(frames) {
    for (const f of frames) {
      const prev = this.m_prev;
      if (!prev || f.mode !== prev.mode) {
        this.modeChanges.push(f.index);
        if (prev) this.m_goalFromMode(f);
      }
      if (prev) this.m_goalFromScore(prev, f);
      if (!this.cycleFirst.has(f.time)) this.cycleFirst.set(f.time, f.index);
      if (f.time < this.minTime) this.minTime = f.time;
      if (f.time > this.maxTime) this.maxTime = f.time;
      this.m_prev = f;
      this.frameCount = f.index + 1;
    }
  }

  m_goalFromMode(f) {
    const m = /^(goal|penalty_score)_([lr])$/.exec(f.mode);
    if (m) this.goals.push({ frame: f.index, side: m[2], kind: m[1] === 'goal' ? 'goal' : 'penalty' });
  }

  m_goalFromScore(prev, f) {
    for (const side of ['l', 'r']) {
      const rose = f.teams[side].score > prev.teams[side].score;
      if (!rose) continue;
      const seen = this.goals.some((g) => g.side === side && g.kind === 'goal'
        && Math.abs(g.frame - f.index) <= SCORE_CHANGE_WINDOW);
      if (!seen) this.goals.push({ frame: f.index, side, kind: 'goal' });
    }
  }

  // First frame showing cycle `time`, or the first frame after it; -1 if none.
  frameForCycle(time) {
    const exact = this.cycleFirst.get(time);
    if (exact !== undefined) return exact;
    let best = -1;
    let bestTime = Infinity;
    for (const [t, i] of this.cycleFirst) {
      if (t > time && t < bestTime) { best = i; bestTime = t; }
    }
    return best;
  }

  nextModeChange(cur) { return this.modeChanges.find((i) => i > cur) ?? -1; }

  prevModeChange(cur) {
    for (let k = this.modeChanges.length - 1; k >= 0; k--) if (this.modeChanges[k] < cur) return this.modeChanges[k];
    return -1;
  }

  goalTarget(g) { return Math.max(0, g.frame - GOAL_LEAD_FRAMES); }

  nextGoal(cur) {
    const g = this.goals.find((x) => this.goalTarget(x) > cur);
    return g ? this.goalTarget(g) : -1;
  }

  prevGoal(cur) {
    for (let k = this.goals.length - 1; k >= 0; k--) {
      const t = this.goalTarget(this.goals[k]);
      if (t < cur) return t;
    }
    return -1;
  }
}

export function isConnected(p) { return p.state !== 0; }
export function isGoalie(p) { return (p.state & STATE.GOALIE) !== 0; }

// Counts of positions on a grid of cell_m cells over the whole area (pitch plus
// margin). what: 'ball', 'l' or 'r'. Returns { cols, rows, cellM, x0, y0, cells, total, max }.
export function heatGrid(frames, what, cellM = 1.5) {
  const x0 = -57.5;
  const y0 = -39;
  const cols = Math.ceil(115 / cellM);
  const rows = Math.ceil(78 / cellM);
  const cells = new Float32Array(cols * rows);
  let total = 0;
  const addAt = (x, y) => {
    const c = Math.floor((x - x0) / cellM);
    const r = Math.floor((y - y0) / cellM);
    if (c < 0 || r < 0 || c >= cols || r >= rows) return;
    cells[r * cols + c] += 1;
    total++;
  };
  for (const f of frames) {
    if (what === 'ball') {
      addAt(f.ball.x, f.ball.y);
    } else if (f.forEachPosition) {
      f.forEachPosition((side, state, x, y) => { if (side === what && state !== 0) addAt(x, y); });
    } else {
      for (const p of f.players) if (p.side === what && isConnected(p)) addAt(p.x, p.y);
    }
  }
  const blurred = blur(cells, cols, rows);
  let max = 0;
  for (const v of blurred) if (v > max) max = v;
  return { cols, rows, cellM, x0, y0, cells: blurred, total, max };
}

// Two passes of a 3x3 box blur so single cells become soft spots.
function blur(src, cols, rows) {
  let a = src;
  for (let pass = 0; pass < 2; pass++) {
    const b = new Float32Array(a.length);
    for (let r = 0; r < rows; r++) {
      for (let c = 0; c < cols; c++) {
        let s = 0;
        let n = 0;
        for (let dr = -1; dr <= 1; dr++) {
          const rr = r + dr;
          if (rr < 0 || rr >= rows) continue;
          for (let dc = -1; dc <= 1; dc++) {
            const cc = c + dc;
            if (cc < 0 || cc >= cols) continue;
            s += a[rr * cols + cc];
            n++;
          }
        }
        b[r * cols + c] = s / n;
      }
    }
    a = b;
  }
  return a;
}
