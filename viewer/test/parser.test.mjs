// Parser tests: every recorded rcssserver 19 game.rcg is read by the viewer's
// parser and compared, frame by frame, with what regular expressions find in
// the raw lines; synthetic ULG5, JSON, monitor-style, gzipped, damaged and
// goal-scoring logs derived from the recorded ones check the other paths.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import zlib from 'node:zlib';
import { RcgParser, parseRcgText, PLAYMODES } from '../js/rcg_parser.mjs';
import { parseRcgFile } from '../node/rcg_node.mjs';
import { GameIndex, GOAL_LEAD_FRAMES, heatGrid } from '../js/game_index.mjs';
import { packFrames, unpackFrames } from '../js/frame_pack.mjs';
import {
  gatedTest, traceLogs, NO_TRACES, TRACES_DIR, rawShows, rawBall, rawPlayers, rawTags, rawMessages, rawParam,
  rawLines, sampleIndices, toUlg5, toJson, tmpDir,
} from './helpers.mjs';

const traces = traceLogs();
const skipTraces = traces.length ? false : NO_TRACES;
const read = (name) => fs.readFileSync(path.join(TRACES_DIR, name, 'game.rcg'), 'utf8');
// -0 and 0 are the same position (the server prints -0, JSON writes 0)
const z = (v) => (typeof v === 'number' ? v + 0 : v);
const zs = (o) => (Array.isArray(o) ? o.map(z) : Object.fromEntries(Object.entries(o).map(([k, v]) => [k, z(v)])));
const KNOWN = new Set(['show', 'playmode', 'team', 'msg', 'server_param', 'player_param', 'player_type']);

function checkPlayersAgainstRaw(frame, line, { fp = true, nCounts = 12 } = {}) {
  const raw = rawPlayers(line);
  assert.equal(frame.players.length, raw.length, `players in line`);
  raw.forEach((r, k) => {
    const p = frame.players[k];
    const who = `time ${frame.time} ${r.side}${r.unum}`;
    for (const key of ['side', 'unum', 'type', 'state', 'x', 'y', 'vx', 'vy', 'body', 'neck',
      'stamina', 'effort', 'recovery', 'capacity', 'viewQuality', 'viewWidth']) {
      assert.equal(z(p[key]), z(r[key]), `${who} ${key}`);
    }
    assert.deepEqual(p.counts, r.counts, `${who} counts`);
    assert.equal(p.counts.length, nCounts, `${who} number of counters`);
    if (fp) assert.deepEqual([p.focusDist, p.focusDir], r.focus, `${who} focus point`);
    else assert.equal(p.focusDist, null, `${who} has no focus point`);
  });
}

function checkBall(frame, line) {
  assert.deepEqual(zs(frame.ball), zs(rawBall(line)), `ball at time ${frame.time}`);
}

