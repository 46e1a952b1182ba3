// The viewer page: loads a log through the parsing worker, plays it on the
// canvas and wires up controls, keyboard and drag-and-drop. window.__viewer is a
// small debug API used by the end-to-end test and the snapshot tool.

import { GameIndex, heatGrid } from './game_index.mjs';
import { unpackFrames } from './frame_pack.mjs';
import { composeSnapshot, ballTrail, parseSelect } from './compose.mjs';
import { STATE, COUNTER_NAMES } from './rcg_parser.mjs';
import {
  drawField, drawFrame, drawHeatmap, fieldTransform, teamLabel, cycleLabel,
} from './render.mjs';

const SPEEDS = [0.25, 0.5, 1, 2, 4, 8, 16, 32];
const HEAT_MODES = [null, 'ball', 'l', 'r'];
const HEAT_LABELS = { ball: 'ball', l: 'left', r: 'right' };
const MESSAGES_SHOWN = 10;

const $ = (id) => document.getElementById(id);
const el = {
  canvas: $('field'), stage: $('stage'), hint: $('drop-hint'), overlay: $('drop-overlay'),
  teamL: $('team-l'), teamR: $('team-r'), scoreL: $('score-l'), scoreR: $('score-r'),
  penalties: $('penalties'), cycle: $('cycle'), playmode: $('playmode'), status: $('status'),
  file: $('file'), seek: $('seek'), frameLabel: $('frame-label'), speed: $('speed'),
  play: $('play'), heatmap: $('heatmap'), details: $('player-details'), messages: $('messages'),
  logInfo: $('log-info'), problems: $('log-problems'), problemsSummary: $('log-problems-summary'),
  problemList: $('log-problem-list'),
};

const view = {
  game: null,           // { name, header, frames, messages, stats, done, error, ms }
  index: new GameIndex(),
  cur: 0,
  playing: false,
  speedIdx: SPEEDS.indexOf(1),
  selected: null,
  heatIdx: 0,
  heatCache: new Map(),
  showDisconnected: false,
  tf: fieldTransform(1, 1),
  cssW: 1, cssH: 1,
  drawn: { players: [], ball: null },
  worker: null,
  dirty: true,
  acc: 0,
  lastTs: 0,
  loadSeq: 0,
  initialCycleDone: false, // ?cycle=N applied
  heatTs: 0,               // when a heat map was last computed during loading
};

let resolveLoaded = null;
let loadedPromise = new Promise((r) => { resolveLoaded = r; });

// ---- loading ---------------------------------------------------------------

function newGame(name) {
  return { name, header: null, frames: [], messages: [], stats: null, done: false, error: null, ms: 0 };
}

function startLoad(source, name) {
  if (view.worker) view.worker.terminate();
  if (view.game && view.game.done) loadedPromise = new Promise((r) => { resolveLoaded = r; });
  const seq = ++view.loadSeq;
  view.game = newGame(name);
  view.index = new GameIndex();
  view.heatCache.clear();
  view.cur = 0;
  view.playing = false;
  el.hint.hidden = true;
  setStatus(`Loading ${name}…`);
  const worker = new Worker(new URL('./rcg_worker.mjs', import.meta.url), { type: 'module' });
  view.worker = worker;
  worker.onmessage = (ev) => { if (seq === view.loadSeq) onWorkerMessage(ev.data); };
  worker.onerror = (ev) => {
    if (seq !== view.loadSeq) return;
    onWorkerMessage({ type: 'error', message: ev.message || 'worker failed' });
  };
  // resolve against the page: the worker would resolve against js/
  worker.postMessage(source.url ? { url: new URL(source.url, location.href).href } : source);
}

