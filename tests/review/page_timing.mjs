// Times a written review page in headless Chromium: load (navigation to the load event, i.e.
// the HTML parsed and the script run, over file://) and one name-filter change (every row
// matched and shown or hidden), median of N runs. Not a test: scripts/measure/review-bench.py's page is
// the usual input.
//   node tests/review/page_timing.mjs PAGE_DIR [RUNS]
import path from 'node:path';
import { pathToFileURL } from 'node:url';
import { createRequire } from 'node:module';

// playwright-core comes from toyrun's one browser package, scripts/webgl (npm ci there; the
// scripts/install-deps.sh does it).
const { chromium } = createRequire(new URL('../../scripts/webgl/package.json', import.meta.url))(
  'playwright-core');

const [dir, runsArg] = process.argv.slice(2);
const runs = Number(runsArg || 5);
const browser = await chromium.launch({
  executablePath: process.env.TOYRUN_CHROMIUM || '/usr/bin/chromium', headless: true,
  args: ['--no-sandbox', '--disable-gpu'],
});
const median = (xs) => xs.slice().sort((a, b) => a - b)[Math.floor(xs.length / 2)];
const load = [], filter = [];
let rows = 0;
for (let i = 0; i < runs; ++i) {
  const page = await browser.newPage({ viewport: { width: 1400, height: 1000 } });
  await page.goto(pathToFileURL(path.join(path.resolve(dir), 'index.html')).href);
  load.push(await page.evaluate(() => {
    const n = performance.getEntriesByType('navigation')[0];
    return n.loadEventEnd - n.startTime;
  }));
  rows = await page.$$eval('.case', (cs) => cs.length);
  filter.push(await page.evaluate(() => {
    const input = document.getElementById('name-filter');
    const t0 = performance.now();
    input.value = '/t3/';
    input.dispatchEvent(new Event('input'));
    document.body.getBoundingClientRect();  // include the layout the change causes
    return performance.now() - t0;
  }));
  await page.close();
}
await browser.close();
console.log(`${rows} rows: load ${median(load).toFixed(0)} ms, name filter ` +
            `${median(filter).toFixed(1)} ms (medians of ${runs})`);