gatedTest('recorded rcssserver logs parse like the raw text reads', {}, skipTraces, async (t) => {
  for (const { name, file } of traces) {
    await t.test(name, () => {
      const text = fs.readFileSync(file, 'utf8');
      const g = parseRcgText(text);
      const shows = rawShows(text);
      const tags = rawTags(text);
      const unknown = Object.entries(tags).filter(([k]) => !KNOWN.has(k)).reduce((a, [, n]) => a + n, 0);

      assert.equal(g.format, rawLines(text)[0]);
      assert.equal(g.stats.errorCount, 0, JSON.stringify(g.stats.errors));
      assert.equal(g.stats.unknownLines, unknown);
      assert.equal(g.frames.length, shows.length);
      assert.equal(g.frames.length, tags.show);
      assert.equal(g.playerTypes.filter(Boolean).length, tags.player_type);
      assert.equal(g.serverParam.stamina_max, rawParam(text, 'server_param', 'stamina_max'));
      assert.equal(g.serverParam.goal_width, rawParam(text, 'server_param', 'goal_width'));

      // time, play mode and score of every frame; stopped-clock repeats counted
      shows.forEach((s, k) => {
        const f = g.frames[k];
        assert.equal(f.time, s.time, `frame ${k} time`);
        assert.equal(f.line, s.lineNo, `frame ${k} line`);
        assert.equal(f.mode, s.mode, `frame ${k} mode`);
        assert.deepEqual([f.teams.l.name, f.teams.r.name, f.teams.l.score, f.teams.r.score],
          [s.team.l, s.team.r, s.team.sl, s.team.sr], `frame ${k} teams`);
        const repeats = k && shows[k - 1].time === s.time ? g.frames[k - 1].stopped + 1 : 0;
        assert.equal(f.stopped, repeats, `frame ${k} stopped`);
      });

      // after the last line, the parser holds the final names and score
      const last = rawLines(text).filter((l) => l.startsWith('(team ')).pop().split(/[ )]/);
      assert.deepEqual([g.teams.l.name, g.teams.r.name, g.teams.l.score, g.teams.r.score],
        [last[2], last[3], Number(last[4]), Number(last[5])]);

      const msgs = rawMessages(text);
      assert.equal(g.messages.length, msgs.length);
      msgs.forEach((m, k) => assert.deepEqual(
        [g.messages[k].time, g.messages[k].board, g.messages[k].text], [m.time, m.board, m.text]));

      for (const k of sampleIndices(shows.length)) {
        checkBall(g.frames[k], shows[k].text);
        checkPlayersAgainstRaw(g.frames[k], shows[k].text);
      }
    });
  }
});

gatedTest('noisy scenarios agree with truth.jsonl (built by the recorder from the same rcg)', {}, skipTraces, () => {
  let checked = 0;
  for (const { name, file } of traces) {
    const truthFile = path.join(path.dirname(file), 'truth.jsonl');
    if (!fs.existsSync(truthFile)) continue;
    const truth = rawLines(fs.readFileSync(truthFile, 'utf8')).map((l) => JSON.parse(l));
    if (truth[0]?.source !== 'rcg') continue;
    const g = parseRcgText(fs.readFileSync(file, 'utf8'));
    const index = new GameIndex();
    index.add(g.frames);
    for (const k of sampleIndices(truth.length, 10)) {
      const rec = truth[k];
      const f = g.frames[index.frameForCycle(rec.time)];
      assert.equal(f.time, rec.time);
      assert.deepEqual(zs([f.ball.x, f.ball.y]), zs([rec.ball.x, rec.ball.y]), `${name} ball at ${rec.time}`);
      for (const tp of rec.players) {
        const p = f.players.find((q) => q.side === tp.side && q.unum === tp.unum);
        assert.deepEqual(zs([p.x, p.y, p.body, p.neck]), zs([tp.x, tp.y, tp.body, tp.neck]), `${name} ${tp.side}${tp.unum} at ${rec.time}`);
        assert.equal((p.state & 8) !== 0, tp.goalie);
      }
      checked++;
    }
  }
  assert.ok(checked > 0, 'no truth records were compared');
});

gatedTest('ULG5 log (no focus point, 11 counters) parses', {}, skipTraces, () => {
  const text6 = read('noisy_walk');
  const text5 = toUlg5(text6);
  assert.ok(!text5.includes('(fp '));
  const g5 = parseRcgText(text5);
  const shows5 = rawShows(text5);
  assert.equal(g5.format, 'ULG5');
  assert.equal(g5.stats.errorCount, 0);
  assert.equal(g5.frames.length, shows5.length);
  for (const k of sampleIndices(shows5.length)) {
    checkBall(g5.frames[k], shows5[k].text);
    checkPlayersAgainstRaw(g5.frames[k], shows5[k].text, { fp: false, nCounts: 11 });
  }
  // the pointing arm (px py before the view) is read in both versions
  const g6 = parseRcgText(text6);
  const arms = (g) => g.frames.flatMap((f) => f.players.filter((p) => p.px !== null).map((p) => [f.index, p.unum, p.px, p.py]));
  assert.ok(arms(g6).length > 0, 'noisy_walk has pointing players');
  assert.deepEqual(arms(g5), arms(g6));
});

