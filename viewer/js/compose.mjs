// Still pictures for reports: one moment, a strip of moments (every goal,
// every play-mode change, chosen cycles) or heat maps, composed on one canvas.
// Used by the page's window.__viewer.snapshot(), which viewer/snapshot.mjs calls
// from headless Chromium.

import { heatGrid } from './game_index.mjs';
import {
  drawField, drawFrame, drawHeatmap, drawHeader, fieldTransform, scoreLine, cycleLabel, teamLabel,
} from './render.mjs';

const ASPECT = 78 / 115; // field with margin
const TRAIL_FRAMES = 15;
const MAX_PANELS = 30;

export function ballTrail(frames, index, length = TRAIL_FRAMES) {
  const out = [];
  for (let i = index; i >= 0 && i > index - length; i--) {
    const b = frames[i].ball;
    const next = out[out.length - 1];
    // a jump (trainer move, kick-off reset) ends the trail
    if (next && Math.hypot(next.x - b.x, next.y - b.y) > 5) break;
    out.push({ x: b.x, y: b.y });
  }
  return out.reverse();
}

// Which frames a strip shows. spec: 'goals' | 'modes' | 'every:N' | '100,200,...'.
export function stripFrames(game, index, spec) {
  if (spec === 'goals') return index.goals.map((g) => g.frame);
  if (spec === 'modes') return index.modeChanges.slice();
  const every = /^every:(\d+)$/.exec(spec);
  if (every) {
    const n = Math.max(1, Number(every[1]));
    const out = [];
    for (let t = Math.ceil(index.minTime / n) * n; t <= index.maxTime; t += n) {
      const f = index.frameForCycle(t);
      if (f >= 0 && !out.includes(f)) out.push(f);
    }
    return out;
  }
  if (/^\d+(,\d+)*$/.test(spec)) {
    return spec.split(',').map((c) => index.frameForCycle(Number(c))).filter((f) => f >= 0);
  }
  throw new Error(`unknown strip "${spec}" (use goals, modes, every:N or a list of cycles)`);
}

function framePanel(game, frameIdx, selected) {
  const f = game.frames[frameIdx];
  return {
    title: scoreLine(f.teams),
    sub: `cycle ${cycleLabel(f)} · ${f.mode || '–'}`,
    meta: { index: f.index, time: f.time, stopped: f.stopped, mode: f.mode, score: [f.teams.l.score, f.teams.r.score] },
    draw(ctx, tf) {
      drawField(ctx, tf, game.header.serverParam);
      return drawFrame(ctx, tf, {
        frame: f, trail: ballTrail(game.frames, frameIdx), selected,
        serverParam: game.header.serverParam, playerTypes: game.header.playerTypes,
      });
    },
  };
}

function heatPanel(game, what) {
  const grid = heatGrid(game.frames, what);
  const last = game.frames[game.frames.length - 1];
  const name = what === 'ball' ? 'ball' : teamLabel(last?.teams[what].name) + (what === 'l' ? ' (left)' : ' (right)');
  const rgb = what === 'ball' ? [255, 40, 0] : what === 'l' ? [255, 150, 0] : [0, 120, 255];
  return {
    title: `Heat map: ${name}`,
    sub: `${game.frames.length} frames · ${last ? scoreLine(last.teams) : ''}`,
    meta: { heatmap: what, samples: grid.total },
    draw(ctx, tf) {
      drawField(ctx, tf, game.header.serverParam);
      drawHeatmap(ctx, tf, grid, rgb);
      return null;
    },
  };
}

// opts: { frame | cycle, strip, heatmap ('ball'|'l'|'r'|'all'), width, select: 'l3' }
// Returns { canvas, panels: [meta...], drawn } (drawn: positions of the first panel).
export function composeSnapshot(game, index, opts, document) {
  if (!game.frames.length) throw new Error('the log has no show frames');
  const selected = parseSelect(opts.select);
  let panels;
  if (opts.heatmap) {
    const which = opts.heatmap === 'all' || opts.heatmap === true ? ['ball', 'l', 'r'] : [opts.heatmap];
    for (const w of which) if (!['ball', 'l', 'r'].includes(w)) throw new Error(`unknown heat map "${w}"`);
    panels = which.map((w) => heatPanel(game, w));
  } else if (opts.strip) {
    const frames = stripFrames(game, index, String(opts.strip));
    if (!frames.length) throw new Error(`no frames for strip "${opts.strip}" in this log`);
    panels = frames.slice(0, MAX_PANELS).map((i) => framePanel(game, i, selected));
  } else {
    let fi = opts.frame;
    if (fi === undefined || fi === null) {
      if (opts.cycle === undefined || opts.cycle === null) fi = game.frames.length - 1;
      else fi = index.frameForCycle(Number(opts.cycle));
    }
    if (fi < 0 || fi >= game.frames.length) {
      throw new Error(`cycle ${opts.cycle} is not in the log (cycles ${index.minTime}..${index.maxTime})`);
    }
    panels = [framePanel(game, fi, selected)];
  }
  const cols = Math.min(panels.length, opts.columns || 3);
  const rows = Math.ceil(panels.length / cols);
  const panelW = Math.round(opts.width || (panels.length === 1 ? 1200 : 640));
  const headerH = Math.max(24, Math.round(panelW * 0.035));
  const fieldH = Math.round(panelW * ASPECT);
  const panelH = headerH + fieldH;
  const gap = panels.length > 1 ? 6 : 0;
  const canvas = document.createElement('canvas');
  canvas.width = cols * panelW + (cols - 1) * gap;
  canvas.height = rows * panelH + (rows - 1) * gap;
  const ctx = canvas.getContext('2d');
  ctx.fillStyle = '#10231a';
  ctx.fillRect(0, 0, canvas.width, canvas.height);
  let firstDrawn = null;
  panels.forEach((p, k) => {
    const x = (k % cols) * (panelW + gap);
    const y = Math.floor(k / cols) * (panelH + gap);
    drawHeader(ctx, x, y, panelW, headerH, p.title, p.sub);
    ctx.save();
    ctx.beginPath();
    ctx.rect(x, y + headerH, panelW, fieldH);
    ctx.clip();
    const drawn = p.draw(ctx, fieldTransform(panelW, fieldH, x, y + headerH));
    ctx.restore();
    if (k === 0) firstDrawn = drawn;
  });
  return { canvas, panels: panels.map((p) => p.meta), drawn: firstDrawn };
}

export function parseSelect(s) {
  if (!s) return null;
  const m = /^([lr])\s*(\d+)$/.exec(String(s));
  if (!m) throw new Error(`bad player "${s}" (use e.g. l3 or r10)`);
  return { side: m[1], unum: Number(m[2]) };
}
