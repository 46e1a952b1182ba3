// End-to-end test of the page in headless Chromium (Debian's chromium driven by
// playwright-core): load a recorded log, step with the keyboard, check score,
// cycle and play-mode text and where a player is drawn (from the log and the
// field-to-canvas transform), select it with a click, jump to a goal, load a
// gzipped log and a file from the file picker. Saves build/artifacts/viewer.png.

import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import zlib from 'node:zlib';
import { startServer } from '../node/server.mjs';
import { browserUnavailable, launchChromium } from '../node/browser.mjs';
import { COLORS } from '../js/render.mjs';
import {
  gatedTest, traceLogs, NO_TRACES, TRACES_DIR, BUILD_DIR, rawShows, rawBall, rawLines, tmpDir, lonePlayer,
  insidePoint, hexRgb, colorClose,
} from './helpers.mjs';

const why = await browserUnavailable();
const skip = why ? `no browser for the e2e test: ${why}` : traceLogs().length ? false : NO_TRACES;

const SPAN_X = 115; // 105 m pitch + 2 x 5 m margin
const SPAN_Y = 78;

async function hud(page) {
  const text = async (id) => (await page.textContent(`#${id}`)).trim();
  return {
    teamL: await text('team-l'), teamR: await text('team-r'), scoreL: await text('score-l'),
    scoreR: await text('score-r'), cycle: await text('cycle'), mode: await text('playmode'),
  };
}

function expectedHud(show) {
  return {
    teamL: show.team.l, teamR: show.team.r, scoreL: String(show.team.sl), scoreR: String(show.team.sr),
    cycle: String(show.time), mode: show.mode,
  };
}

function goalLog(dir) {
  // noisy_play with a goal for the left team at cycle 40 and a stopped clock
  const lines = rawLines(fs.readFileSync(path.join(TRACES_DIR, 'noisy_play', 'game.rcg'), 'utf8'));
  const at = lines.findIndex((l) => l.startsWith('(show 40 '));
  lines.splice(at + 1, 0, '(playmode 40 goal_l)', '(team 40 TeamL TeamR 1 0)', lines[at], lines[at], lines[at],
    '(playmode 40 kick_off_r)');
  const file = path.join(dir, 'goal.rcg');
  fs.writeFileSync(file, `${lines.join('\n')}\n`);
  return file;
}

