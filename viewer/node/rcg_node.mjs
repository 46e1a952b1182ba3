// Node-side loading of .rcg files (plain or gzipped) into an RcgParser.
// Used by the tests and by command-line tools; the page uses rcg_worker.mjs.

import fs from 'node:fs';
import zlib from 'node:zlib';
import { StringDecoder } from 'node:string_decoder';
import { RcgParser } from '../js/rcg_parser.mjs';

export function isGzip(bytes) {
  return bytes.length >= 2 && bytes[0] === 0x1f && bytes[1] === 0x8b;
}

export async function parseRcgFile(path) {
  const fd = await fs.promises.open(path, 'r');
  const magic = Buffer.alloc(2);
  try {
    await fd.read(magic, 0, 2, 0);
  } finally {
    await fd.close();
  }
  let stream = fs.createReadStream(path);
  if (isGzip(magic)) stream = stream.pipe(zlib.createGunzip());
  const parser = new RcgParser();
  const decoder = new StringDecoder('utf8');
  for await (const chunk of stream) parser.push(decoder.write(chunk));
  parser.push(decoder.end());
  return parser.finish();
}