function onWorkerMessage(msg) {
  const g = view.game;
  switch (msg.type) {
    case 'header':
      g.header = msg.header;
      break;
    case 'batch': {
      const frames = unpackFrames(msg.packed);
      for (const f of frames) g.frames.push(f);
      for (const m of msg.messages) g.messages.push(m);
      g.stats = msg.stats;
      view.index.add(frames);
      const pct = msg.total ? ` ${Math.round((100 * msg.bytes) / msg.total)}%` : '';
      setStatus(`Loading ${g.name}…${pct} · ${g.frames.length} frames`);
      if (g.frames.length === frames.length) applyInitialParams();
      view.dirty = true;
      break;
    }
    case 'done':
      g.header = msg.header;
      g.stats = msg.stats;
      g.done = true;
      g.ms = msg.ms;
      view.heatCache.clear();
      view.worker.terminate();
      view.worker = null;
      if (!g.frames.length) {
        g.error = msg.stats.errors[0]?.message || 'no show lines in this log';
        setStatus(`${g.name}: ${g.error}`);
      } else {
        setStatus(`${g.name} · ${g.frames.length} frames · ${msg.ms} ms`);
      }
      showLogInfo();
      view.dirty = true;
      resolveLoaded(state());
      break;
    case 'error':
      g.error = msg.message;
      g.done = true;
      setStatus(`Could not load ${g.name}: ${msg.message}`);
      showLogInfo();
      resolveLoaded(state());
      break;
    default:
      break;
  }
}

const params = new URLSearchParams(location.search);

function applyInitialParams() {
  // ?cycle=N is applied once, as soon as that cycle has arrived (see render loop)
  if (params.has('select')) {
    try { view.selected = parseSelect(params.get('select')); } catch { /* ignore */ }
  }
}

function pendingCycle() {
  if (!params.has('cycle') || view.initialCycleDone) return;
  const c = Number(params.get('cycle'));
  const f = view.index.frameForCycle(c);
  if (f >= 0 || view.game.done) {
    view.initialCycleDone = true;
    if (f >= 0) seek(f);
  }
}

function showLogInfo() {
  const g = view.game;
  const s = g.stats;
  if (!s) { el.logInfo.textContent = g.error || '–'; return; }
  const h = g.header || {};
  const parts = [
    `${h.format || '?'}${h.version ? ` (${h.version})` : ''}`,
    `${s.lines} lines, ${s.showLines} shows`,
    `${view.index.goals.length} goals, ${view.index.modeChanges.length} play-mode changes`,
  ];
  if (s.unknownLines) {
    const kinds = Object.entries(s.unknownKinds).map(([k, n]) => `${k}×${n}`).join(', ');
    parts.push(`skipped ${s.unknownLines} unknown lines (${kinds})`);
  }
  el.logInfo.textContent = parts.join(' · ');
  el.problems.hidden = s.errorCount === 0;
  if (s.errorCount) {
    el.problemsSummary.textContent = `${s.errorCount} malformed line${s.errorCount > 1 ? 's' : ''}`;
    el.problemList.replaceChildren(...s.errors.map((e) => {
      const li = document.createElement('li');
      li.textContent = `line ${e.line}: ${e.message}`;
      return li;
    }));
  }
}

function setStatus(text) { el.status.textContent = text; el.status.title = text; }

// ---- playback --------------------------------------------------------------

function frameCount() { return view.game ? view.game.frames.length : 0; }

function seek(i) {
  const n = frameCount();
  if (!n) return;
  view.cur = Math.max(0, Math.min(n - 1, Math.round(i)));
  view.acc = 0;
  view.dirty = true;
}

function step(d) { view.playing = false; seek(view.cur + d); }

function setPlaying(on) {
  if (on && view.cur >= frameCount() - 1 && view.game?.done) seek(0);
  view.playing = on && frameCount() > 0;
  view.acc = 0;
  view.dirty = true;
}

function changeSpeed(d) {
  view.speedIdx = Math.max(0, Math.min(SPEEDS.length - 1, view.speedIdx + d));
  view.dirty = true;
}

function jump(target) { if (target >= 0) { view.playing = false; seek(target); } }

function cyclesPerSecond() {
  const stepMs = Number(view.game?.header?.serverParam?.simulator_step) || 100;
  return (1000 / stepMs) * SPEEDS[view.speedIdx];
}

function tick(ts) {
  const dt = view.lastTs ? Math.min(250, ts - view.lastTs) : 0;
  view.lastTs = ts;
  if (view.game) pendingCycle();
  if (view.playing) {
    view.acc += (dt * cyclesPerSecond()) / 1000;
    const adv = Math.floor(view.acc);
    if (adv > 0) {
      view.acc -= adv;
      const n = frameCount();
      view.cur = Math.min(n - 1, view.cur + adv);
      if (view.cur >= n - 1 && view.game.done) view.playing = false;
      view.dirty = true;
    }
  }
  if (view.dirty) render();
  requestAnimationFrame(tick);
}

// ---- drawing ---------------------------------------------------------------

