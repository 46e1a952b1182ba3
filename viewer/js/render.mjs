// Canvas 2D drawing of the pitch, one frame of a game, heat maps and the
// score header used in snapshots. Field coordinates are rcssserver's: metres,
// origin at the centre spot, x to the right goal, y downwards, angles in degrees
// clockwise on screen — so a field direction maps to the canvas without a flip.

import { STATE } from './rcg_parser.mjs';

export const FIELD = Object.freeze({
  length: 105, width: 68, margin: 5,
  centreCircleR: 9.15, penaltyAreaLength: 16.5, penaltyAreaWidth: 40.32,
  goalAreaLength: 5.5, goalAreaWidth: 18.32, goalWidth: 14.02, goalDepth: 2.44,
  penaltySpot: 11, cornerArcR: 1, postR: 0.06,
});

export const COLORS = Object.freeze({
  grass: '#2f8a3b', grassStripe: '#2b8036', outside: '#276f31', line: 'rgba(255,255,255,0.9)',
  left: '#ffd21f', leftGoalie: '#43e843', right: '#3cc6ff', rightGoalie: '#ff8fe3',
  disconnected: '#8a8a8a', ball: '#ffffff', outline: '#111111', selected: '#ffffff',
  cone: 'rgba(255,255,255,0.13)', coneEdge: 'rgba(255,255,255,0.45)', trail: '255,255,255',
  kick: '#ffffff', tackle: '#ff3030', catch: '#ff00ff', header: '#14361b', headerText: '#ffffff',
});

const VIEW_CONE_LENGTH_M = 60;
const PLAYER_DRAW_RADIUS_M = 1.2;   // drawn larger than the real 0.3 m so numbers fit
const BALL_DRAW_RADIUS_M = 0.45;

// Maps field metres to canvas pixels for a drawing area of width x height
// (CSS pixels) whose top-left corner is (left, top). The whole area including
// the 5 m margin is fitted and centred.
export function fieldTransform(width, height, left = 0, top = 0) {
  const spanX = FIELD.length + 2 * FIELD.margin;
  const spanY = FIELD.width + 2 * FIELD.margin;
  const scale = Math.min(width / spanX, height / spanY);
  return { scale, originX: left + width / 2, originY: top + height / 2 };
}

export function toCanvas(tf, x, y) {
  return { x: tf.originX + x * tf.scale, y: tf.originY + y * tf.scale };
}

export function toField(tf, px, py) {
  return { x: (px - tf.originX) / tf.scale, y: (py - tf.originY) / tf.scale };
}

export function playerRadiusPx(tf) { return Math.max(6, PLAYER_DRAW_RADIUS_M * tf.scale); }

export function teamColor(side, goalie) {
  if (side === 'l') return goalie ? COLORS.leftGoalie : COLORS.left;
  return goalie ? COLORS.rightGoalie : COLORS.right;
}

