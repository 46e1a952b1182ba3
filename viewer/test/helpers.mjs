// Test helpers: locating the recorded traces, reading raw .rcg lines with
// regular expressions (deliberately not with the viewer's parser, so the tests
// compare two independent readings), building synthetic logs, and a minimal PNG
// decoder for checking pixels of rendered pictures.

import fs from 'node:fs';
import path from 'node:path';
import zlib from 'node:zlib';
import { fileURLToPath } from 'node:url';
import { test } from 'node:test';
import assert from 'node:assert/strict';

export const VIEWER_DIR = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
export const REPO_DIR = path.resolve(VIEWER_DIR, '..');
// FUZZBALL_SHARED_DIR as in the C++ and Python tests, else the shared/ folder beside the repo.
export const SHARED_DIR = process.env.FUZZBALL_SHARED_DIR
  ? path.resolve(process.env.FUZZBALL_SHARED_DIR) : path.resolve(REPO_DIR, '..', 'shared');
export const TRACES_DIR = path.join(SHARED_DIR, 'rcss-traces');
export const BUILD_DIR = path.join(REPO_DIR, 'build');

export function traceLogs() {
  if (!fs.existsSync(TRACES_DIR)) return [];
  return fs.readdirSync(TRACES_DIR).sort()
    .map((d) => ({ name: d, file: path.join(TRACES_DIR, d, 'game.rcg') }))
    .filter((t) => fs.existsSync(t.file));
}

export const NO_TRACES = `recorded traces not found at ${TRACES_DIR} (the shared/ folder beside `
  + 'the repo, or set FUZZBALL_SHARED_DIR to the folder holding rcss-traces/)';

export const IN_CI = ['true', '1', 'yes'].includes((process.env.CI || '').trim().toLowerCase());
// scripts/test_viewer.sh looks for this in the TAP output to report the run as skipped.
export const UNAVAILABLE = 'cannot run here:';

// A test that cannot run here (`reason`: no recordings, no browser) is skipped with the
// reason; in CI it fails with it instead, so a broken setup never passes as green.
export function gatedTest(name, options, reason, fn) {
  if (!reason) return test(name, options, fn);
  if (IN_CI) return test(name, options, () => assert.fail(`${reason} (CI: a test that cannot run is a failure)`));
  return test(name, { ...options, skip: `${UNAVAILABLE} ${reason}` }, fn);
}

export function tmpDir(tag) {
  const dir = path.join(BUILD_DIR, 'tmp', 'viewer-tests');
  fs.mkdirSync(dir, { recursive: true });
  return fs.mkdtempSync(path.join(dir, `${tag}-`));
}

// ---- raw reading -----------------------------------------------------------

export function rawLines(text) {
  const lines = text.split('\n');
  if (lines[lines.length - 1] === '') lines.pop();
  return lines;
}