gatedTest('viewer page in headless Chromium', { timeout: 60000 }, skip, async (t) => {
  const src = path.join(TRACES_DIR, 'noisy_play', 'game.rcg');
  const text = fs.readFileSync(src, 'utf8');
  const shows = rawShows(text);
  const dir = tmpDir('e2e');
  const gz = path.join(dir, 'game.rcg.gz');
  fs.writeFileSync(gz, zlib.gzipSync(text));
  const goal = goalLog(dir);
  const damaged = path.join(dir, 'damaged.rcg');
  const dl = rawLines(text);
  const cut = dl.findIndex((l) => l.startsWith('(show 5 '));
  dl[cut] = dl[cut].slice(0, 200);
  fs.writeFileSync(damaged, `${dl.join('\n')}\n`);

  const srv = await startServer({ logs: { 'game.rcg': src, 'game.rcg.gz': gz, 'goal.rcg': goal, 'damaged.rcg': damaged } });
  const browser = await launchChromium();
  const errors = [];
  try {
    const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
    page.on('pageerror', (e) => errors.push(e.message));
    const open = async (name, query = '') => {
      await page.goto(srv.url(name) + query);
      await page.waitForFunction(() => window.__viewer);
      return page.evaluate(() => window.__viewer.whenLoaded());
    };
    // another log into the open page, without reloading it
    const load = (name) => page.evaluate((u) => window.__viewer.load(u), `log/${name}`);
    const state = () => page.evaluate(() => window.__viewer.state());

    await t.test('loads a recorded log and shows the first frame', async () => {
      const st = await open('game.rcg');
      assert.equal(st.error, null);
      assert.equal(st.frameCount, shows.length);
      assert.equal(st.frameIndex, 0);
      assert.deepEqual(await hud(page), expectedHud(shows[0]));
    });

    const k = 22;
    await t.test('keyboard steps: arrows, shift+arrows', async () => {
      await page.locator('body').focus();
      for (let i = 0; i < 3; i++) await page.keyboard.press('ArrowRight');
      await page.keyboard.press('Shift+ArrowRight');
      await page.keyboard.press('Shift+ArrowRight');
      await page.keyboard.press('ArrowLeft');
      assert.equal((await state()).frameIndex, k);
      assert.deepEqual(await hud(page), expectedHud(shows[k]));
      assert.notEqual(shows[k].mode, shows[0].mode, 'the play mode changed since the kick-off');
      assert.equal(await page.getAttribute('#field', 'data-cycle'), String(shows[k].time));
    });

    await t.test('a player is drawn where the log puts it', async () => {
      const p = lonePlayer(shows[k].text);
      assert.ok(p, 'a field player standing alone');
      const rect = await page.evaluate(() => window.__viewer.canvasRect());
      const tf = await page.evaluate(() => window.__viewer.transform());
      // the transform is the documented one: whole area fitted and centred
      assert.ok(Math.abs(tf.scale - Math.min(rect.width / SPAN_X, rect.height / SPAN_Y)) < 0.02);
      assert.ok(Math.abs(tf.originX - rect.width / 2) < 1 && Math.abs(tf.originY - rect.height / 2) < 1);
      const ex = tf.originX + p.x * tf.scale;
      const ey = tf.originY + p.y * tf.scale;
      const drawn = (await page.evaluate(() => window.__viewer.drawn())).players
        .find((d) => d.side === p.side && d.unum === p.unum);
      assert.ok(drawn, `${p.side}${p.unum} drawn`);
      assert.ok(Math.hypot(drawn.x - ex, drawn.y - ey) < 0.05, `drawn at ${drawn.x},${drawn.y}, expected ${ex},${ey}`);
      // and the canvas really has the team colour there
      const q = insidePoint(ex, ey, drawn.r, p.body);
      const rgb = await page.evaluate(({ x, y }) => {
        const c = document.getElementById('field');
        const dpr = c.width / c.getBoundingClientRect().width;
        return Array.from(c.getContext('2d').getImageData(Math.round(x * dpr), Math.round(y * dpr), 1, 1).data.slice(0, 3));
      }, q);
      const want = hexRgb(p.side === 'l' ? COLORS.left : COLORS.right);
      assert.ok(colorClose(rgb, want), `pixel ${rgb} at ${q.x},${q.y}, team colour ${want}`);
      // a click on it selects it
      await page.mouse.click(rect.left + ex, rect.top + ey);
      assert.deepEqual((await state()).selected, { side: p.side, unum: p.unum });
      assert.match(await page.textContent('#player-details'), new RegExp(`${p.side} ${p.unum} `));
    });

    await t.test('play, pause and speed keys', async () => {
      await page.keyboard.press('ArrowUp');
      assert.equal((await state()).speed, 2);
      await page.keyboard.press('ArrowDown');
      await page.keyboard.press('ArrowDown');
      assert.equal((await state()).speed, 0.5);
      await page.keyboard.press('ArrowUp');
      await page.keyboard.press('Space');
      assert.equal((await state()).playing, true);
      await page.waitForTimeout(450);
      await page.keyboard.press('Space');
      const st = await state();
      assert.equal(st.playing, false);
      assert.ok(st.frameIndex > k, `played on to frame ${st.frameIndex}`);
      assert.equal(await page.textContent('#cycle'), String(shows[st.frameIndex].time));
    });

    await t.test('screenshot artifact', async () => {
      await page.evaluate(() => window.__viewer.seek(60));
      // the player selected above stays selected, with its panel and view cone
      const sel = (await state()).selected;
      assert.ok(sel, 'a player is selected');
      assert.match(await page.textContent('#player-details'), new RegExp(`${sel.side} ${sel.unum} `));
      await page.waitForTimeout(100);
      const out = path.join(BUILD_DIR, 'artifacts', 'viewer.png');
      fs.mkdirSync(path.dirname(out), { recursive: true });
      await page.screenshot({ path: out });
      assert.ok(fs.statSync(out).size > 10000);
      console.log(`# screenshot: ${out}`);
    });

    await t.test('goal and play-mode jumps', async () => {
      const st = await load('goal.rcg');
      const g = rawShows(fs.readFileSync(goal, 'utf8'));
      const goalFrame = g.findIndex((s) => s.mode === 'goal_l');
      assert.deepEqual(st.goals, [{ frame: goalFrame, side: 'l', kind: 'goal' }]);
      await page.click('#next-goal');
      const lead = goalFrame - (await state()).frameIndex;
      assert.ok(lead > 0 && lead <= 50, `lands ${lead} frames before the goal`);
      assert.equal(await page.isDisabled('#next-goal'), true);
      for (let i = 0; i < lead; i++) await page.keyboard.press('ArrowRight');
      let h = await hud(page);
      assert.deepEqual([h.scoreL, h.scoreR, h.mode, h.cycle], [String(g[goalFrame].team.sl), String(g[goalFrame].team.sr), 'goal_l', '40 (+1)']);
      assert.equal(h.scoreL, '1');
      await page.keyboard.press('m');
      const kickOff = g.findIndex((s) => s.mode === 'kick_off_r');
      assert.equal((await state()).frameIndex, kickOff);
      h = await hud(page);
      assert.equal(h.mode, 'kick_off_r');
      await page.keyboard.press('Shift+G');
      assert.equal((await state()).frameIndex, goalFrame - lead);
    });

    await t.test('a gzipped log loads the same frames', async () => {
      const st = await load('game.rcg.gz');
      assert.equal(st.frameCount, shows.length);
      const ball = await page.evaluate(() => window.__viewer.frame(10).ball);
      assert.deepEqual(ball, rawBall(shows[10].text));
    });

    await t.test('?cycle= and ?select= in the address', async () => {
      const want = shows.findIndex((s) => s.time === 50);
      await open('game.rcg', '&cycle=50&select=r2');
      await page.waitForFunction(() => window.__viewer.state().cycle === 50);
      const st = await state();
      assert.equal(st.frameIndex, want);
      assert.deepEqual(st.selected, { side: 'r', unum: 2 });
    });

    await t.test('drag and drop', async () => {
      const dropped = fs.readFileSync(goal, 'utf8');
      const dt = await page.evaluateHandle((txt) => {
        const d = new DataTransfer();
        d.items.add(new File([txt], 'dropped.rcg', { type: 'text/plain' }));
        return d;
      }, dropped);
      await page.dispatchEvent('#stage', 'dragenter', { dataTransfer: dt });
      assert.equal(await page.isVisible('#drop-overlay'), true);
      await page.dispatchEvent('#stage', 'drop', { dataTransfer: dt });
      await page.waitForFunction(() => window.__viewer.state().name === 'dropped.rcg' && window.__viewer.state().done);
      const st = await state();
      assert.equal(st.frameCount, rawShows(dropped).length);
      assert.equal(await page.isVisible('#drop-overlay'), false);
    });

    await t.test('file picker and damaged lines', async () => {
      await page.setInputFiles('#file', damaged);
      await page.waitForFunction(() => window.__viewer.state().name === 'damaged.rcg' && window.__viewer.state().done);
      const st = await state();
      assert.equal(st.frameCount, shows.length - 1);
      assert.equal(st.stats.errorCount, 1);
      assert.equal(await page.textContent('#log-problems-summary'), '1 malformed line');
      assert.match(await page.textContent('#log-problem-list'), new RegExp(`line ${cut + 1}:`));
    });

    assert.deepEqual(errors, [], 'no errors in the page');
  } finally {
    await browser.close();
    await srv.close();
  }
});
