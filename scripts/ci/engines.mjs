// Checks that every package of a package-lock.json accepts a Node.js version: each `engines.node`
// range (the root package's and every installed dependency's) must contain VERSION. Reads the
// lock file only, so it needs no node_modules and no network.
//   node scripts/ci/engines.mjs LOCKFILE VERSION
// Exit 0: all accept; 1: a package refuses VERSION or has a range this checker cannot read
// (named, so the range is looked at rather than passed); 2: usage or unreadable lock file.
import fs from 'node:fs';

const [lockPath, version] = process.argv.slice(2);
const parse = (v) => {
  const m = /^v?(\d+)(?:\.(\d+|x|\*))?(?:\.(\d+|x|\*))?$/.exec(v.trim());
  if (!m) return null;
  return [m[1], m[2], m[3]].map((p) => (p === undefined || p === 'x' || p === '*' ? null : Number(p)));
};
const target = version && parse(version);
if (!lockPath || !target || target.includes(null)) {
  console.error('usage: engines.mjs LOCKFILE VERSION (VERSION as 18.19.0)');
  process.exit(2);
}
const cmp = (a, b) => {
  for (let i = 0; i < 3; ++i) if ((a[i] ?? 0) !== (b[i] ?? 0)) return (a[i] ?? 0) - (b[i] ?? 0);
  return 0;
};
// One comparator (">=18", "^14.19.0", "18.x", "*"); undefined when it is not understood.
const accepts = (comp, v) => {
  if (comp === '*' || comp === '') return true;
  const m = /^(>=|<=|>|<|=|\^|~)?\s*(.+)$/.exec(comp);
  const p = parse(m[2]);
  if (!p) return undefined;
  const base = p.map((x) => x ?? 0);
  switch (m[1]) {
    case '>=': return cmp(v, base) >= 0;
    case '>': return cmp(v, base) > 0;
    case '<=': return cmp(v, base) <= 0;
    case '<': return cmp(v, base) < 0;
    case '^': return cmp(v, base) >= 0 && v[0] === base[0];
    case '~': return cmp(v, base) >= 0 && v[0] === base[0] && v[1] === base[1];
    default: // "=" or a bare version: the parts given must be equal
      return p.every((x, i) => x === null || x === v[i]);
  }
};
// A range: alternatives joined by "||", each a space-separated conjunction.
const inRange = (range, v) => {
  let unknown = false;
  for (const alt of range.split('||')) {
    const comps = alt.trim().replace(/(>=|<=|>|<|=|\^|~)\s+/g, '$1').split(/\s+/);
    const results = comps.map((c) => accepts(c, v));
    if (results.includes(undefined)) unknown = true;
    else if (results.every(Boolean)) return true;
  }
  return unknown ? undefined : false;
};

let lock;
try {
  lock = JSON.parse(fs.readFileSync(lockPath, 'utf8'));
} catch (e) {
  console.error(`${lockPath}: ${e.message}`);
  process.exit(2);
}
let bad = 0;
let checked = 0;
for (const [where, pkg] of Object.entries(lock.packages ?? {})) {
  const range = pkg.engines?.node;
  if (range === undefined) continue;
  ++checked;
  const name = where === '' ? `${lock.name} (the package itself)` : `${where.replace(/^.*node_modules\//, '')}@${pkg.version}`;
  const ok = inRange(range, target);
  if (ok === undefined) {
    console.error(`${lockPath}: ${name}: engines.node "${range}" is not a range this check reads`);
    ++bad;
  } else if (!ok) {
    console.error(`${lockPath}: ${name}: engines.node "${range}" refuses Node.js ${version}`);
    ++bad;
  }
}
if (!lock.packages || checked === 0) {
  console.error(`${lockPath}: no package names an engines.node range (lockfileVersion 2 or 3 expected)`);
  process.exit(1);
}
console.log(`${lockPath}: ${checked} engines.node ranges, ${bad === 0 ? 'all accept' : `${bad} do not accept`} Node.js ${version}`);
process.exit(bad === 0 ? 0 : 1);