export function drawField(ctx, tf, serverParam = {}) {
  const s = tf.scale;
  const L = FIELD.length / 2;
  const W = FIELD.width / 2;
  const M = FIELD.margin;
  const goalHalf = (Number(serverParam.goal_width) || FIELD.goalWidth) / 2;
  const X = (x) => tf.originX + x * s;
  const Y = (y) => tf.originY + y * s;

  ctx.save();
  ctx.fillStyle = COLORS.outside;
  ctx.fillRect(X(-L - M), Y(-W - M), (2 * L + 2 * M) * s, (2 * W + 2 * M) * s);
  // mowing stripes, 10 of them across the length
  const stripe = (2 * L) / 10;
  for (let k = 0; k < 10; k++) {
    ctx.fillStyle = k % 2 ? COLORS.grassStripe : COLORS.grass;
    ctx.fillRect(X(-L + k * stripe), Y(-W), stripe * s + 0.5, 2 * W * s);
  }

  ctx.strokeStyle = COLORS.line;
  ctx.fillStyle = COLORS.line;
  ctx.lineWidth = Math.max(1, 0.12 * s);
  ctx.beginPath();
  ctx.rect(X(-L), Y(-W), 2 * L * s, 2 * W * s);
  ctx.moveTo(X(0), Y(-W));
  ctx.lineTo(X(0), Y(W));
  ctx.moveTo(X(FIELD.centreCircleR), Y(0));
  ctx.arc(X(0), Y(0), FIELD.centreCircleR * s, 0, 2 * Math.PI);
  for (const dir of [-1, 1]) {
    const gx = dir * L;
    const pa = FIELD.penaltyAreaLength;
    const paw = FIELD.penaltyAreaWidth / 2;
    const ga = FIELD.goalAreaLength;
    const gaw = FIELD.goalAreaWidth / 2;
    ctx.moveTo(X(gx), Y(-paw));
    ctx.lineTo(X(gx - dir * pa), Y(-paw));
    ctx.lineTo(X(gx - dir * pa), Y(paw));
    ctx.lineTo(X(gx), Y(paw));
    ctx.moveTo(X(gx), Y(-gaw));
    ctx.lineTo(X(gx - dir * ga), Y(-gaw));
    ctx.lineTo(X(gx - dir * ga), Y(gaw));
    ctx.lineTo(X(gx), Y(gaw));
    // penalty arc: the part of the circle around the spot outside the area
    const spotX = gx - dir * FIELD.penaltySpot;
    const cut = Math.acos((FIELD.penaltyAreaLength - FIELD.penaltySpot) / FIELD.centreCircleR);
    const mid = dir > 0 ? Math.PI : 0;
    ctx.moveTo(X(spotX) + Math.cos(mid - cut) * FIELD.centreCircleR * s,
      Y(0) + Math.sin(mid - cut) * FIELD.centreCircleR * s);
    ctx.arc(X(spotX), Y(0), FIELD.centreCircleR * s, mid - cut, mid + cut);
  }
  // corner arcs
  const corners = [[-L, -W, 0], [L, -W, Math.PI / 2], [L, W, Math.PI], [-L, W, 1.5 * Math.PI]];
  for (const [cx, cy, a0] of corners) {
    ctx.moveTo(X(cx) + Math.cos(a0) * FIELD.cornerArcR * s, Y(cy) + Math.sin(a0) * FIELD.cornerArcR * s);
    ctx.arc(X(cx), Y(cy), FIELD.cornerArcR * s, a0, a0 + Math.PI / 2);
  }
  ctx.stroke();

  // spots
  const spotR = Math.max(1.2, 0.22 * s);
  for (const x of [0, -L + FIELD.penaltySpot, L - FIELD.penaltySpot]) {
    ctx.beginPath();
    ctx.arc(X(x), Y(0), spotR, 0, 2 * Math.PI);
    ctx.fill();
  }

  // goals behind the goal lines
  for (const dir of [-1, 1]) {
    const gx = dir * L;
    ctx.fillStyle = 'rgba(0,0,0,0.35)';
    ctx.fillRect(dir > 0 ? X(gx) : X(gx - FIELD.goalDepth), Y(-goalHalf), FIELD.goalDepth * s, 2 * goalHalf * s);
    ctx.strokeStyle = '#ffffff';
    ctx.lineWidth = Math.max(1.5, 0.2 * s);
    ctx.beginPath();
    ctx.moveTo(X(gx), Y(-goalHalf));
    ctx.lineTo(X(gx + dir * FIELD.goalDepth), Y(-goalHalf));
    ctx.lineTo(X(gx + dir * FIELD.goalDepth), Y(goalHalf));
    ctx.lineTo(X(gx), Y(goalHalf));
    ctx.stroke();
    ctx.fillStyle = '#ffffff';
    for (const py of [-goalHalf, goalHalf]) {
      ctx.beginPath();
      ctx.arc(X(gx), Y(py), Math.max(1.5, 0.25 * s), 0, 2 * Math.PI);
      ctx.fill();
    }
  }
  ctx.restore();
}

const rad = (deg) => (deg * Math.PI) / 180;

