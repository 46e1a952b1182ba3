// A small static HTTP server for the viewer page and the logs it shows, on the
// loopback interface only. Node's standard library only (no npm dependencies),
// so scripts/view.sh works without `npm ci`.
//
// Routes: /, /index.html, /style.css, /js/*  -> files of viewer/
//         /log/NAME                          -> the log registered as NAME

import fs from 'node:fs';
import http from 'node:http';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

export const VIEWER_DIR = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');

const TYPES = {
  '.html': 'text/html; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.png': 'image/png',
  '.svg': 'image/svg+xml',
  '.json': 'application/json',
};

const STATIC_FILES = new Set(['/index.html', '/style.css']);

function send(res, code, text) {
  res.writeHead(code, { 'Content-Type': 'text/plain; charset=utf-8', 'Cache-Control': 'no-store' });
  res.end(text);
}

function sendFile(req, res, file, type) {
  fs.stat(file, (err, st) => {
    if (err || !st.isFile()) { send(res, 404, 'not found\n'); return; }
    res.writeHead(200, {
      'Content-Type': type,
      'Content-Length': st.size,
      'Cache-Control': 'no-store',
      'X-Content-Type-Options': 'nosniff',
    });
    if (req.method === 'HEAD') { res.end(); return; }
    const stream = fs.createReadStream(file);
    stream.on('error', () => res.destroy());
    stream.pipe(res);
  });
}

function logType(file) {
  const fd = fs.openSync(file, 'r');
  const b = Buffer.alloc(2);
  try { fs.readSync(fd, b, 0, 2, 0); } finally { fs.closeSync(fd); }
  // gzip is sent as plain bytes (no Content-Encoding) and inflated by the page
  return b[0] === 0x1f && b[1] === 0x8b ? 'application/gzip' : 'text/plain; charset=utf-8';
}

// logs: { NAME: absolutePath }. Returns a Promise of { server, port, url(name?), close() }.
export function startServer({ logs = {}, port = 0, host = '127.0.0.1', quiet = true } = {}) {
  const logMap = new Map(Object.entries(logs).map(([k, v]) => [k, path.resolve(v)]));
  const server = http.createServer((req, res) => {
    if (req.method !== 'GET' && req.method !== 'HEAD') { send(res, 405, 'method not allowed\n'); return; }
    let pathname;
    try {
      pathname = decodeURIComponent(new URL(req.url, 'http://localhost').pathname);
    } catch {
      send(res, 400, 'bad request\n');
      return;
    }
    if (!quiet) process.stdout.write(`${req.method} ${pathname}\n`);
    if (pathname.startsWith('/log/')) {
      const file = logMap.get(pathname.slice(5));
      if (!file) { send(res, 404, 'no such log\n'); return; }
      let type;
      try { type = logType(file); } catch { send(res, 404, 'log not readable\n'); return; }
      sendFile(req, res, file, type);
      return;
    }
    if (pathname === '/') pathname = '/index.html';
    const allowed = STATIC_FILES.has(pathname) || /^\/js\/[\w.-]+\.mjs$/.test(pathname);
    if (!allowed) { send(res, 404, 'not found\n'); return; }
    const file = path.join(VIEWER_DIR, pathname);
    sendFile(req, res, file, TYPES[path.extname(file)] || 'application/octet-stream');
  });
  return new Promise((resolve, reject) => {
    server.once('error', reject);
    server.listen(port, host, () => {
      server.off('error', reject);
      const actual = server.address().port;
      const base = `http://${host}:${actual}/`;
      resolve({
        server,
        port: actual,
        base,
        url: (name) => (name ? `${base}?log=${encodeURIComponent(`log/${name}`).replace(/%2F/g, '/')}` : base),
        close: () => new Promise((r) => { server.closeAllConnections?.(); server.close(() => r()); }),
      });
    });
  });
}

// A URL-safe name for a log file: its base name, with anything odd replaced.
export function logName(file) {
  return path.basename(file).replace(/[^\w.+-]/g, '_');
}
