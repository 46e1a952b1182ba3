#!/usr/bin/env node
// Renders one moment of a game log (or a strip of moments, or heat maps) to a
// PNG with the viewer's own drawing code in headless Chromium.
//
// Usage: node viewer/snapshot.mjs LOG.rcg --cycle N --out FILE.png
//          [--strip goals|modes|every:N|C1,C2,...] [--heatmap [ball|l|r|all]]
//          [--select l3] [--width PX] [--columns N] [--ui]

import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { startServer, logName } from './node/server.mjs';
import { browserUnavailable, launchChromium } from './node/browser.mjs';

const USAGE = `usage: scripts/snapshot.sh LOG.rcg --out FILE.png [--cycle N]
                          [--strip goals|modes|every:N|C1,C2,...]
                          [--heatmap [ball|l|r|all]] [--select l3] [--width PX] [--columns N] [--ui]
  --cycle N        the moment to draw (first frame showing cycle N; default: the last frame)
  --strip SPEC     several moments side by side: every goal, every play-mode change,
                   every N cycles, or a list of cycles
  --heatmap WHAT   positions over the whole game: ball, l (left team), r (right team), all (default)
  --select SIDE+N  highlight a player with its view cone, e.g. l3
  --width PX       width of one panel (default 1200, 640 per panel for strips and heat maps)
  --columns N      panels per row (default 3)
  --ui             the whole viewer page (score bar, controls, player panel) at that cycle,
                   --width wide (default 1280) and 5/8 of that high
`;

function fail(msg, code = 2) {
  process.stderr.write(`snapshot: ${msg}\n`);
  process.exit(code);
}

function parseArgs(argv) {
  const a = {};
  const need = (i, name) => {
    if (i >= argv.length || argv[i].startsWith('--')) fail(`${name} needs a value\n${USAGE}`);
    return argv[i];
  };
  for (let i = 0; i < argv.length; i++) {
    const s = argv[i];
    switch (s) {
      case '-h': case '--help': process.stdout.write(USAGE); process.exit(0); break;
      case '--cycle': a.cycle = Number(need(++i, s)); if (!Number.isInteger(a.cycle)) fail('--cycle needs an integer'); break;
      case '--out': a.out = need(++i, s); break;
      case '--strip': a.strip = need(++i, s); break;
      case '--select': a.select = need(++i, s); break;
      case '--width': a.width = Number(need(++i, s)); if (!(a.width >= 200 && a.width <= 8000)) fail('--width must be 200..8000'); break;
      case '--ui': a.ui = true; break;
      case '--columns': a.columns = Number(need(++i, s)); if (!(a.columns >= 1)) fail('--columns must be >= 1'); break;
      case '--heatmap':
        a.heatmap = i + 1 < argv.length && !argv[i + 1].startsWith('--') ? argv[++i] : 'all';
        if (a.heatmap === 'left') a.heatmap = 'l';
        if (a.heatmap === 'right') a.heatmap = 'r';
        break;
      default:
        if (s.startsWith('-')) fail(`unknown option ${s}\n${USAGE}`);
        if (a.log) fail(`only one log can be given\n${USAGE}`);
        a.log = s;
    }
  }
  if (!a.log) fail(`no log given\n${USAGE}`);
  if (!a.out) fail(`--out FILE.png is required\n${USAGE}`);
  if ([a.strip, a.heatmap, a.ui].filter(Boolean).length > 1) fail('use only one of --strip, --heatmap and --ui');
  return a;
}