function drawViewCone(ctx, tf, p, serverParam) {
  const c = toCanvas(tf, p.x, p.y);
  const face = rad(p.body + p.neck);
  const half = rad(p.viewWidth / 2);
  const len = VIEW_CONE_LENGTH_M * tf.scale;
  ctx.save();
  // keep the cone on the field and its margin
  const a = toCanvas(tf, -FIELD.length / 2 - FIELD.margin, -FIELD.width / 2 - FIELD.margin);
  ctx.beginPath();
  ctx.rect(a.x, a.y, (FIELD.length + 2 * FIELD.margin) * tf.scale, (FIELD.width + 2 * FIELD.margin) * tf.scale);
  ctx.clip();
  ctx.fillStyle = COLORS.cone;
  ctx.strokeStyle = COLORS.coneEdge;
  ctx.lineWidth = 1;
  ctx.beginPath();
  ctx.moveTo(c.x, c.y);
  ctx.arc(c.x, c.y, len, face - half, face + half);
  ctx.closePath();
  ctx.fill();
  ctx.stroke();
  // everything within visible_distance is seen whatever the direction
  const vis = (Number(serverParam.visible_distance) || 3) * tf.scale;
  ctx.beginPath();
  ctx.arc(c.x, c.y, vis, 0, 2 * Math.PI);
  ctx.stroke();
  ctx.restore();
}

function drawPlayerExtras(ctx, tf, p, players, playerTypes) {
  const c = toCanvas(tf, p.x, p.y);
  ctx.save();
  ctx.lineWidth = 1;
  // kickable area (real size) of this player's type
  const pt = playerTypes?.[p.type];
  if (pt && typeof pt.player_size === 'number' && typeof pt.kickable_margin === 'number') {
    ctx.strokeStyle = 'rgba(255,255,255,0.8)';
    ctx.setLineDash([3, 3]);
    ctx.beginPath();
    ctx.arc(c.x, c.y, (pt.player_size + pt.kickable_margin) * tf.scale, 0, 2 * Math.PI);
    ctx.stroke();
    ctx.setLineDash([]);
  }
  if (p.px !== null && p.py !== null) {  // pointing arm
    const t = toCanvas(tf, p.px, p.py);
    ctx.strokeStyle = '#ffef8a';
    ctx.setLineDash([6, 4]);
    ctx.beginPath();
    ctx.moveTo(c.x, c.y);
    ctx.lineTo(t.x, t.y);
    ctx.stroke();
    ctx.setLineDash([]);
  }
  if (p.focusDist) {  // focus point, relative to the face direction
    const a = rad(p.body + p.neck + (p.focusDir || 0));
    const f = toCanvas(tf, p.x + p.focusDist * Math.cos(a), p.y + p.focusDist * Math.sin(a));
    ctx.strokeStyle = '#ffffff';
    ctx.beginPath();
    ctx.moveTo(f.x - 4, f.y - 4); ctx.lineTo(f.x + 4, f.y + 4);
    ctx.moveTo(f.x + 4, f.y - 4); ctx.lineTo(f.x - 4, f.y + 4);
    ctx.stroke();
  }
  if (p.focusSide && p.focusUnum) {  // attentionto
    const q = players.find((o) => o.side === p.focusSide && o.unum === p.focusUnum);
    if (q) {
      const t = toCanvas(tf, q.x, q.y);
      ctx.strokeStyle = 'rgba(255,255,255,0.7)';
      ctx.setLineDash([2, 4]);
      ctx.beginPath();
      ctx.moveTo(c.x, c.y);
      ctx.lineTo(t.x, t.y);
      ctx.stroke();
      ctx.setLineDash([]);
    }
  }
  ctx.restore();
}

function staminaColor(ratio) {
  if (ratio > 0.6) return '#3ee06a';
  if (ratio > 0.3) return '#ffb020';
  return '#ff3b3b';
}

