#!/usr/bin/env node
// Tabulates a webgl test run (the result.json each webgl/<case> test writes) as Markdown, for
// docs/fidelity.md:  ctest --test-dir build -L webgl; node scripts/webgl/report.mjs build/artifacts/webgl
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { readManifest } from './lib/manifest.mjs';

const here = path.dirname(fileURLToPath(import.meta.url));
const results = process.argv[2] ?? path.join(here, '..', '..', 'build', 'artifacts', 'webgl');
const manifest = readManifest(process.argv[3] ?? path.join(here, '..', '..', 'tests', 'webgl', 'probes.json'));
const rows = [];
const counts = {};
for (const c of manifest.cases) {
  const f = path.join(results, c.name, 'result.json');
  const r = fs.existsSync(f) ? JSON.parse(fs.readFileSync(f, 'utf8')) : { status: 'not run' };
  counts[r.status] = (counts[r.status] ?? 0) + 1;
  const expect = c.requires ? `requires ${c.requires}` : c.undefined !== undefined ? 'undefined' : 'match';
  const max = typeof r.max_abs === 'number' ? `${Math.round(r.max_abs * 255)}/255` : '-';
  const frac = typeof r.fraction_over === 'number' ? `${(r.fraction_over * 100).toFixed(2)}%` : '-';
  rows.push(`| ${c.name} | ${expect} | ${max} | ${frac} | ${r.status} |`);
}
console.log('| case | expectation | max diff | pixels over 1/255 | status |');
console.log('|---|---|---|---|---|');
for (const r of rows) console.log(r);
console.log('');
console.log(Object.entries(counts).map(([k, v]) => `${k}: ${v}`).join(', '));
