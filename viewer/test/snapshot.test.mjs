// scripts/snapshot.sh: a moment, a strip of goals and heat maps rendered to
// PNG in headless Chromium; the picture is decoded and a player's pixel is
// checked at the place the log and the documented transform give.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { execFile } from 'node:child_process';
import { promisify } from 'node:util';
import { browserUnavailable } from '../node/browser.mjs';
import { renderSnapshots, describeResult } from '../snapshot.mjs';
import { COLORS, fieldTransform, playerRadiusPx } from '../js/render.mjs';
import {
  REPO_DIR, TRACES_DIR, NO_TRACES, gatedTest, traceLogs, rawShows, rawLines, tmpDir, decodePng, lonePlayer,
  insidePoint, hexRgb, colorClose,
} from './helpers.mjs';

const run = promisify(execFile);
const SNAPSHOT = path.join(REPO_DIR, 'scripts', 'snapshot.sh');
const why = await browserUnavailable();
const skip = why ? `no browser for the snapshot tests: ${why}` : traceLogs().length ? false : NO_TRACES;

gatedTest('snapshot of one cycle draws the players where the log has them', { timeout: 30000 }, skip, async () => {
  const log = path.join(TRACES_DIR, 'noisy_long', 'game.rcg');
  const shows = rawShows(fs.readFileSync(log, 'utf8'));
  const cycle = 333;
  const show = shows.find((s) => s.time === cycle);
  const out = path.join(tmpDir('snap'), 'moment.png');
  const width = 1000;
  const { stdout } = await run(SNAPSHOT, [log, '--cycle', String(cycle), '--out', out, '--width', String(width)], { cwd: '/' });
  assert.match(stdout, new RegExp(`wrote .*moment\\.png .*cycle ${cycle} ${show.mode}`));
  const png = decodePng(fs.readFileSync(out));
  // layout of a single panel: a header band, then the field with its margin
  const headerH = Math.max(24, Math.round(width * 0.035));
  const fieldH = Math.round((width * 78) / 115);
  assert.deepEqual([png.width, png.height], [width, headerH + fieldH]);
  const tf = fieldTransform(width, fieldH, 0, headerH);
  const p = lonePlayer(show.text);
  assert.ok(p, 'a field player standing alone');
  const q = insidePoint(tf.originX + p.x * tf.scale, tf.originY + p.y * tf.scale, playerRadiusPx(tf), p.body);
  const want = hexRgb(p.side === 'l' ? COLORS.left : COLORS.right);
  assert.ok(colorClose(png.pixel(q.x, q.y), want), `pixel ${png.pixel(q.x, q.y)} at ${q.x},${q.y} for ${p.side}${p.unum}`);
  // and the same spot one field length away is grass, not a player
  const grass = png.pixel(q.x, q.y + (q.y > headerH + fieldH / 2 ? -8 : 8) * tf.scale);
  assert.ok(!colorClose(grass, want), 'no player colour 8 m away');
});

gatedTest('strip of goals, heat maps and errors (one browser session)', { timeout: 30000 }, skip, async () => {
  const dir = tmpDir('strip');
  const lines = rawLines(fs.readFileSync(path.join(TRACES_DIR, 'noisy_play', 'game.rcg'), 'utf8'));
  // two goals: left at cycle 30, right at cycle 70
  for (const [t, mode, score] of [[70, 'goal_r', '1 1'], [30, 'goal_l', '1 0']]) {
    const at = lines.findIndex((l) => l.startsWith(`(show ${t} `));
    lines.splice(at + 1, 0, `(playmode ${t} ${mode})`, `(team ${t} TeamL TeamR ${score})`, lines[at], `(playmode ${t} play_on)`);
  }
  const log = path.join(dir, 'goals.rcg');
  fs.writeFileSync(log, `${lines.join('\n')}\n`);
  const out = (n) => path.join(dir, n);
  const [strip, heat, badCycle, noFrames] = await renderSnapshots(log, [
    { out: out('strip.png'), strip: 'goals', width: 400 },
    { out: out('heat.png'), heatmap: 'all', width: 400 },
    { out: out('bad1.png'), cycle: 5000 },
    { out: out('bad2.png'), strip: '9999' },
  ]);
  assert.match(describeResult(strip), /cycle 30\+1 goal_l; cycle 70\+1 goal_r$/);
  const png = decodePng(fs.readFileSync(strip.out));
  assert.deepEqual([png.width, png.height], [strip.width, strip.height]);
  assert.equal(png.width, 2 * 400 + 6);
  // each panel is the first frame of a goal, with the score after it
  assert.deepEqual(strip.panels.map((p) => [p.time, p.mode, p.score]), [[30, 'goal_l', [1, 0]], [70, 'goal_r', [1, 1]]]);

  assert.match(describeResult(heat), /heat map ball; heat map l; heat map r$/);
  assert.equal(decodePng(fs.readFileSync(heat.out)).width, 3 * 400 + 2 * 6);

  // errors write nothing
  assert.match(badCycle.error, /cycle 5000 is not in the log \(cycles 1\.\.100\)/);
  assert.match(noFrames.error, /no frames for strip "9999"/);
  assert.equal(fs.existsSync(out('bad1.png')) || fs.existsSync(out('bad2.png')), false);
});

test('snapshot command line: usage errors', async () => {
  const log = path.join(TRACES_DIR, 'noisy_play', 'game.rcg');
  await assert.rejects(run(SNAPSHOT, [log, '--cycle', '5']), (e) => e.code === 2 && /--out FILE.png is required/.test(e.stderr));
  await assert.rejects(run(SNAPSHOT, [log, '--out', 'x.png', '--frobnicate']), (e) => e.code === 2 && /unknown option --frobnicate/.test(e.stderr));
  await assert.rejects(run(SNAPSHOT, ['/nonexistent.rcg', '--out', 'x.png']), (e) => e.code === 1 && /no such log file/.test(e.stderr));
});
