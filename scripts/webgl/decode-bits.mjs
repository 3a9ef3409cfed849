#!/usr/bin/env node
// Decodes the undefined-maths probes (tests/webgl/probes/undefined/*.glsl, which show the exact
// bits of each value in 8-pixel strips) from toyrun's image and the browser reference:
//   node scripts/webgl/decode-bits.mjs build/artifacts/webgl
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { readPng } from './lib/png.mjs';
import { readManifest } from './lib/manifest.mjs';

const here = path.dirname(fileURLToPath(import.meta.url));
const results = process.argv[2] ?? path.join(here, '..', '..', 'build', 'artifacts', 'webgl');
const manifest = readManifest(path.join(here, '..', '..', 'tests', 'webgl', 'probes.json'));

// The expressions of `float v[N] = float[N](...);`, split at top-level commas.
function expressions(file) {
  const src = fs.readFileSync(file, 'utf8');
  const m = /float v\[\d+\] = float\[\d+\]\(([\s\S]*?)\);\n/.exec(src);
  const out = [];
  let depth = 0, cur = '';
  for (const ch of m[1]) {
    if (ch === '(') depth++;
    if (ch === ')') depth--;
    if (ch === ',' && depth === 0) { out.push(cur.trim()); cur = ''; } else cur += ch;
  }
  out.push(cur.trim());
  return out.map((e) => e.replace(/\s+/g, ' ').replace(/ \* one\b/g, '').replace(/\bone\b/g, '1.0').replace(/\bzero\b/g, '0.0'));
}

function decode(img, k) {
  const x = k * 8 + 4;
  const at = (y) => img.data.subarray((y * img.width + x) * 4, (y * img.width + x) * 4 + 3);
  const [b3, b2, b1] = at(0);          // top row: fragCoord.y high
  const [b0] = at(img.height - 1);
  const u = ((b3 << 24) | (b2 << 16) | (b1 << 8) | b0) >>> 0;
  const f = new Float32Array(new Uint32Array([u]).buffer)[0];
  const s = Number.isNaN(f) ? 'NaN' : Object.is(f, -0) ? '-0' : String(Number(f.toPrecision(7)));
  return `${s} (0x${u.toString(16).padStart(8, '0')})`;
}

console.log('| expression | toyrun (llvmpipe) | browser (SwiftShader) |');
console.log('|---|---|---|');
for (const c of manifest.cases.filter((c) => c.name.startsWith('undefined/'))) {
  const exprs = expressions(c.probePath);
  const ref = readPng(path.join(manifest.refsDir, c.name + '.png'));
  const actualFile = path.join(results, c.name, 'actual.png');
  const act = fs.existsSync(actualFile) ? readPng(actualFile) : null;
  exprs.forEach((e, k) => {
    console.log(`| \`${e}\` | ${act ? decode(act, k) : 'not run'} | ${decode(ref, k)} |`);
  });
}
