// The viewer's HTTP server and scripts/view.sh: routes, no escape from the
// viewer folder, gzip passed through untouched, URL printed, Ctrl-C stops it.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import zlib from 'node:zlib';
import { spawn } from 'node:child_process';
import { startServer } from '../node/server.mjs';
import { REPO_DIR, tmpDir } from './helpers.mjs';

function sampleLog() {
  const dir = tmpDir('srv');
  const file = path.join(dir, 'tiny game.rcg');
  fs.writeFileSync(file, 'ULG6\n(playmode 1 play_on)\n(team 1 A B 0 0)\n(show 1 ((b) 1.5 -2 0 0))\n');
  const gz = path.join(dir, 'tiny.rcg.gz');
  fs.writeFileSync(gz, zlib.gzipSync(fs.readFileSync(file)));
  return { file, gz };
}

test('server routes: page, modules, logs; nothing else', async () => {
  const { file, gz } = sampleLog();
  const srv = await startServer({ logs: { 'tiny.rcg': file, 'tiny.rcg.gz': gz } });
  try {
    const get = (p) => fetch(srv.base + p.replace(/^\//, ''));
    let r = await get('/');
    assert.equal(r.status, 200);
    assert.match(r.headers.get('content-type'), /text\/html/);
    assert.match(await r.text(), /js\/app\.mjs/);
    r = await get('/js/rcg_parser.mjs');
    assert.equal(r.status, 200);
    assert.match(r.headers.get('content-type'), /text\/javascript/);
    r = await get('/log/tiny.rcg');
    assert.equal(r.status, 200);
    assert.equal(await r.text(), fs.readFileSync(file, 'utf8'));
    r = await get('/log/tiny.rcg.gz');
    assert.equal(r.headers.get('content-type'), 'application/gzip');
    assert.equal(r.headers.get('content-encoding'), null);
    assert.deepEqual(Buffer.from(await r.arrayBuffer()), fs.readFileSync(gz));
    for (const bad of ['/log/other.rcg', '/package.json', '/serve.mjs', '/node/server.mjs',
      '/js/..%2fserve.mjs', '/js/%2e%2e/package.json', '/node_modules/playwright-core/package.json']) {
      r = await get(bad);
      assert.equal(r.status, 404, bad);
    }
    assert.equal(srv.url('tiny.rcg'), `${srv.base}?log=log/tiny.rcg`);
  } finally {
    await srv.close();
  }
});

test('scripts/view.sh prints the URL, serves the log from any directory, stops on Ctrl-C', async () => {
  const { file } = sampleLog();
  const child = spawn(path.join(REPO_DIR, 'scripts', 'view.sh'), [file, '--port', '0'], { cwd: '/', stdio: ['ignore', 'pipe', 'pipe'] });
  let out = '';
  let err = '';
  child.stderr.on('data', (d) => { err += d; });
  const url = await new Promise((resolve, reject) => {
    const timer = setTimeout(() => reject(new Error(`no URL printed: ${out} ${err}`)), 5000);
    child.stdout.on('data', (d) => {
      out += d;
      const m = /(http:\/\/127\.0\.0\.1:\d+\/\?log=\S+)/.exec(out);
      if (m) { clearTimeout(timer); resolve(m[1]); }
    });
    child.on('exit', (code) => reject(new Error(`view.sh exited ${code}: ${err}`)));
  });
  try {
    assert.match(url, /\?log=log\/tiny_game\.rcg$/);
    const page = await fetch(url);
    assert.equal(page.status, 200);
    const log = new URL(new URL(url).searchParams.get('log'), url);
    assert.equal(await (await fetch(log)).text(), fs.readFileSync(file, 'utf8'));
  } finally {
    const exited = new Promise((resolve) => child.on('exit', (code, signal) => resolve({ code, signal })));
    child.kill('SIGINT');
    const res = await Promise.race([exited, new Promise((r) => setTimeout(() => r('timeout'), 3000))]);
    if (res === 'timeout') child.kill('SIGKILL');
    assert.deepEqual(res, { code: 0, signal: null });
  }
});

test('scripts/view.sh rejects a missing log with a message', async () => {
  const child = spawn(path.join(REPO_DIR, 'scripts', 'view.sh'), ['/nonexistent/game.rcg'], { stdio: ['ignore', 'pipe', 'pipe'] });
  let err = '';
  child.stderr.on('data', (d) => { err += d; });
  const code = await new Promise((resolve) => child.on('exit', resolve));
  assert.equal(code, 1);
  assert.match(err, /no such log file/);
});
