// tests/webgl/probes.json: the probe cases (see tests/webgl/README.md for the schema).
import fs from 'node:fs';
import path from 'node:path';

const CASE_FIELDS = new Set(['name', 'probe', 'size', 'frame', 'time', 'fps', 'mouse', 'date', 'channels',
  'toyrun_mode', 'checks', 'undefined', 'requires', 'comment']);

export function readManifest(file) {
  const doc = JSON.parse(fs.readFileSync(file, 'utf8'));
  const dir = path.dirname(path.resolve(file));
  const defaults = doc.defaults ?? {};
  const names = new Set();
  const cases = (doc.cases ?? []).map((raw) => {
    for (const k of Object.keys(raw)) {
      if (!CASE_FIELDS.has(k)) throw new Error(`${file}: case ${raw.name}: unknown field '${k}'`);
    }
    const c = { ...defaults, ...raw };
    if (!/^[A-Za-z0-9_.\-/]+$/.test(c.name ?? '') || names.has(c.name)) {
      throw new Error(`${file}: bad or repeated case name '${c.name}'`);
    }
    names.add(c.name);
    c.probePath = path.join(dir, c.probe);
    c.channelSpecs = [0, 1, 2, 3].map((i) => c.channels?.[String(i)] ?? null);
    return c;
  });
  return { file, dir, refsDir: path.join(dir, doc.refs_dir ?? 'refs'), defaults, cases };
}