// A screenshot of the whole page at one moment, with a player selected if asked.
async function pageShot(page, out, opts) {
  const width = Math.round(opts.width || 1280);
  const height = Math.round((width * 5) / 8);
  await page.setViewportSize({ width, height });
  const r = await page.evaluate((o) => {
    const v = window.__viewer;
    const st = v.state();
    const f = o.cycle === undefined || o.cycle === null ? st.frameCount - 1 : v.seekCycle(o.cycle);
    if (f < 0) return { error: `cycle ${o.cycle} is not in the log` };
    v.seek(f);
    if (o.select) {
      const m = /^([lr])(\d+)$/.exec(o.select);
      if (!m) return { error: `bad player "${o.select}" (use e.g. l3 or r10)` };
      v.select(m[1], Number(m[2]));
    }
    const fr = v.frame(f);
    return { index: f, time: fr.time, stopped: fr.stopped, mode: fr.mode };
  }, opts);
  if (r.error) return { out, error: r.error };
  await page.evaluate(() => new Promise((res) => requestAnimationFrame(() => requestAnimationFrame(res))));
  fs.mkdirSync(path.dirname(path.resolve(out)), { recursive: true });
  await page.screenshot({ path: out });
  return { out, width, height, bytes: fs.statSync(out).size, panels: [r] };
}

// Renders several pictures of one log in one browser session.
// jobs: [{ out, cycle, strip, heatmap, select, width, columns }]; returns, per
// job, { out, width, height, bytes, panels } or { error } (nothing written).
export async function renderSnapshots(logFile, jobs) {
  const why = await browserUnavailable();
  if (why) throw new Error(why);
  const name = logName(logFile);
  const srv = await startServer({ logs: { [name]: logFile } });
  let browser = null;
  try {
    browser = await launchChromium();
    const page = await browser.newPage({ viewport: { width: 800, height: 600 } });
    const pageErrors = [];
    page.on('pageerror', (e) => pageErrors.push(e.message));
    await page.goto(srv.url(name));
    await page.waitForFunction(() => window.__viewer, null, { timeout: 20000 });
    const st = await page.evaluate(() => window.__viewer.whenLoaded());
    if (st.error) throw new Error(`${logFile}: ${st.error}`);
    const results = [];
    for (const job of jobs) {
      const { out, ...opts } = job;
      if (opts.ui) {
        results.push(await pageShot(page, out, opts));
        continue;
      }
      const shot = await page.evaluate((o) => {
        try {
          return window.__viewer.snapshot(o);
        } catch (e) {
          return { error: e.message };
        }
      }, opts);
      if (pageErrors.length) throw new Error(`page error: ${pageErrors[0]}`);
      if (shot.error) { results.push({ out, error: shot.error }); continue; }
      const png = Buffer.from(shot.dataUrl.replace(/^data:image\/png;base64,/, ''), 'base64');
      fs.mkdirSync(path.dirname(path.resolve(out)), { recursive: true });
      fs.writeFileSync(out, png);
      results.push({ out, width: shot.width, height: shot.height, bytes: png.length, panels: shot.panels });
    }
    return results;
  } finally {
    if (browser) await browser.close();
    await srv.close();
  }
}

export function describeResult(r) {
  const what = r.panels.map((p) => (p.heatmap ? `heat map ${p.heatmap}` : `cycle ${p.time}${p.stopped ? `+${p.stopped}` : ''} ${p.mode}`));
  return `wrote ${r.out} (${r.width}x${r.height}, ${(r.bytes / 1024).toFixed(0)} KB): ${what.join('; ')}`;
}

async function main() {
  const args = parseArgs(process.argv.slice(2));
  const logFile = path.resolve(args.log);
  if (!fs.existsSync(logFile)) fail(`no such log file: ${args.log}`, 1);
  const [r] = await renderSnapshots(logFile, [{
    out: args.out, cycle: args.cycle, strip: args.strip, heatmap: args.heatmap, select: args.select,
    width: args.width, columns: args.columns, ui: args.ui,
  }]);
  if (r.error) fail(r.error, 1);
  process.stdout.write(`${describeResult(r)}\n`);
}

// run as a command, not when imported by the tests
if (process.argv[1] && path.resolve(process.argv[1]) === fileURLToPath(import.meta.url)) {
  main().catch((e) => fail(e.message, 1));
}
