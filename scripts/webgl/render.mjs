#!/usr/bin/env node
// The browser reference renderer: draws a shader (.glsl with #iChannel directives) or a
// shadertoy.com JSON export through WebGL2 in headless Chromium (ANGLE on SwiftShader), exactly as
// shadertoy.com's page does, and writes PNGs. Uses the system's Chromium (/usr/bin/chromium, or
// $TOYRUN_CHROMIUM); nothing is downloaded and the page loads nothing from the network.
//
//   node render.mjs SHADER -o OUT.png [--size WxH] [--frame N | --time S] [--frames A:B]
//        [--fps F] [--mouse x,y[,z,w]] [--date YYYY-MM-DD[THH:MM:SS[.fff]]]
//        [--channel0..3 PATH[,type=2d|cube,filter=..,wrap=..,vflip=..]] [--translated FILE] [--json]
//   node render.mjs --manifest tests/webgl/probes.json [--out-dir DIR] [--filter TEXT]...
//        [--check-against DIR] [--list]
//
// Exit codes: 0 ok, 1 a reference check failed (--check-against), 2 usage, 3 input, 4 compile
// error in the browser, 5 browser or GL failure, 77 Chromium or node_modules missing.
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { InputError, loadScene, parseChannelFlag, planFrames } from './lib/scene.mjs';
import { compareImages, readPng, writePng } from './lib/png.mjs';
import { readManifest } from './lib/manifest.mjs';

const here = path.dirname(fileURLToPath(import.meta.url));
export const CHROMIUM = process.env.TOYRUN_CHROMIUM || '/usr/bin/chromium';
// $TOYRUN_CHROMIUM_ARGS (space-separated) replaces the GL flags, e.g. WebGL2 through ANGLE's GL
// backend onto Mesa's llvmpipe (toyrun's rasterizer): "--use-gl=angle --use-angle=gl-egl"
// (docs/fidelity.md says what works headless).
const GL_ARGS = process.env.TOYRUN_CHROMIUM_ARGS?.split(/\s+/).filter(Boolean)
  ?? ['--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--use-gl=angle'];
export const CHROMIUM_ARGS = [
  ...GL_ARGS, '--ignore-gpu-blocklist', '--no-sandbox', '--disable-extensions', '--no-first-run',
];

class UsageError extends Error {}

function parseArgs(argv) {
  const o = { channels: [], filters: [] };
  const need = (i) => {
    if (i + 1 >= argv.length) throw new UsageError(`${argv[i]} needs a value`);
    return argv[i + 1];
  };
  for (let i = 0; i < argv.length; i++) {
    const a = argv[i];
    const ch = /^--channel([0-3])$/.exec(a);
    if (a === '-o' || a === '--output') o.output = need(i++);
    else if (a === '--size') o.size = need(i++);
    else if (a === '--frame') o.frame = Number(need(i++));
    else if (a === '--time') o.time = Number(need(i++));
    else if (a === '--frames') o.frames = need(i++);
    else if (a === '--fps') o.fps = Number(need(i++));
    else if (a === '--mouse') o.mouse = need(i++);
    else if (a === '--date') o.date = need(i++);
    else if (ch) o.channels[Number(ch[1])] = need(i++);
    else if (a === '--translated') o.translated = need(i++);
    else if (a === '--json') o.json = true;
    else if (a === '--manifest') o.manifest = need(i++);
    else if (a === '--out-dir') o.outDir = need(i++);
    else if (a === '--filter') o.filters.push(need(i++));
    else if (a === '--check-against') o.checkAgainst = need(i++);
    else if (a === '--list') o.list = true;
    else if (a === '-h' || a === '--help') o.help = true;
    else if (a.startsWith('-')) throw new UsageError(`unknown option ${a}`);
    else if (!o.shader) o.shader = a;
    else throw new UsageError(`unexpected argument ${a}`);
  }
  return o;
}

function parseSize(text = '800x450') {
  const m = /^(\d+)x(\d+)$/.exec(text);
  if (!m || Number(m[1]) < 1 || Number(m[2]) < 1) throw new UsageError(`--size ${text}: expected WxH`);
  return [Number(m[1]), Number(m[2])];
}

export function prerequisites() {
  const missing = [];
  if (!fs.existsSync(CHROMIUM)) missing.push(`Chromium (${CHROMIUM}; apt-get install chromium, or set TOYRUN_CHROMIUM)`);
  if (!fs.existsSync(path.join(here, 'node_modules', 'playwright-core'))) {
    missing.push(`node_modules (cd ${path.relative(process.cwd(), here) || '.'} && npm ci)`);
  }
  return missing;
}

export async function openBrowser() {
  const { chromium } = await import('playwright-core');
  const browser = await chromium.launch({ executablePath: CHROMIUM, headless: true, args: CHROMIUM_ARGS });
  const page = await browser.newPage();
  await page.route('**/*', (route) => route.abort());  // nothing leaves the machine
  await page.setContent('<!doctype html><meta charset="utf-8"><title>toyrun reference</title>');
  for (const f of ['media.js', 'renderer.js']) {
    await page.addScriptTag({ content: fs.readFileSync(path.join(here, 'page', f), 'utf8') });
  }
  return { browser, page, version: browser.version() };
}