function drawPlayer(ctx, tf, p, opts) {
  const c = toCanvas(tf, p.x, p.y);
  const r = playerRadiusPx(tf);
  const connected = p.state !== 0;
  const goalie = (p.state & STATE.GOALIE) !== 0;
  ctx.save();
  // state rings: kick, tackle, catch
  const ring = (p.state & STATE.TACKLE) || (p.state & STATE.TACKLE_FAULT) ? COLORS.tackle
    : (p.state & STATE.CATCH) ? COLORS.catch
      : (p.state & STATE.KICK) ? COLORS.kick : null;
  if (ring) {
    ctx.strokeStyle = ring;
    ctx.lineWidth = 2;
    ctx.beginPath();
    ctx.arc(c.x, c.y, r + 3, 0, 2 * Math.PI);
    ctx.stroke();
  }
  ctx.fillStyle = connected ? teamColor(p.side, goalie) : COLORS.disconnected;
  ctx.globalAlpha = connected ? 1 : 0.5;
  ctx.strokeStyle = opts.selected ? COLORS.selected : COLORS.outline;
  ctx.lineWidth = opts.selected ? 2.5 : 1.2;
  ctx.beginPath();
  ctx.arc(c.x, c.y, r, 0, 2 * Math.PI);
  ctx.fill();
  ctx.stroke();
  if (goalie) {  // goalie: second ring inside
    ctx.strokeStyle = COLORS.outline;
    ctx.lineWidth = 1;
    ctx.beginPath();
    ctx.arc(c.x, c.y, r * 0.78, 0, 2 * Math.PI);
    ctx.stroke();
  }
  // body direction
  const b = rad(p.body);
  ctx.strokeStyle = COLORS.outline;
  ctx.lineWidth = Math.max(1.5, r * 0.22);
  ctx.beginPath();
  ctx.moveTo(c.x + Math.cos(b) * r * 0.55, c.y + Math.sin(b) * r * 0.55);
  ctx.lineTo(c.x + Math.cos(b) * r, c.y + Math.sin(b) * r);
  ctx.stroke();
  // uniform number
  ctx.fillStyle = COLORS.outline;
  ctx.font = `bold ${Math.round(r * 1.05)}px sans-serif`;
  ctx.textAlign = 'center';
  ctx.textBaseline = 'middle';
  ctx.fillText(String(p.unum), c.x, c.y + 0.5);
  // stamina bar below
  if (connected && p.stamina !== null) {
    const ratio = Math.max(0, Math.min(1, p.stamina / opts.staminaMax));
    const w = 2 * r;
    const h = Math.max(2, r * 0.28);
    const x = c.x - r;
    const y = c.y + r + 2;
    ctx.fillStyle = 'rgba(0,0,0,0.6)';
    ctx.fillRect(x, y, w, h);
    ctx.fillStyle = staminaColor(ratio);
    ctx.fillRect(x, y, w * ratio, h);
  }
  // cards
  if (p.state & (STATE.YELLOW_CARD | STATE.RED_CARD)) {
    ctx.fillStyle = (p.state & STATE.RED_CARD) ? '#ff2020' : '#ffe600';
    ctx.fillRect(c.x + r * 0.6, c.y - r * 1.4, r * 0.5, r * 0.7);
  }
  ctx.restore();
  return { side: p.side, unum: p.unum, x: c.x, y: c.y, r };
}

// Draws one frame. scene: { frame, trail: [{x,y}] (oldest first), selected:
// {side, unum} | null, serverParam, playerTypes }. opts: { showDisconnected }.
// Returns what was drawn where, in canvas pixels: { players: [...], ball }.
export function drawFrame(ctx, tf, scene, opts = {}) {
  const { frame } = scene;
  const serverParam = scene.serverParam || {};
  const staminaMax = Number(serverParam.stamina_max) || 8000;
  const drawn = { players: [], ball: null };
  if (!frame) return drawn;
  const players = frame.players; // may be rebuilt on each access (frame_pack.mjs)
  const sel = scene.selected
    ? players.find((p) => p.side === scene.selected.side && p.unum === scene.selected.unum)
    : null;
  if (sel && sel.state !== 0) drawViewCone(ctx, tf, sel, serverParam);

  // ball trail
  const trail = scene.trail || [];
  if (trail.length > 1) {
    ctx.save();
    ctx.lineWidth = Math.max(1.5, 0.25 * tf.scale);
    ctx.lineCap = 'round';
    for (let k = 1; k < trail.length; k++) {
      const a = toCanvas(tf, trail[k - 1].x, trail[k - 1].y);
      const b = toCanvas(tf, trail[k].x, trail[k].y);
      ctx.strokeStyle = `rgba(${COLORS.trail},${(0.7 * k) / trail.length})`;
      ctx.beginPath();
      ctx.moveTo(a.x, a.y);
      ctx.lineTo(b.x, b.y);
      ctx.stroke();
    }
    ctx.restore();
  }

  for (const p of players) {
    if (p.state === 0 && !opts.showDisconnected) continue;
    const isSel = sel === p;
    drawn.players.push(drawPlayer(ctx, tf, p, { selected: isSel, staminaMax }));
  }
  if (sel && sel.state !== 0) drawPlayerExtras(ctx, tf, sel, players, scene.playerTypes);

  const bc = toCanvas(tf, frame.ball.x, frame.ball.y);
  const br = Math.max(3, BALL_DRAW_RADIUS_M * tf.scale);
  ctx.save();
  ctx.fillStyle = COLORS.ball;
  ctx.strokeStyle = COLORS.outline;
  ctx.lineWidth = 1.2;
  ctx.beginPath();
  ctx.arc(bc.x, bc.y, br, 0, 2 * Math.PI);
  ctx.fill();
  ctx.stroke();
  ctx.restore();
  drawn.ball = { x: bc.x, y: bc.y, r: br };
  return drawn;
}