gatedTest('JSON log (rcssserver 19 array, one element per line) parses', {}, skipTraces, () => {
  const text = read('noisy_play');
  const json = toJson(text);
  assert.ok(json.startsWith('[\n{"version"'));
  const gj = parseRcgText(json);
  const shows = rawShows(text);
  assert.equal(gj.format, 'JSON');
  assert.equal(gj.version, '19.0.0');
  assert.equal(gj.stats.errorCount, 0, JSON.stringify(gj.stats.errors));
  assert.equal(gj.stats.unknownLines, 0);
  assert.equal(gj.frames.length, shows.length);
  assert.equal(gj.serverParam.stamina_max, rawParam(text, 'server_param', 'stamina_max'));
  shows.forEach((s, k) => {
    assert.equal(gj.frames[k].mode, s.mode);
    assert.equal(gj.frames[k].teams.l.name, s.team.l);
  });
  for (const k of sampleIndices(shows.length)) {
    checkBall(gj.frames[k], shows[k].text);
    checkPlayersAgainstRaw(gj.frames[k], shows[k].text, { fp: false });
  }
  assert.equal(gj.messages.length, rawMessages(text).length);
});

gatedTest('monitor-protocol show lines with (pm N) and (tm ...) parse', {}, skipTraces, () => {
  const shows = rawShows(read('noisy_play')).slice(0, 3);
  const lines = ['ULG5'];
  shows.forEach((s, k) => lines.push(s.text.replace(/^\(show (\d+) /,
    `(show $1 (pm ${PLAYMODES.indexOf('play_on')}) (tm Alpha Beta ${k} 2) `)));
  const g = parseRcgText(`${lines.join('\n')}\n`);
  assert.equal(g.stats.errorCount, 0);
  assert.equal(g.frames.length, 3);
  assert.deepEqual(g.frames.map((f) => [f.mode, f.teams.l.name, f.teams.r.name, f.teams.l.score, f.teams.r.score]),
    [0, 1, 2].map((k) => ['play_on', 'Alpha', 'Beta', k, 2]));
  checkBall(g.frames[2], shows[2].text);
});

gatedTest('a gzipped log parses identically', {}, skipTraces, async () => {
  const src = path.join(TRACES_DIR, 'noisy_long', 'game.rcg');
  const gz = path.join(tmpDir('gz'), 'game.rcg.gz');
  fs.writeFileSync(gz, zlib.gzipSync(fs.readFileSync(src)));
  const a = await parseRcgFile(src);
  const b = await parseRcgFile(gz);
  assert.equal(b.frames.length, rawShows(fs.readFileSync(src, 'utf8')).length);
  assert.deepEqual(b.frames, a.frames);
  assert.deepEqual(b.stats, a.stats);
  assert.deepEqual(b.serverParam, a.serverParam);
});

gatedTest('feeding the text in tiny random chunks gives the same frames', {}, skipTraces, () => {
  const text = read('goalie_catch');
  const whole = parseRcgText(text);
  const p = new RcgParser();
  let seed = 12345;
  for (let i = 0; i < text.length;) {
    seed = (seed * 1103515245 + 12345) % 2147483648;
    const n = 1 + (seed % 97);
    p.push(text.slice(i, i + n));
    i += n;
  }
  p.finish();
  assert.deepEqual(p.frames, whole.frames);
  assert.deepEqual(p.messages, whole.messages);

  // as in the worker: batches drained and released while the text streams in
  const w = new RcgParser();
  const frames = [];
  const messages = [];
  for (let i = 0; i < text.length; i += 5000) {
    w.push(text.slice(i, i + 5000));
    const d = w.drain({ release: true });
    frames.push(...d.frames);
    messages.push(...d.messages);
  }
  w.finish();
  const d = w.drain({ release: true });
  frames.push(...d.frames);
  messages.push(...d.messages);
  assert.deepEqual(frames, whole.frames);
  assert.deepEqual(messages, whole.messages);
  assert.equal(whole.messages[whole.messages.length - 1].frame, whole.frames.length, 'the result message follows the last show');
});

gatedTest('damaged lines are reported with their line numbers and skipped', {}, skipTraces, () => {
  const lines = rawLines(read('noisy_play'));
  const showAt = lines.findIndex((l) => l.startsWith('(show 10 '));
  lines[showAt] = lines[showAt].slice(0, 300);                       // cut in the middle
  lines.splice(30, 0, '(team_graphic_l (0 0 "8 8 1 1" "........"))'); // unknown kind
  lines.splice(31, 0, 'garbage without parentheses');
  const lastShow = lines[lines.length - 3];
  assert.ok(lastShow.startsWith('(show '));
  lines.splice(lines.length - 3, 1, lastShow.replace(/\(\(b\) \S+ /, '((b) abc '));  // bad number
  const text = `${lines.join('\n')}\n(show 101 ((b) 1 2 3`;            // incomplete.rcg: cut off
  const g = parseRcgText(text);
  const cutLine = showAt < 30 ? showAt + 1 : showAt + 3;
  assert.deepEqual(g.stats.errors.map((e) => e.line), [cutLine, lines.length - 2, lines.length + 1]);
  assert.match(g.stats.errors[1].message, /ball x/);
  assert.equal(g.stats.unknownLines, 2);
  assert.deepEqual(g.stats.unknownKinds, { team_graphic_l: 1, 'non-list': 1 });
  assert.equal(g.frames.length, rawShows(read('noisy_play')).length - 2);
});

test('unsupported or empty input gives one clear error and no frames', () => {
  const g3 = parseRcgText('ULG3\n\u0000\u0001binary');
  assert.equal(g3.frames.length, 0);
  assert.match(g3.stats.errors[0].message, /ULG3 is a binary log format/);
  const html = parseRcgText('<html><body>404</body></html>\n');
  assert.match(html.stats.errors[0].message, /not an rcg game log/);
  assert.match(parseRcgText('').stats.errors[0].message, /empty log/);
});

gatedTest('goals, stopped clock and play-mode changes are indexed', {}, skipTraces, () => {
  // noisy_play with a goal for the left team at cycle 40: goal_l with the clock
  // stopped for five more shows, then the kick-off for the right team.
  const lines = rawLines(read('noisy_play'));
  const at = lines.findIndex((l) => l.startsWith('(show 40 '));
  const show40 = lines[at];
  lines.splice(at + 1, 0, '(playmode 40 goal_l)', '(team 40 TeamL TeamR 1 0)',
    show40, show40, show40, show40, show40, show40, '(playmode 40 kick_off_r)');
  const g = parseRcgText(`${lines.join('\n')}\n`);
  assert.equal(g.stats.errorCount, 0);
  const f40 = g.frames.filter((f) => f.time === 40);
  assert.deepEqual(f40.map((f) => f.stopped), [0, 1, 2, 3, 4, 5, 6]);
  assert.deepEqual(f40.map((f) => f.mode), ['play_on', 'goal_l', 'goal_l', 'goal_l', 'goal_l', 'goal_l', 'goal_l']);
  assert.equal(f40[1].teams.l.score, 1);
  assert.equal(g.frames[g.frames.length - 1].teams.l.score, 1);

  const index = new GameIndex();
  index.add(g.frames.slice(0, 50));
  index.add(g.frames.slice(50)); // incrementally, as batches arrive
  const goalFrame = f40[1].index;
  assert.deepEqual(index.goals, [{ frame: goalFrame, side: 'l', kind: 'goal' }]);
  const modes = g.frames.filter((f, k) => !k || f.mode !== g.frames[k - 1].mode).map((f) => f.index);
  assert.deepEqual(index.modeChanges, modes);
  assert.equal(index.nextGoal(0), goalFrame - GOAL_LEAD_FRAMES);
  assert.equal(index.nextGoal(goalFrame), -1);
  assert.equal(index.prevGoal(g.frames.length - 1), goalFrame - GOAL_LEAD_FRAMES);
  assert.equal(index.nextModeChange(0), modes[1]);
  assert.equal(index.prevModeChange(goalFrame), modes[1]);
  assert.equal(index.frameForCycle(40), f40[0].index);
  assert.equal(index.frameForCycle(41), f40[6].index + 1);
  assert.equal(index.frameForCycle(100000), -1);

  // a score that rises without a goal mode still counts as a goal
  const plain = rawLines(read('noisy_play'));
  const at2 = plain.findIndex((l) => l.startsWith('(show 60 '));
  plain.splice(at2, 0, '(team 60 TeamL TeamR 0 1)');
  const g2 = parseRcgText(`${plain.join('\n')}\n`);
  const i2 = new GameIndex();
  i2.add(g2.frames);
  assert.deepEqual(i2.goals.map((x) => [g2.frames[x.frame].time, x.side]), [[60, 'r']]);
});

gatedTest('packed frames (worker to page) keep every field', {}, skipTraces, () => {
  const g = parseRcgText(read('noisy_walk'));
  const packed = packFrames(g.frames);
  const back = unpackFrames(structuredClone(packed));
  assert.equal(back.length, g.frames.length);
  const f32 = (v) => (v === null ? null : Math.fround(v));
  g.frames.forEach((f, k) => {
    const b = back[k];
    assert.deepEqual([b.index, b.time, b.stopped, b.mode, b.ball, b.teams], [f.index, f.time, f.stopped, f.mode, f.ball, f.teams]);
    f.players.forEach((p, j) => {
      const q = b.players[j];
      for (const key of Object.keys(p)) {
        if (key === 'counts') assert.deepEqual(q.counts, p.counts);
        else if (typeof p[key] === 'number') assert.equal(q[key], f32(p[key]), `${key}`);
        else assert.equal(q[key], p[key], `${key}`);
      }
    });
  });
  // heat maps read packed frames without building player objects
  assert.deepEqual(heatGrid(back, 'l').cells, heatGrid(g.frames, 'l').cells);
});

gatedTest('a 20 MB log parses in a few seconds', {}, skipTraces, () => {
  const lines = rawLines(read('noisy_long'));
  const head = lines.filter((l) => !l.startsWith('(show '));
  const shows = lines.filter((l) => l.startsWith('(show '));
  const out = [lines[0], ...head.slice(1, 21)];
  let t = 1;
  let size = 0;
  while (size < 20e6) {
    for (const s of shows) {
      const line = s.replace(/^\(show \d+/, `(show ${t++}`);
      out.push(line);
      size += line.length + 1;
    }
  }
  const text = `${out.join('\n')}\n`;
  const t0 = performance.now();
  const p = new RcgParser();
  for (let i = 0; i < text.length; i += 1 << 16) p.push(text.slice(i, i + (1 << 16)));
  p.finish();
  const ms = performance.now() - t0;
  console.log(`# parsed ${(text.length / 1e6).toFixed(1)} MB, ${p.frames.length} frames in ${ms.toFixed(0)} ms`);
  assert.equal(p.frames.length, t - 1);
  assert.equal(p.stats.errorCount, 0);
  assert.ok(ms < 10000, `took ${ms} ms`);
});

// Whole games written by other tools (fuzzball-server, rcssserver): a
// colon-separated list of .rcg / .rcg.gz files in FUZZBALL_RCG_LOGS.
const extra = (process.env.FUZZBALL_RCG_LOGS || '').split(':').filter(Boolean);
test('extra game logs from FUZZBALL_RCG_LOGS parse like their raw text',
  { skip: extra.length ? false : 'FUZZBALL_RCG_LOGS not set (colon-separated .rcg files to check)' }, async () => {
    for (const file of extra) {
      const g = await parseRcgFile(file);
      const buf = fs.readFileSync(file);
      const text = buf[0] === 0x1f && buf[1] === 0x8b ? zlib.gunzipSync(buf).toString('utf8') : buf.toString('utf8');
      const shows = rawShows(text);
      assert.equal(g.stats.errorCount, 0, `${file}: ${JSON.stringify(g.stats.errors.slice(0, 3))}`);
      assert.equal(g.frames.length, shows.length, file);
      for (const k of sampleIndices(shows.length, 10)) {
        checkBall(g.frames[k], shows[k].text);
        checkPlayersAgainstRaw(g.frames[k], shows[k].text, { fp: g.format !== 'ULG5', nCounts: g.format === 'ULG5' ? 11 : 12 });
      }
    }
  });
