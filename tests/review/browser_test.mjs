// The review page in a real browser: builds a synthetic `toyrun test --json` report (a failing
// case with its actual, golden and heatmap PNGs, a passing case, and an errored case whose name
// and message are HTML), has `toyrun report html` and `toyrun compare --html` write their pages,
// opens them from file:// in headless Chromium and checks what a reviewer relies on: the images
// load, a click flips A/B, the zoom shows the pixel under the cursor in both images, the
// filters hide rows, and nothing in a name runs as HTML.
//   node tests/review/browser_test.mjs TOYRUN_BINARY WORK_DIR
import { spawnSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { pathToFileURL } from 'node:url';
import zlib from 'node:zlib';
import { createRequire } from 'node:module';

// playwright-core comes from toyrun's one browser package, scripts/webgl (npm ci there; the
// scripts/install-deps.sh does it).
const { chromium } = createRequire(new URL('../../scripts/webgl/package.json', import.meta.url))(
  'playwright-core');

const [toyrun, workArg] = process.argv.slice(2);
if (!toyrun || !workArg) {
  console.error('usage: browser_test.mjs TOYRUN_BINARY WORK_DIR');
  process.exit(2);
}
const work = path.resolve(workArg);
fs.rmSync(work, { recursive: true, force: true });
fs.mkdirSync(work, { recursive: true });

// --- a PNG encoder (RGBA8, filter 0), so the test needs no image package -----------------
const crcTable = Array.from({ length: 256 }, (_, n) => {
  let c = n;
  for (let k = 0; k < 8; ++k) c = c & 1 ? 0xedb88320 ^ (c >>> 1) : c >>> 1;
  return c >>> 0;
});
function crc32(buf) {
  let c = 0xffffffff;
  for (const b of buf) c = crcTable[(c ^ b) & 0xff] ^ (c >>> 8);
  return (c ^ 0xffffffff) >>> 0;
}
function chunk(type, data) {
  const len = Buffer.alloc(4);
  len.writeUInt32BE(data.length);
  const body = Buffer.concat([Buffer.from(type, 'ascii'), data]);
  const crc = Buffer.alloc(4);
  crc.writeUInt32BE(crc32(body));
  return Buffer.concat([len, body, crc]);
}
function png(width, height, pixel) {
  const ihdr = Buffer.alloc(13);
  ihdr.writeUInt32BE(width, 0);
  ihdr.writeUInt32BE(height, 4);
  ihdr[8] = 8;  // bit depth
  ihdr[9] = 6;  // RGBA
  const raw = Buffer.alloc(height * (1 + width * 4));
  for (let y = 0; y < height; ++y) {
    const row = y * (1 + width * 4);
    for (let x = 0; x < width; ++x) raw.set(pixel(x, y), row + 1 + x * 4);
  }
  return Buffer.concat([Buffer.from([137, 80, 78, 71, 13, 10, 26, 10]), chunk('IHDR', ihdr),
                        chunk('IDAT', zlib.deflateSync(raw)), chunk('IEND', Buffer.alloc(0))]);
}

// --- the synthetic run ----------------------------------------------------------------------
// 8x8 images whose every pixel is known: actual (30x, 30y, 100, 255), golden the same with blue
// 90, the heatmap a flat gray.
const W = 8, H = 8;
const actualPx = (x, y) => [30 * x, 30 * y, 100, 255];
const goldenPx = (x, y) => [30 * x, 30 * y, 90, 255];
const art = path.join(work, 'artifacts', 'checker');
fs.mkdirSync(art, { recursive: true });
fs.writeFileSync(path.join(art, 'actual.png'), png(W, H, actualPx));
fs.writeFileSync(path.join(art, 'golden.png'), png(W, H, goldenPx));
fs.writeFileSync(path.join(art, 'diff.png'), png(W, H, () => [40, 40, 40, 255]));

const evilName = 'evil<img src=x onerror="window.pwned=1">/8x8/t0/egl';
const report = {
  toyrun_version: 'test',
  exit_code: 1,
  summary: { cases: 3, passed: 1, failed: 1, errors: 1, updated: 0, wall_ms: 1234 },
  manifest_errors: [],
  devices: {},
  cases: [
    { name: 'solid/8x8/t0/egl', result: 'pass', manifest: 'm.golden.json', time_ms: 5,
      messages: [], artifacts: [],
      checks: [{ metric: 'rmse', channel: 'all', max: 0.01, threshold: 0.00392, value: 0.001,
                 ok: true, budget_used: 0.1 }] },
    { name: 'checker/8x8/t0/egl', result: 'fail', manifest: 'm.golden.json', time_ms: 17,
      messages: ['rmse 0.03922 > max 0.01'],
      checks: [{ metric: 'rmse', channel: 'all', max: 0.01, threshold: 0.00392, value: 0.03922,
                 ok: false, budget_used: 3.9 }],
      artifacts: ['artifacts/checker/actual.png', 'artifacts/checker/golden.png',
                  'artifacts/checker/diff.png'],
      artifacts_relative: { actual: 'artifacts/checker/actual.png',
                            golden: 'artifacts/checker/golden.png',
                            diff: 'artifacts/checker/diff.png' },
      update_command: 'toyrun test m.golden.json --update --case checker/8x8/t0/egl' },
    { name: evilName, result: 'error', manifest: 'm.golden.json', time_ms: 1,
      messages: ['<script>window.pwned=2</script> did not compile'], checks: [], artifacts: [] },
  ],
};
const reportPath = path.join(work, 'report.json');
fs.writeFileSync(reportPath, JSON.stringify(report, null, 2));

let failures = 0;
function check(ok, what, detail = '') {
  console.log(`${ok ? 'ok  ' : 'FAIL'}  ${what}${ok || !detail ? '' : ': ' + detail}`);
  if (!ok) ++failures;
}

function toyrunRun(args) {
  const r = spawnSync(toyrun, args, { encoding: 'utf8' });
  if (r.error) throw r.error;
  return r;
}

const pageDir = path.join(work, 'html');
const gen = toyrunRun(['report', 'html', reportPath, '-o', pageDir]);
check(gen.status === 0, 'toyrun report html exits 0', `exit ${gen.status}: ${gen.stderr}`);
const cmpDir = path.join(work, 'compare');
const cmp = toyrunRun(['compare', path.join(art, 'actual.png'), path.join(art, 'golden.png'),
                       '--check', 'max_abs<=0.01', '--html', cmpDir]);
check(cmp.status === 1, 'toyrun compare --html exits 1 (the check fails)',
      `exit ${cmp.status}: ${cmp.stderr}`);

// --- the browser ----------------------------------------------------------------------------
const browser = await chromium.launch({
  executablePath: process.env.TOYRUN_CHROMIUM || '/usr/bin/chromium',
  headless: true,
  args: ['--no-sandbox', '--disable-gpu', '--no-first-run', '--disable-extensions',
         '--disable-background-networking', '--disable-component-update'],
});

async function openPage(dir) {
  const page = await browser.newPage({ viewport: { width: 1400, height: 1000 } });
  const errors = [], remote = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('request', (r) => {
    if (!/^(file|data):/.test(r.url())) remote.push(r.url());
  });
  await page.goto(pathToFileURL(path.join(dir, 'index.html')).href);
  await page.waitForFunction(() => Array.from(document.images).every((i) => i.complete));
  return { page, errors, remote };
}

// Moves the mouse over pixel (x, y) of `img` (an 8x8 image drawn larger).
async function hoverPixel(page, selector, x, y, nudge = 0) {
  const box = await page.evaluate((sel) => {
    const img = document.querySelector(sel);
    const r = img.getBoundingClientRect();
    return { left: r.left + img.clientLeft, top: r.top + img.clientTop, w: img.clientWidth,
             h: img.clientHeight, nw: img.naturalWidth, nh: img.naturalHeight };
  }, selector);
  await page.mouse.move(box.left + (x + 0.5) * box.w / box.nw + nudge,
                        box.top + (y + 0.5) * box.h / box.nh);
}

// The zoom canvas's cell `di` pixels right of the centre one (13 cells of 16 px).
async function zoomCell(page, caseSel, di) {
  return page.evaluate(([sel, d]) => {
    const cv = document.querySelector(sel + ' .zoom canvas');
    const p = cv.getContext('2d').getImageData((6 + d) * 16 + 8, 6 * 16 + 8, 1, 1).data;
    return Array.from(p);
  }, [caseSel, di]);
}

const same = (a, b) => JSON.stringify(a) === JSON.stringify(b);

{
  const { page, errors, remote } = await openPage(pageDir);
  const order = await page.$$eval('.case', (cs) => cs.map((c) => c.dataset.status));
  check(same(order, ['fail', 'error', 'pass']), 'failures first', JSON.stringify(order));
  const sizes = await page.$$eval('img', (is) => is.map((i) => [i.naturalWidth, i.naturalHeight]));
  check(sizes.length === 2 && sizes.every(([w, h]) => w === W && h === H),
        'the flip image and the heatmap load (naturalWidth 8)', JSON.stringify(sizes));

  // Escaping: the HTML in a name and a message is text.
  const evil = await page.evaluate(() => ({
    pwned: window.pwned,
    name: document.querySelector('.case[data-status=error] .name').textContent,
    imgs: document.querySelectorAll('.case[data-status=error] img').length,
    scripts: document.querySelectorAll('main script').length,
  }));
  check(evil.pwned === undefined && evil.imgs === 0 && evil.scripts === 0,
        'HTML in a case name or message does not run', JSON.stringify(evil));
  check(evil.name === evilName, 'the name is shown as written', evil.name);

  const fail = '.case[data-status=fail]';
  const ab = `${fail} img.ab`;
  const src0 = await page.$eval(ab, (i) => i.getAttribute('src'));
  check(src0 === 'img/0/actual.png', 'A (actual) shows first, by a relative path', src0);

  // Zoom: the pixel under the cursor in both images.
  await hoverPixel(page, ab, 5, 2);
  const want = 'A actual  150 60 100 255';
  const wantB = 'B golden  150 60 90 255';
  let text = '';
  try {
    await page.waitForFunction(([sel, a, b]) => {
      const t = document.querySelector(sel + ' .zoom .pixel').textContent;
      return t.includes(a) && t.includes(b);
    }, [fail, want, wantB], { timeout: 5000 });
  } catch (e) { /* reported below */ }
  text = await page.$eval(`${fail} .zoom .pixel`, (e) => e.textContent);
  check(text.includes('pixel (5, 2)') && text.includes(want) && text.includes(wantB),
        'the zoom reads pixel (5, 2) of actual and golden', JSON.stringify(text));
  check(same(await zoomCell(page, fail, 0), [150, 60, 100, 255]) &&
        same(await zoomCell(page, fail, 1), [180, 60, 100, 255]) &&
        same(await zoomCell(page, fail, -1), [120, 60, 100, 255]),
        'the zoom is nearest-neighbour, centred on the cursor',
        JSON.stringify([await zoomCell(page, fail, -1), await zoomCell(page, fail, 0),
                        await zoomCell(page, fail, 1)]));

  // Flip: a click shows B (golden), the zoom then magnifies B; a second click shows A again.
  await page.click(ab, { position: { x: 10, y: 10 } });
  const src1 = await page.$eval(ab, (i) => i.getAttribute('src'));
  check(src1 === 'img/0/golden.png', 'a click flips to B (golden)', src1);
  await page.waitForFunction((sel) => document.querySelector(sel).naturalWidth > 0, ab);
  await hoverPixel(page, ab, 5, 2, 1);
  check(same(await zoomCell(page, fail, 0), [150, 60, 90, 255]), 'the zoom shows B after a flip',
        JSON.stringify(await zoomCell(page, fail, 0)));
  const label = await page.$eval(`${fail} .ab-label`, (e) => e.textContent);
  check(label === 'B: golden', 'the caption says B', label);
  await page.click(ab, { position: { x: 10, y: 10 } });
  const src2 = await page.$eval(ab, (i) => i.getAttribute('src'));
  check(src2 === 'img/0/actual.png', 'a second click flips back to A', src2);

  const update = await page.$eval(`${fail} .update code`, (e) => e.textContent);
  check(update === 'toyrun test m.golden.json --update --case checker/8x8/t0/egl',
        'the update command is shown', update);

  // Filters: status, then name (substring and glob).
  const visible = () => page.$$eval('.case', (cs) => cs.filter((c) => !c.hidden)
                                                       .map((c) => c.dataset.status));
  await page.uncheck('input[name=status][value=pass]');
  let v = await visible();
  check(same(v, ['fail', 'error']), 'unticking pass hides the passing row', JSON.stringify(v));
  check(await page.isHidden('.case[data-status=pass]'), 'the passing row is not displayed');
  await page.check('input[name=status][value=pass]');
  await page.fill('#name-filter', 'solid');
  v = await visible();
  check(same(v, ['pass']), 'the name filter (substring) keeps only solid/...', JSON.stringify(v));
  await page.fill('#name-filter', 'checker/*/egl');
  v = await visible();
  check(same(v, ['fail']), 'the name filter (glob) keeps only checker/...', JSON.stringify(v));
  const shown = await page.$eval('#shown', (e) => e.textContent);
  check(shown === '1 of 3 cases shown', 'the count of shown cases', shown);
  await page.fill('#name-filter', '');
  v = await visible();
  check(v.length === 3, 'an empty name filter shows every case', JSON.stringify(v));

  check(errors.length === 0, 'no script errors', errors.join('; '));
  check(remote.length === 0, 'no request leaves file://', remote.join(' '));
  await page.close();
}

{
  const { page, errors } = await openPage(cmpDir);
  const sizes = await page.$$eval('img', (is) => is.map((i) => i.naturalWidth));
  check(sizes.length === 2 && sizes.every((w) => w === W), 'compare --html: the images load',
        JSON.stringify(sizes));
  const status = await page.$eval('.case', (c) => c.dataset.status);
  check(status === 'fail', 'compare --html: the case failed its check', status);
  const ab = '.case img.ab';
  await page.click(ab, { position: { x: 10, y: 10 } });
  const src = await page.$eval(ab, (i) => i.getAttribute('src'));
  check(src === 'img/0/golden.png', 'compare --html: a click flips to B', src);
  await hoverPixel(page, '.case img.heatmap', 1, 7);
  try {
    await page.waitForFunction(() => document.querySelector('.zoom .pixel').textContent
                                       .includes('B golden  30 210 90 255'), null,
                               { timeout: 5000 });
  } catch (e) { /* reported below */ }
  const text = await page.$eval('.zoom .pixel', (e) => e.textContent);
  check(text.includes('A actual  30 210 100 255') && text.includes('B golden  30 210 90 255'),
        'compare --html: the zoom over the heatmap reads both images', JSON.stringify(text));
  check(errors.length === 0, 'compare --html: no script errors', errors.join('; '));
  await page.close();
}

await browser.close();
console.log(failures === 0 ? 'review page: every check passed'
                           : `review page: ${failures} check(s) failed`);
process.exit(failures === 0 ? 0 : 1);