function resize() {
  const r = el.stage.getBoundingClientRect();
  const dpr = window.devicePixelRatio || 1;
  view.cssW = Math.max(1, Math.floor(r.width));
  view.cssH = Math.max(1, Math.floor(r.height));
  el.canvas.width = Math.round(view.cssW * dpr);
  el.canvas.height = Math.round(view.cssH * dpr);
  view.tf = fieldTransform(view.cssW, view.cssH);
  view.dirty = true;
}

function heatFor(what) {
  if (!view.heatCache.has(what)) view.heatCache.set(what, heatGrid(view.game.frames, what));
  return view.heatCache.get(what);
}

function render() {
  view.dirty = false;
  const ctx = el.canvas.getContext('2d');
  const dpr = el.canvas.width / view.cssW;
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  ctx.clearRect(0, 0, view.cssW, view.cssH);
  const g = view.game;
  const serverParam = g?.header?.serverParam || {};
  drawField(ctx, view.tf, serverParam);
  const heat = HEAT_MODES[view.heatIdx];
  if (heat && g && g.frames.length) {
    // still loading: recompute with what has arrived, at most once a second
    if (!g.done && performance.now() - (view.heatTs || 0) > 1000) {
      view.heatCache.delete(heat);
      view.heatTs = performance.now();
    }
    drawHeatmap(ctx, view.tf, heatFor(heat), heat === 'r' ? [0, 120, 255] : [255, heat === 'ball' ? 40 : 150, 0]);
  }
  const f = g && g.frames[view.cur];
  view.drawn = drawFrame(ctx, view.tf, {
    frame: f, trail: f ? ballTrail(g.frames, view.cur) : [], selected: view.selected,
    serverParam, playerTypes: g?.header?.playerTypes,
  }, { showDisconnected: view.showDisconnected });
  updateHud(f);
}

function updateHud(f) {
  const n = frameCount();
  el.seek.max = String(Math.max(0, n - 1));
  el.seek.value = String(view.cur);
  el.frameLabel.textContent = n ? `${view.cur + 1} / ${n}` : '0 / 0';
  el.speed.textContent = `${SPEEDS[view.speedIdx]}×`;
  el.play.textContent = view.playing ? '❚❚' : '▶';
  el.heatmap.textContent = `heat: ${HEAT_LABELS[HEAT_MODES[view.heatIdx]] ?? 'off'}`;
  el.canvas.dataset.frame = String(view.cur);
  const idx = view.index;
  $('prev-goal').disabled = !f || idx.prevGoal(view.cur) < 0;
  $('next-goal').disabled = !f || idx.nextGoal(view.cur) < 0;
  $('prev-mode').disabled = !f || idx.prevModeChange(view.cur) < 0;
  $('next-mode').disabled = !f || idx.nextModeChange(view.cur) < 0;
  for (const id of ['play', 'step-back', 'step-fwd']) $(id).disabled = !f;
  if (!f) return;
  el.canvas.dataset.cycle = String(f.time);
  el.teamL.textContent = teamLabel(f.teams.l.name);
  el.teamR.textContent = teamLabel(f.teams.r.name);
  el.scoreL.textContent = String(f.teams.l.score);
  el.scoreR.textContent = String(f.teams.r.score);
  const t = f.teams;
  const pen = t.l.penScore || t.l.penMiss || t.r.penScore || t.r.penMiss;
  el.penalties.hidden = !pen;
  if (pen) el.penalties.textContent = `pen ${t.l.penScore}:${t.r.penScore}`;
  el.cycle.textContent = cycleLabel(f);
  el.playmode.textContent = f.mode || '–';
  updatePlayerPanel(f);
  updateMessages();
}

function stateFlags(state) {
  if (state === 0) return 'not connected';
  return Object.entries(STATE).filter(([, bit]) => state & bit).map(([k]) => k.toLowerCase()).join(' ');
}

const fmt = (v, d = 2) => (v === null || v === undefined ? '–' : Number(v).toFixed(d));