// Heat map over the field: grid from game_index.heatGrid, drawn from
// transparent through yellow to `rgb`. The grid is painted one pixel per cell
// on a small canvas and scaled up with smoothing, so cells blend without seams.
export function drawHeatmap(ctx, tf, grid, rgb = [255, 60, 0]) {
  if (!grid || grid.max <= 0) return;
  const small = typeof OffscreenCanvas !== 'undefined'
    ? new OffscreenCanvas(grid.cols, grid.rows)
    : Object.assign(document.createElement('canvas'), { width: grid.cols, height: grid.rows });
  const sctx = small.getContext('2d');
  const img = sctx.createImageData(grid.cols, grid.rows);
  for (let k = 0; k < grid.cells.length; k++) {
    const v = grid.cells[k] / grid.max;
    if (v < 0.01) continue;
    const t = Math.sqrt(v); // stretch the low end so sparse areas show up
    img.data[4 * k] = rgb[0];
    img.data[4 * k + 1] = Math.round(230 * (1 - t) + rgb[1] * t);
    img.data[4 * k + 2] = rgb[2];
    img.data[4 * k + 3] = Math.round(255 * (0.2 + 0.65 * t));
  }
  sctx.putImageData(img, 0, 0);
  const p = toCanvas(tf, grid.x0, grid.y0);
  ctx.save();
  ctx.imageSmoothingEnabled = true;
  ctx.imageSmoothingQuality = 'high';
  ctx.drawImage(small, p.x, p.y, grid.cols * grid.cellM * tf.scale, grid.rows * grid.cellM * tf.scale);
  ctx.restore();
}

// A one-line banner: "TeamL 1 : 0 TeamR   cycle 123   play_on" for snapshots.
export function drawHeader(ctx, x, y, w, h, text, sub = '') {
  ctx.save();
  ctx.fillStyle = COLORS.header;
  ctx.fillRect(x, y, w, h);
  ctx.fillStyle = COLORS.headerText;
  ctx.font = `bold ${Math.round(h * 0.5)}px sans-serif`;
  ctx.textBaseline = 'middle';
  ctx.textAlign = 'left';
  ctx.fillText(text, x + h * 0.4, y + h / 2);
  if (sub) {
    ctx.textAlign = 'right';
    ctx.font = `${Math.round(h * 0.42)}px sans-serif`;
    ctx.fillText(sub, x + w - h * 0.4, y + h / 2);
  }
  ctx.restore();
}

export function teamLabel(name) {
  return !name || name === 'null' ? '—' : name;
}

// "TeamL 1 : 0 TeamR" with penalty scores when there were any.
export function scoreLine(teams) {
  const pen = teams.l.penScore || teams.l.penMiss || teams.r.penScore || teams.r.penMiss
    ? ` (pen ${teams.l.penScore}:${teams.r.penScore})` : '';
  return `${teamLabel(teams.l.name)} ${teams.l.score} : ${teams.r.score} ${teamLabel(teams.r.name)}${pen}`;
}

export function cycleLabel(frame) {
  return frame.stopped ? `${frame.time} (+${frame.stopped})` : String(frame.time);
}
