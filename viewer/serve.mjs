#!/usr/bin/env node
// Serves the viewer and one .rcg log on 127.0.0.1 and prints the URL to open.
// Usage: node viewer/serve.mjs [LOG.rcg[.gz]] [--port N]   (Ctrl-C stops it)

import fs from 'node:fs';
import path from 'node:path';
import { startServer, logName } from './node/server.mjs';

const DEFAULT_PORT = 8300;
const PORT_TRIES = 20;

function usage(code) {
  const out = code ? process.stderr : process.stdout;
  out.write('usage: scripts/view.sh [LOG.rcg] [--port N]\n'
    + '  Serves the replay viewer on http://127.0.0.1:PORT/ (default port 8300, or the next free one)\n'
    + '  and the given game log; prints the URL to open. Ctrl-C stops the server.\n');
  process.exit(code);
}

function parseArgs(argv) {
  const a = { log: null, port: null };
  for (let i = 0; i < argv.length; i++) {
    const s = argv[i];
    if (s === '-h' || s === '--help') usage(0);
    else if (s === '--port') a.port = Number(argv[++i]);
    else if (s.startsWith('--port=')) a.port = Number(s.slice(7));
    else if (s.startsWith('-')) { process.stderr.write(`unknown option ${s}\n`); usage(2); }
    else if (a.log) { process.stderr.write('only one log can be given\n'); usage(2); }
    else a.log = s;
  }
  if (a.port !== null && (!Number.isInteger(a.port) || a.port < 0 || a.port > 65535)) {
    process.stderr.write('--port needs a number 0..65535\n');
    usage(2);
  }
  return a;
}

async function listen(logs, port) {
  if (port !== null) return startServer({ logs, port });
  for (let k = 0; k < PORT_TRIES; k++) {
    try {
      return await startServer({ logs, port: DEFAULT_PORT + k });
    } catch (e) {
      if (e.code !== 'EADDRINUSE') throw e;
    }
  }
  return startServer({ logs, port: 0 });
}

async function main() {
  const args = parseArgs(process.argv.slice(2));
  const logs = {};
  let name = null;
  if (args.log) {
    const file = path.resolve(args.log);
    let st;
    try { st = fs.statSync(file); } catch { st = null; }
    if (!st || !st.isFile()) { process.stderr.write(`view: no such log file: ${args.log}\n`); process.exit(1); }
    name = logName(file);
    logs[name] = file;
  }
  let srv;
  try {
    srv = await listen(logs, args.port);
  } catch (e) {
    process.stderr.write(`view: cannot listen on 127.0.0.1:${args.port}: ${e.message}\n`);
    process.exit(1);
  }
  process.stdout.write(`Fuzzball viewer: ${srv.url(name)}\n`);
  if (name) {
    const mb = (fs.statSync(logs[name]).size / 1e6).toFixed(1);
    process.stdout.write(`Serving ${logs[name]} (${mb} MB). Open the URL in a browser; Ctrl-C stops the server.\n`);
  } else {
    process.stdout.write('No log given: open the URL and drop an .rcg file on the page. Ctrl-C stops the server.\n');
  }
  const stop = () => { srv.close().then(() => process.exit(0)); setTimeout(() => process.exit(0), 1000).unref(); };
  process.on('SIGINT', stop);
  process.on('SIGTERM', stop);
}

main();
