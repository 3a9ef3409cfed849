// PNG in and out (RGBA8, top row first, as toyrun writes them) and the comparison the tests use.
import fs from 'node:fs';
import path from 'node:path';
import { PNG } from 'pngjs';

export function readPng(file) {
  const png = PNG.sync.read(fs.readFileSync(file));
  return { width: png.width, height: png.height, data: new Uint8Array(png.data) };
}

export function writePng(file, width, height, rgba) {
  const png = new PNG({ width, height, colorType: 6, inputColorType: 6, bitDepth: 8 });
  Buffer.from(rgba.buffer, rgba.byteOffset, rgba.length).copy(png.data);
  fs.mkdirSync(path.dirname(file), { recursive: true });
  const tmp = `${file}.${process.pid}.tmp`;
  fs.writeFileSync(tmp, PNG.sync.write(png, { colorType: 6 }));
  fs.renameSync(tmp, file);
}

// As `toyrun compare`: over R, G, B, the largest difference and the fraction of pixels with a
// channel differing by more than `threshold` (1/255 by default).
export function compareImages(a, b, threshold = 1 / 255) {
  if (a.width !== b.width || a.height !== b.height) {
    return { ok: false, error: `sizes differ: ${a.width}x${a.height} vs ${b.width}x${b.height}` };
  }
  let max = 0, over = 0;
  for (let i = 0; i < a.data.length; i += 4) {
    let m = 0;
    for (let c = 0; c < 3; c++) m = Math.max(m, Math.abs(a.data[i + c] - b.data[i + c]));
    max = Math.max(max, m);
    if (m / 255 > threshold) over++;
  }
  return { ok: true, maxAbs: max / 255, fractionOver: over / (a.width * a.height) };
}