// Renders one request; returns {device, frames: [{frame, rgba: Uint8Array}], translated}.
export async function renderOnce(page, file, opts) {
  const [width, height] = parseSize(opts.size);
  const overrides = (opts.channels ?? []).map((c, i) => (c ? parseChannelFlag(c, opts.channelBase ?? process.cwd(), i) : null));
  const scene = loadScene(file, overrides);
  const frames = planFrames(scene, opts);
  const payload = { width, height, common: scene.common, passes: scene.passes, images: scene.images,
                    wrapLoads: scene.wrapLoads ?? [] };
  const result = await page.evaluate(([s, r]) => window.toyrunReference.render(s, r),
                                     [payload, { frames, translated: !!opts.translated }]);
  if (!result.ok) {
    const e = new Error(`${file}: ${result.error}${result.details.log ? '\n' + result.details.log : ''}`);
    e.exitCode = result.details.log ? 4 : 5;
    throw e;
  }
  return {
    device: result.device,
    translated: result.translated,
    media: result.media,
    frames: result.frames.map((f) => ({ frame: f.frame, rgba: new Uint8Array(Buffer.from(f.rgba, 'base64')) })),
    width, height,
  };
}

function framePath(pattern, frame) {
  return pattern.replace(/%(0?)(\d*)d/, (_, z, w) => String(frame).padStart(Number(w) || 0, z ? '0' : ' '));
}

async function single(o) {
  if (!o.shader || !o.output) throw new UsageError('give a shader and -o OUT.png (or --manifest)');
  const { browser, page, version } = await openBrowser();
  try {
    const r = await renderOnce(page, o.shader, o);
    const seq = r.frames.length > 1;
    if (seq && !/%0?\d*d/.test(o.output)) throw new UsageError(`-o ${o.output}: a sequence needs a pattern such as f%04d.png`);
    const written = [];
    for (const f of r.frames) {
      const out = seq || /%0?\d*d/.test(o.output) ? framePath(o.output, f.frame) : o.output;
      writePng(out, r.width, r.height, f.rgba);
      written.push(out);
    }
    if (o.translated) {
      fs.writeFileSync(o.translated, Object.entries(r.translated).map(([k, v]) => `// ---- ${k}\n${v}\n`).join('\n'));
    }
    if (o.json) console.log(JSON.stringify({ ok: true, chromium: version, device: r.device, media: r.media, written }, null, 2));
  } finally {
    await browser.close();
  }
}

async function manifestMode(o) {
  const m = readManifest(o.manifest);
  const cases = m.cases.filter((c) => !o.filters.length || o.filters.some((f) => c.name.includes(f)));
  if (o.list) {
    for (const c of cases) console.log(c.name);
    return 0;
  }
  if (!cases.length) throw new UsageError('no case matches the filter');
  const outDir = o.outDir ?? m.refsDir;
  const { browser, page, version } = await openBrowser();
  let failures = 0, device = null;
  try {
    for (const c of cases) {
      const t0 = Date.now();
      const r = await renderOnce(page, c.probePath, {
        size: c.size, frame: c.frame, time: c.time, fps: c.fps, mouse: c.mouse, date: c.date,
        channels: c.channelSpecs, channelBase: m.dir,
      });
      device = r.device;
      const f = r.frames[r.frames.length - 1];
      const out = path.join(outDir, c.name + '.png');
      writePng(out, r.width, r.height, f.rgba);
      let line = `${c.name.padEnd(36)} ${String(Date.now() - t0).padStart(5)} ms`;
      if (o.checkAgainst) {
        const ref = path.join(o.checkAgainst, c.name + '.png');
        if (!fs.existsSync(ref)) {
          line += `  FAIL no reference ${ref}`;
          failures++;
        } else {
          const cmp = compareImages({ width: r.width, height: r.height, data: f.rgba }, readPng(ref));
          const ok = cmp.ok && cmp.fractionOver <= 0.001;
          if (!ok) failures++;
          line += cmp.ok ? `  max_abs ${(cmp.maxAbs * 255).toFixed(0)}/255, over 1/255: ${(cmp.fractionOver * 100).toFixed(3)}%  ${ok ? 'ok' : 'FAIL'}`
            : `  FAIL ${cmp.error}`;
        }
      }
      console.log(line);
    }
    if (!o.checkAgainst && !o.outDir) {
      // Regenerating the committed references: record what made them.
      const pkg = JSON.parse(fs.readFileSync(path.join(here, 'node_modules', 'playwright-core', 'package.json'), 'utf8'));
      fs.writeFileSync(path.join(outDir, 'RENDERER.json'), JSON.stringify({
        chromium: version, ...device, playwright_core: pkg.version, args: CHROMIUM_ARGS,
      }, null, 2) + '\n');
    }
  } finally {
    await browser.close();
  }
  if (o.checkAgainst) console.log(failures ? `${failures} of ${cases.length} differ from the references` : `all ${cases.length} match the references`);
  return failures ? 1 : 0;
}

async function main() {
  let o;
  try {
    o = parseArgs(process.argv.slice(2));
  } catch (e) {
    console.error(`render.mjs: ${e.message}`);
    return 2;
  }
  if (o.help) {
    console.log(fs.readFileSync(fileURLToPath(import.meta.url), 'utf8').split('\n').slice(1, 14).map((l) => l.replace(/^\/\/ ?/, '')).join('\n'));
    return 0;
  }
  const missing = o.list ? [] : prerequisites();
  if (missing.length) {
    console.error(`render.mjs: missing ${missing.join('; ')}`);
    return 77;
  }
  try {
    if (o.manifest) return await manifestMode(o);
    await single(o);
    return 0;
  } catch (e) {
    console.error(`render.mjs: ${e.message}`);
    if (e instanceof UsageError) return 2;
    if (e instanceof InputError || e.code === 'ENOENT') return 3;
    return e.exitCode ?? 5;
  }
}

if (process.argv[1] && path.resolve(process.argv[1]) === fileURLToPath(import.meta.url)) {
  process.exitCode = await main();
}