function updatePlayerPanel(f) {
  const s = view.selected;
  const p = s && f.players.find((q) => q.side === s.side && q.unum === s.unum);
  if (!p) {
    el.details.className = 'muted';
    el.details.textContent = 'Click a player to select it.';
    return;
  }
  const name = teamLabel(f.teams[p.side].name);
  const rows = [
    ['player', `${p.side} ${p.unum} (${name})`],
    ['type', String(p.type)],
    ['state', `0x${p.state.toString(16)} ${stateFlags(p.state)}`],
    ['pos', `${fmt(p.x)}, ${fmt(p.y)}`],
    ['vel', `${fmt(p.vx)}, ${fmt(p.vy)}`],
    ['body/neck', `${fmt(p.body, 1)}° / ${fmt(p.neck, 1)}°`],
    ['view', `${p.viewQuality === 'h' ? 'high' : 'low'} ${p.viewWidth}°`],
    ['stamina', `${fmt(p.stamina, 0)} (effort ${fmt(p.effort, 3)}, recovery ${fmt(p.recovery, 3)})`],
    ['capacity', fmt(p.capacity, 0)],
  ];
  if (p.focusDist !== null) rows.push(['focus', `${fmt(p.focusDist, 1)} m, ${fmt(p.focusDir, 1)}°`]);
  if (p.px !== null) rows.push(['pointing', `${fmt(p.px)}, ${fmt(p.py)}`]);
  if (p.focusSide) rows.push(['attention', `${p.focusSide} ${p.focusUnum}`]);
  if (p.counts) rows.push(['counts', p.counts.map((c, k) => `${COUNTER_NAMES[k]} ${c}`).join(', ')]);
  const table = document.createElement('table');
  for (const [k, v] of rows) {
    const tr = table.insertRow();
    tr.insertCell().textContent = k;
    tr.insertCell().textContent = v;
  }
  el.details.className = '';
  el.details.replaceChildren(table);
}

function updateMessages() {
  const msgs = view.game.messages;
  // messages are in frame order; take the last few at or before the current frame
  let hi = msgs.length;
  let lo = 0;
  while (lo < hi) {
    const mid = (lo + hi) >> 1;
    if (msgs[mid].frame <= view.cur) lo = mid + 1; else hi = mid;
  }
  const shown = msgs.slice(Math.max(0, lo - MESSAGES_SHOWN), lo);
  const key = shown.length ? `${lo}` : '';
  if (el.messages.dataset.key === key) return;
  el.messages.dataset.key = key;
  el.messages.replaceChildren(...shown.map((m) => {
    const li = document.createElement('li');
    li.textContent = `${m.time} ${m.text}`;
    li.title = li.textContent;
    return li;
  }));
}

// ---- input -----------------------------------------------------------------

function onKey(ev) {
  if (ev.target instanceof HTMLInputElement && ev.target.type !== 'range') return;
  if (ev.ctrlKey || ev.metaKey || ev.altKey) return;
  const n10 = ev.shiftKey ? 10 : 1;
  let handled = true;
  switch (ev.key) {
    case ' ': setPlaying(!view.playing); break;
    case 'ArrowRight': step(n10); break;
    case 'ArrowLeft': step(-n10); break;
    case 'ArrowUp': changeSpeed(1); break;
    case 'ArrowDown': changeSpeed(-1); break;
    case 'Home': step(-Infinity); break;
    case 'End': step(Infinity); break;
    case 'g': jump(view.index.nextGoal(view.cur)); break;
    case 'G': jump(view.index.prevGoal(view.cur)); break;
    case 'm': jump(view.index.nextModeChange(view.cur)); break;
    case 'M': jump(view.index.prevModeChange(view.cur)); break;
    case 'h': case 'H': view.heatIdx = (view.heatIdx + 1) % HEAT_MODES.length; view.dirty = true; break;
    case 'd': case 'D': view.showDisconnected = !view.showDisconnected; view.dirty = true; break;
    case 'Escape': view.selected = null; view.dirty = true; break;
    default: handled = false;
  }
  if (handled) {
    ev.preventDefault();
    renderNow();
  }
}

// Input is drawn at once, not at the next animation frame, so that what a
// key or click did is on screen (and in the DOM) when its event returns.
function renderNow() { if (view.dirty) render(); }

function onCanvasClick(ev) {
  const r = el.canvas.getBoundingClientRect();
  const x = ev.clientX - r.left;
  const y = ev.clientY - r.top;
  let best = null;
  let bestD = Infinity;
  for (const p of view.drawn.players) {
    const d = Math.hypot(p.x - x, p.y - y);
    if (d <= p.r + 4 && d < bestD) { best = p; bestD = d; }
  }
  view.selected = best ? { side: best.side, unum: best.unum } : null;
  view.dirty = true;
  renderNow();
}