const PLAYER_RE = /\(\((l|r) (\d+)\) (\d+) (0x[0-9a-fA-F]+|0) (\S+) (\S+) (\S+) (\S+) (\S+) (\S+)/g;

// Every show line with what the regexes see in it, and the play mode and
// team line that were in force for it.
export function rawShows(text) {
  const out = [];
  let mode = '';
  let team = null;
  rawLines(text).forEach((line, k) => {
    let m;
    if ((m = /^\(playmode (\d+) (\w+)\)$/.exec(line))) mode = m[2];
    else if ((m = /^\(team (\d+) (\S+) (\S+) (\d+) (\d+)/.exec(line))) {
      team = { l: m[2], r: m[3], sl: Number(m[4]), sr: Number(m[5]) };
    } else if ((m = /^\(show (\d+) /.exec(line))) {
      out.push({ lineNo: k + 1, time: Number(m[1]), text: line, mode, team });
    }
  });
  return out;
}

export function rawBall(line) {
  const m = /\(\(b\) (\S+) (\S+) (\S+) (\S+)\)/.exec(line);
  return { x: Number(m[1]), y: Number(m[2]), vx: Number(m[3]), vy: Number(m[4]) };
}

export function rawPlayers(line) {
  const matches = [...line.matchAll(PLAYER_RE)];
  return matches.map((m, k) => {
    const seg = line.slice(m.index, k + 1 < matches.length ? matches[k + 1].index : line.length);
    const s = /\(s (\S+) (\S+) (\S+)(?: (\S+))?\)/.exec(seg);
    const v = /\(v ([hl]) (\d+)\)/.exec(seg);
    const c = /\(c ([\d ]+)\)/.exec(seg);
    const fp = /\(fp (\S+) (\S+)\)/.exec(seg);
    return {
      side: m[1], unum: Number(m[2]), type: Number(m[3]), state: parseInt(m[4], 16),
      x: Number(m[5]), y: Number(m[6]), vx: Number(m[7]), vy: Number(m[8]),
      body: Number(m[9]), neck: Number(m[10]),
      stamina: Number(s[1]), effort: Number(s[2]), recovery: Number(s[3]),
      capacity: s[4] === undefined ? null : Number(s[4]),
      viewQuality: v[1], viewWidth: Number(v[2]),
      counts: c[1].trim().split(' ').map(Number),
      focus: fp ? [Number(fp[1]), Number(fp[2])] : null,
    };
  });
}

export function rawTags(text) {
  const tags = {};
  rawLines(text).slice(1).forEach((line) => {
    const m = /^\((\w+)/.exec(line);
    const t = m ? m[1] : '(other)';
    tags[t] = (tags[t] || 0) + 1;
  });
  return tags;
}

export function rawMessages(text) {
  return rawLines(text).filter((l) => l.startsWith('(msg '))
    .map((l) => /^\(msg (\d+) (\d+) "(.*)"\)$/.exec(l)).map((m) => ({ time: Number(m[1]), board: Number(m[2]), text: m[3] }));
}

export function rawParam(text, list, name) {
  const line = rawLines(text).find((l) => l.startsWith(`(${list} `));
  const m = new RegExp(`\\(${name} ([^()\\s]+)\\)`).exec(line);
  return m ? Number(m[1]) : undefined;
}

// Indices spread over n frames: first, last and a few in between.
export function sampleIndices(n, k = 6) {
  const out = new Set([0, n - 1]);
  for (let j = 1; j < k; j++) out.add(Math.floor((j * (n - 1)) / k));
  return [...out].filter((i) => i >= 0).sort((a, b) => a - b);
}

// ---- synthetic logs (derived from recorded ULG6 lines) ----------------------

// ULG5: monitor-v4 player bodies: no (fp ...) and 11 counters.
export function toUlg5(text) {
  return rawLines(text).map((line, k) => {
    if (k === 0) return 'ULG5';
    if (!line.startsWith('(show ')) return line;
    return line.replace(/ \(fp \S+ \S+\)/g, '').replace(/\(c ((?:\d+ ){10}\d+) \d+\)/g, '(c $1)');
  }).join('\n') + '\n';
}

const COUNTERS = ['kick', 'dash', 'turn', 'catch', 'move', 'turn_neck', 'change_view', 'say',
  'tackle', 'pointto', 'attentionto', 'change_focus'];

// JSON log (rcssserver 19: an array, one element per line), from the raw text.
export function toJson(text) {
  const els = [{ version: '19.0.0' }, { timestamp: '2026-12-14T21:12:04+0000' }];
  for (const line of rawLines(text).slice(1)) {
    let m;
    if (line.startsWith('(server_param ')) {
      els.push({ server_param: { stamina_max: rawParam(text, 'server_param', 'stamina_max'), simulator_step: 100 } });
    } else if (line.startsWith('(player_param ')) {
      els.push({ player_param: { player_types: 18 } });
    } else if ((m = /^\(player_type \(id (\d+)\)/.exec(line))) {
      els.push({ player_type: { id: Number(m[1]) } });
    } else if ((m = /^\(playmode (\d+) (\w+)\)$/.exec(line))) {
      els.push({ playmode: { time: Number(m[1]), mode: m[2] } });
    } else if ((m = /^\(team (\d+) (\S+) (\S+) (\d+) (\d+)\)$/.exec(line))) {
      els.push({ team: { time: Number(m[1]), l: { name: m[2], score: Number(m[4]) }, r: { name: m[3], score: Number(m[5]) } } });
    } else if ((m = /^\(msg (\d+) (\d+) "(.*)"\)$/.exec(line))) {
      els.push({ msg: { time: Number(m[1]), board: Number(m[2]), message: m[3] } });
    } else if ((m = /^\(show (\d+) /.exec(line))) {
      const players = rawPlayers(line).map((p) => {
        const o = {
          side: p.side, unum: p.unum, type: p.type, state: p.state, x: p.x, y: p.y, vx: p.vx, vy: p.vy,
          body: p.body, neck: p.neck, vq: p.viewQuality, vw: p.viewWidth,
          stamina: p.stamina, effort: p.effort, recovery: p.recovery, capacity: p.capacity,
        };
        p.counts.forEach((c, k) => { o[COUNTERS[k]] = c; });
        return o;
      });
      els.push({ show: { time: Number(m[1]), ball: rawBall(line), players } });
    }
  }
  return `[\n${els.map((e) => JSON.stringify(e)).join(',\n')}\n]\n`;
}

// ---- PNG -------------------------------------------------------------------

// Decodes an 8-bit, non-interlaced RGB or RGBA PNG (what Chromium writes).
export function decodePng(buf) {
  const sig = '89504e470d0a1a0a';
  if (buf.subarray(0, 8).toString('hex') !== sig) throw new Error('not a PNG');
  let pos = 8;
  let width = 0;
  let height = 0;
  let colorType = 0;
  const idat = [];
  while (pos < buf.length) {
    const len = buf.readUInt32BE(pos);
    const type = buf.toString('ascii', pos + 4, pos + 8);
    const data = buf.subarray(pos + 8, pos + 8 + len);
    if (type === 'IHDR') {
      width = data.readUInt32BE(0);
      height = data.readUInt32BE(4);
      if (data[8] !== 8 || data[12] !== 0) throw new Error('only 8-bit non-interlaced PNGs');
      colorType = data[9];
    } else if (type === 'IDAT') idat.push(data);
    else if (type === 'IEND') break;
    pos += 12 + len;
  }
  const bpp = colorType === 6 ? 4 : colorType === 2 ? 3 : 0;
  if (!bpp) throw new Error(`PNG color type ${colorType} not supported`);
  const raw = zlib.inflateSync(Buffer.concat(idat));
  const stride = width * bpp;
  const px = Buffer.alloc(height * stride);
  for (let y = 0; y < height; y++) {
    const f = raw[y * (stride + 1)];
    const src = raw.subarray(y * (stride + 1) + 1, (y + 1) * (stride + 1));
    const out = px.subarray(y * stride, (y + 1) * stride);
    const up = y ? px.subarray((y - 1) * stride, y * stride) : null;
    for (let i = 0; i < stride; i++) {
      const a = i >= bpp ? out[i - bpp] : 0;
      const b = up ? up[i] : 0;
      const c = up && i >= bpp ? up[i - bpp] : 0;
      let v;
      switch (f) {
        case 0: v = src[i]; break;
        case 1: v = src[i] + a; break;
        case 2: v = src[i] + b; break;
        case 3: v = src[i] + ((a + b) >> 1); break;
        case 4: {
          const p = a + b - c;
          const pa = Math.abs(p - a);
          const pb = Math.abs(p - b);
          const pc = Math.abs(p - c);
          v = src[i] + (pa <= pb && pa <= pc ? a : pb <= pc ? b : c);
          break;
        }
        default: throw new Error(`bad PNG filter ${f}`);
      }
      out[i] = v & 0xff;
    }
  }
  return {
    width, height,
    pixel(x, y) {
      const o = Math.round(y) * stride + Math.round(x) * bpp;
      return [px[o], px[o + 1], px[o + 2]];
    },
  };
}

export function hexRgb(hex) {
  const n = parseInt(hex.slice(1), 16);
  return [(n >> 16) & 255, (n >> 8) & 255, n & 255];
}

export function colorClose(a, b, tol = 40) {
  return a.every((v, k) => Math.abs(v - b[k]) <= tol);
}

// A field player standing alone (no other player or the ball within clearM),
// so a pixel inside its circle belongs to it.
export function lonePlayer(line, clearM = 3.5) {
  const ps = rawPlayers(line).filter((p) => p.state !== 0);
  const fieldPlayers = ps.filter((p) => (p.state & 0x8) === 0); // a goalie has an inner ring
  const ball = rawBall(line);
  return fieldPlayers.find((p) => ps.every((q) => q === p || Math.hypot(q.x - p.x, q.y - p.y) > clearM)
    && Math.hypot(ball.x - p.x, ball.y - p.y) > clearM && Math.abs(p.x) < 50 && Math.abs(p.y) < 32);
}

// A point inside a drawn player's circle away from its number and body line.
export function insidePoint(cx, cy, r, bodyDeg) {
  const a = ((bodyDeg + 180) * Math.PI) / 180;
  return { x: cx + Math.cos(a) * r * 0.72, y: cy + Math.sin(a) * r * 0.72 };
}
