// Web Worker (module) that loads and parses an .rcg log off the page's thread.
// In:  { url } or { file } (a File / Blob).
// Out: { type: 'header', header }, { type: 'batch', packed, messages, bytes, total }
//      (packed: frames in frame_pack.mjs form),
//      { type: 'done', header, stats, bytes, total, ms }, { type: 'error', message }.
// Gzipped logs are recognised by their magic bytes and inflated with
// DecompressionStream; frames are posted in batches while the log streams in.

import { RcgParser } from './rcg_parser.mjs';
import { packFrames } from './frame_pack.mjs';

const BATCH_MS = 120;

// Returns a byte stream that yields `first` and then the rest of `reader`.
function replayStream(first, reader, onBytes) {
  let sentFirst = false;
  return new ReadableStream({
    async pull(controller) {
      if (!sentFirst) {
        sentFirst = true;
        controller.enqueue(first);
        return;
      }
      const { value, done } = await reader.read();
      if (done) { controller.close(); return; }
      onBytes(value.byteLength);
      controller.enqueue(value);
    },
    cancel(reason) { return reader.cancel(reason); },
  });
}

async function textStream(byteStream, onBytes) {
  const reader = byteStream.getReader();
  let first = await reader.read();
  while (!first.done && first.value.byteLength === 0) first = await reader.read();
  if (first.done) return null;
  onBytes(first.value.byteLength);
  const bytes = first.value;
  let stream = replayStream(bytes, reader, onBytes);
  if (bytes[0] === 0x1f && bytes[1] === 0x8b) stream = stream.pipeThrough(new DecompressionStream('gzip'));
  return stream.pipeThrough(new TextDecoderStream());
}

async function load(msg) {
  const t0 = performance.now();
  let byteStream;
  let total = 0;
  if (msg.file) {
    byteStream = msg.file.stream();
    total = msg.file.size;
  } else {
    const res = await fetch(msg.url);
    if (!res.ok) throw new Error(`HTTP ${res.status} ${res.statusText} for ${msg.url}`);
    total = Number(res.headers.get('content-length')) || 0;
    byteStream = res.body;
  }
  let bytes = 0;
  const parser = new RcgParser();
  const text = await textStream(byteStream, (n) => { bytes += n; });
  let sentHeader = false;
  let last = 0;
  const flush = () => {
    if (!sentHeader && parser.format !== null && parser.stats.showLines > 0) {
      self.postMessage({ type: 'header', header: parser.header() });
      sentHeader = true;
    }
    const { frames, messages } = parser.drain({ release: true });
    if (frames.length || messages.length) {
      const packed = packFrames(frames);
      self.postMessage({ type: 'batch', packed, messages, bytes, total, stats: parser.stats },
        [packed.data.buffer]);
    }
    last = performance.now();
  };
  if (text) {
    const reader = text.getReader();
    for (;;) {
      const { value, done } = await reader.read();
      if (done) break;
      parser.push(value);
      // the first frames go out at once so the page can draw something
      if ((!sentHeader && parser.stats.showLines > 0) || performance.now() - last > BATCH_MS) flush();
    }
  }
  parser.finish();
  flush();
  self.postMessage({
    type: 'done', header: parser.header(), stats: parser.stats, bytes, total,
    ms: Math.round(performance.now() - t0),
  });
}

self.onmessage = (ev) => {
  load(ev.data).catch((e) => self.postMessage({ type: 'error', message: e.message || String(e) }));
};