function loadFile(file) {
  if (file) startLoad({ file }, file.name);
}

function setupInput() {
  document.addEventListener('keydown', onKey);
  el.canvas.addEventListener('click', onCanvasClick);
  el.seek.addEventListener('input', () => { view.playing = false; seek(Number(el.seek.value)); renderNow(); });
  el.file.addEventListener('change', () => loadFile(el.file.files[0]));
  $('play').onclick = () => setPlaying(!view.playing);
  $('step-back').onclick = (ev) => step(ev.shiftKey ? -10 : -1);
  $('step-fwd').onclick = (ev) => step(ev.shiftKey ? 10 : 1);
  $('prev-goal').onclick = () => jump(view.index.prevGoal(view.cur));
  $('next-goal').onclick = () => jump(view.index.nextGoal(view.cur));
  $('prev-mode').onclick = () => jump(view.index.prevModeChange(view.cur));
  $('next-mode').onclick = () => jump(view.index.nextModeChange(view.cur));
  $('slower').onclick = () => changeSpeed(-1);
  $('faster').onclick = () => changeSpeed(1);
  $('heatmap').onclick = () => { view.heatIdx = (view.heatIdx + 1) % HEAT_MODES.length; view.dirty = true; };
  for (const b of document.querySelectorAll('button')) {
    b.addEventListener('click', renderNow); // after the button's own handler
    // buttons keep focus after a click; give the keys back to the page
    b.addEventListener('mouseup', () => b.blur());
  }
  let depth = 0;
  window.addEventListener('dragenter', (ev) => { ev.preventDefault(); depth++; el.overlay.hidden = false; });
  window.addEventListener('dragleave', () => { depth = Math.max(0, depth - 1); if (!depth) el.overlay.hidden = true; });
  window.addEventListener('dragover', (ev) => ev.preventDefault());
  window.addEventListener('drop', (ev) => {
    ev.preventDefault();
    depth = 0;
    el.overlay.hidden = true;
    loadFile(ev.dataTransfer?.files?.[0]);
  });
  new ResizeObserver(resize).observe(el.stage);
}

// ---- debug API -------------------------------------------------------------

function state() {
  const g = view.game;
  const f = g?.frames[view.cur];
  return {
    loaded: !!g, done: !!g?.done, error: g?.error ?? null, name: g?.name ?? null,
    frameIndex: view.cur, frameCount: frameCount(), cycle: f ? f.time : null, stopped: f ? f.stopped : null,
    mode: f ? f.mode : null, playing: view.playing, speed: SPEEDS[view.speedIdx],
    selected: view.selected, heatmap: HEAT_MODES[view.heatIdx], stats: g?.stats ?? null,
    goals: view.index.goals.slice(), modeChanges: view.index.modeChanges.slice(),
  };
}

window.__viewer = {
  version: 1,
  state,
  whenLoaded: () => loadedPromise,
  transform: () => ({ ...view.tf }),   // field metres -> canvas CSS pixels: origin + x * scale
  canvasRect: () => { const r = el.canvas.getBoundingClientRect(); return { left: r.left, top: r.top, width: r.width, height: r.height }; },
  drawn: () => JSON.parse(JSON.stringify(view.drawn)),
  frame: (i = view.cur) => view.game?.frames[i] ?? null,
  seek: (i) => { seek(i); render(); return state(); },
  seekCycle: (c) => { const f = view.index.frameForCycle(c); if (f >= 0) { seek(f); render(); } return f; },
  select: (side, unum) => { view.selected = side ? { side, unum } : null; render(); },
  load: (url) => { startLoad({ url }, url.split('/').pop()); return loadedPromise; },
  snapshot: (opts = {}) => {
    const r = composeSnapshot({ ...view.game, header: view.game.header || {} }, view.index, opts, document);
    return { dataUrl: r.canvas.toDataURL('image/png'), width: r.canvas.width, height: r.canvas.height, panels: r.panels, drawn: r.drawn };
  },
};

setupInput();
resize();
requestAnimationFrame(tick);
if (location.protocol === 'file:') {
  // browsers refuse module workers on file:// pages
  setStatus('Open this page through scripts/view.sh (a file:// page cannot start the log reader)');
} else if (params.has('log')) {
  const url = params.get('log');
  startLoad({ url }, decodeURIComponent(url.split('/').pop() || url));
}
