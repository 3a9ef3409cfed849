// Loads what toyrun loads: a .glsl with `#iChannelN` directives (VS Code Shader Toy convention:
// textures, cube maps, other shader files as buffers, "self") and `#include`, or a shadertoy.com
// JSON export (Common, Buffers A-D, Cube A, Image; media beside the JSON). The result is a plain
// object the page renderer (page/renderer.js) draws. The rules mirror toyrun's loaders
// (runner/glsl/src/source.cpp, scene.cpp, scene_json.cpp, channel.cpp) so that both sides draw
// the same scene from the same file.
import fs from 'node:fs';
import path from 'node:path';
import { readPng } from './png.mjs';

export class InputError extends Error {}

const FACE_NAMES = [
  ['px', 'nx', 'py', 'ny', 'pz', 'nz'],
  ['posx', 'negx', 'posy', 'negy', 'posz', 'negz'],
  ['right', 'left', 'top', 'bottom', 'front', 'back'],
  ['0', '1', '2', '3', '4', '5'],
  ['e', 'w', 'u', 'd', 'n', 's'],
  ['', '_1', '_2', '_3', '_4', '_5'],
];

// The site's defaults: textures mipmap/repeat/vflip, cube maps mipmap/clamp/no flip, buffers
// nearest/clamp (never flipped).
function withDefaults(ch) {
  if (ch.type === 'music' || ch.type === 'mic') {
    // The audio texture is LINEAR / CLAMP_TO_EDGE, never flipped, whatever the input says.
    return { ...ch, filter: 'linear', wrap: 'clamp', vflip: false };
  }
  if (ch.type === 'video') {
    // toyrun's choice for a video input without a sampler (docs/inputs.md).
    return { ...ch, filter: ch.filter ?? 'linear', wrap: ch.wrap ?? 'clamp', vflip: ch.vflip ?? true };
  }
  if (ch.type === 'volume') {
    return { ...ch, filter: ch.filter ?? 'mipmap', wrap: ch.wrap ?? 'repeat', vflip: false };
  }
  if (ch.type === 'buffer' || ch.type === 'cubepass' || ch.type === 'keyboard') {
    return { ...ch, filter: ch.filter ?? 'nearest', wrap: ch.wrap ?? 'clamp', vflip: false };
  }
  if (ch.type === 'cube') {
    return { ...ch, filter: ch.filter ?? 'mipmap', wrap: ch.wrap ?? 'clamp', vflip: ch.vflip ?? false };
  }
  return { ...ch, filter: ch.filter ?? 'mipmap', wrap: ch.wrap ?? 'repeat', vflip: ch.vflip ?? true };
}

function isFile(p) {
  try {
    return fs.statSync(p).isFile();
  } catch {
    return false;
  }
}

function isDir(p) {
  try {
    return fs.statSync(p).isDirectory();
  } catch {
    return false;
  }
}

export function resolveCubeFaces(source) {
  const pos = source.indexOf('{}');
  if (pos >= 0) {
    for (const names of FACE_NAMES) {
      const faces = names.map((n) => source.slice(0, pos) + n + source.slice(pos + 2));
      if (faces.every(isFile)) return faces;
    }
    throw new InputError(`cube map '${source}': no complete set of six faces`);
  }
  if (isDir(source)) {
    for (const names of FACE_NAMES) {
      if (names[0] === '') continue;
      for (const ext of ['.png']) {
        const faces = names.map((n) => path.join(source, n + ext));
        if (faces.every(isFile)) return faces;
      }
    }
  }
  throw new InputError(`cube map '${source}': give a path with {} for the face name, or a folder of six PNG faces`);
}

// A .bin volume as the site's effect.js reads it: "BIN\0", uint32 width, height, depth, then a
// uint8 channel count, a uint8 layout, a uint16 format (0: bytes), the voxels from byte 20.
function readVolume(file) {
  if (!isFile(file)) throw new InputError(`cannot read volume '${file}'`);
  const b = fs.readFileSync(file);
  if (b.length < 20 || b.toString('latin1', 0, 4) !== 'BIN\0') throw new InputError(`volume '${file}': not a .bin volume`);
  const width = b.readUInt32LE(4), height = b.readUInt32LE(8), depth = b.readUInt32LE(12);
  const channels = b.readUInt8(16), format = b.readUInt16LE(18);
  if ((channels !== 1 && channels !== 4) || format !== 0) throw new InputError(`volume '${file}': only 8-bit 1- or 4-channel volumes`);
  const n = width * height * depth * channels;
  if (!(n > 0) || b.length < 20 + n) throw new InputError(`volume '${file}': truncated or empty`);
  return { width, height, depth, channels, files: [file], faces: [b.subarray(20, 20 + n).toString('base64')] };
}

// toyrun's media extensions (runner/glsl channel.cpp): a video or an audio file by its name.
const VIDEO_EXTS = ['.webm', '.ogv', '.mp4', '.mov', '.mkv', '.m4v'];
const AUDIO_EXTS = ['.mp3', '.ogg', '.oga', '.wav', '.flac', '.m4a', '.opus', '.aac'];
const MIME = { '.webm': 'video/webm', '.ogv': 'video/ogg', '.mp4': 'video/mp4', '.mov': 'video/quicktime',
  '.mkv': 'video/x-matroska', '.m4v': 'video/mp4' };
function mediaTypeOf(file) {
  const ext = path.extname(file).toLowerCase();
  return VIDEO_EXTS.includes(ext) ? 'video' : AUDIO_EXTS.includes(ext) ? 'music' : null;
}

// A video or audio file, handed to the page as its bytes (the page makes a blob: URL for a
// <video>, or decodes the audio with decodeAudioData).
function readMedia(file) {
  if (!isFile(file)) throw new InputError(`cannot read media file '${file}'`);
  const mime = MIME[path.extname(file).toLowerCase()] ?? 'application/octet-stream';
  return { files: [file], mime, bytes: fs.readFileSync(file).toString('base64') };
}

// Decoded images, shared by every channel that names them: {width, height, faces: [base64]}.
class ImageStore {
  constructor() {
    this.images = {};
  }

  add(type, source) {
    const key = type + ':' + source;
    if (!this.images[key] && type === 'volume') this.images[key] = readVolume(source);
    if (!this.images[key] && ['video', 'music', 'mic'].includes(type)) this.images[key] = readMedia(source);
    if (!this.images[key]) {
      const files = type === 'cube' ? resolveCubeFaces(source) : [source];
      const decoded = files.map((f) => {
        if (!isFile(f)) throw new InputError(`cannot read image '${f}'`);
        return readPng(f);
      });
      const { width, height } = decoded[0];
      if (type === 'cube' && decoded.some((d) => d.width !== width || d.height !== width)) {
        throw new InputError(`cube map '${source}': faces must be square and all the same size`);
      }
      this.images[key] = {
        width, height, files,
        faces: decoded.map((d) => Buffer.from(d.data.buffer, d.data.byteOffset, d.data.length).toString('base64')),
      };
    }
    return key;
  }
}

function lower(s) {
  return String(s).toLowerCase();
}

// `#iChannelN "value"` and `#iChannelN::Option "value"` lines and `#include "file"`, as toyrun's
// source loader reads them; the directive lines become empty lines.
function loadSourceText(text, file, pending, stack = []) {
  if (text.startsWith('\uFEFF')) text = text.slice(1);
  if (stack.includes(path.resolve(file))) throw new InputError(`${file}: #include cycle`);
  stack = [...stack, path.resolve(file)];
  let code = '';
  let inBlock = false;
  const lines = text.split(/\r?\n/);
  if (lines.length && lines[lines.length - 1] === '') lines.pop();
  lines.forEach((line, i) => {
    const t = line.trimStart();
    if (!inBlock && t.startsWith('#iChannel')) {
      const m = /^#iChannel([0-3])(?:::([A-Za-z_][A-Za-z0-9_]*))?\s+(?:"([^"]*)"|(\S+))\s*(\/\/.*)?$/.exec(t);
      if (!m) throw new InputError(`${file}:${i + 1}: bad channel directive`);
      applyDirective(pending[Number(m[1])], m[2], m[3] ?? m[4], file, i + 1);
      code += '\n';
      return;
    }
    const inc = !inBlock && /^#\s*include\s+"([^"]+)"\s*(\/\/.*)?$/.exec(t);
    if (inc) {
      const p = path.join(path.dirname(file), inc[1]);
      code += loadSourceText(fs.readFileSync(p, 'utf8'), p, pending, stack);
      return;
    }
    // Block comments, so that a directive inside one is left alone.
    for (let k = 0; k < line.length; k++) {
      if (inBlock) {
        if (line.startsWith('*/', k)) { inBlock = false; k++; }
      } else if (line.startsWith('//', k)) {
        break;
      } else if (line.startsWith('/*', k)) {
        inBlock = true; k++;
      }
    }
    code += line + '\n';
  });
  return code;
}

function applyDirective(p, option, value, file, lineNo) {
  const v = lower(value);
  if (!option) {
    if (v === 'keyboard') {
      p.source = 'keyboard'; p.implied = 'keyboard';
    } else if (v === 'self') {
      p.source = 'self'; p.implied = 'buffer';
    } else if (v.startsWith('builtin://')) {
      throw new InputError(`${file}:${lineNo}: ${value}: toyrun's built-in channels are not available in the reference renderer; use image files`);
    } else {
      let p0 = value;
      if (v.startsWith('file://')) p0 = p0.slice(7);
      p.source = path.normalize(path.join(path.dirname(file), p0));
      const ext = lower(path.extname(p.source));
      p.implied = p.source.includes('{}') || isDir(p.source) ? 'cube'
        : ['.glsl', '.frag', '.fs'].includes(ext) ? 'buffer' : ext === '.bin' ? 'volume'
          : mediaTypeOf(p.source) ?? 'texture';
    }
    p.seen = true;
    return;
  }
  const o = lower(option);
  if (o === 'type') {
    if (v === 'cubemap' || v === 'cube') p.type = 'cube';
    else if (v === 'volume' || v === '3d') p.type = 'volume';
    else if (v === 'texture' || v === '2d' || v === 'texture2d') p.type = 'texture';
    else throw new InputError(`${file}:${lineNo}: unknown type '${value}'`);
  } else if (o === 'minfilter') {
    if (v === 'nearest' || v === 'linear') p.min = v;
    else if (v.includes('mipmap')) p.min = 'mipmap';
    else throw new InputError(`${file}:${lineNo}: unknown filter '${value}'`);
  } else if (o === 'magfilter') {
    if (v === 'nearest' || v === 'linear') p.mag = v;
    else throw new InputError(`${file}:${lineNo}: unknown filter '${value}'`);
  } else if (o === 'wrapmode') {
    if (v === 'repeat') p.wrap = 'repeat';
    else if (v === 'clamp' || v === 'clamptoedge') p.wrap = 'clamp';
    else throw new InputError(`${file}:${lineNo}: unsupported wrap mode '${value}'`);
  } else if (o === 'vflip') {
    p.vflip = v === 'true';
  }
}

// toyrun's rule: a MipMap MinFilter gives mipmap; otherwise MagFilter wins over MinFilter; a
// MagFilter alone: Nearest gives nearest, Linear keeps the default.
function pendingToChannel(p) {
  if (!p.seen) return null;
  let filter;
  if (p.min === 'mipmap') filter = 'mipmap';
  else if (p.min) filter = p.mag ?? p.min;
  else if (p.mag === 'nearest') filter = 'nearest';
  const type = p.type && p.implied !== 'keyboard' ? p.type : p.implied;
  return { type, source: p.source, filter, wrap: p.wrap, vflip: p.vflip };
}

function loadShaderFile(file) {
  const pending = [{}, {}, {}, {}];
  const code = loadSourceText(fs.readFileSync(file, 'utf8'), file, pending);
  return { code: code === '' ? '\n' : code, channels: pending.map(pendingToChannel) };
}

// `PATH[,type=2d|cube,filter=...,wrap=...,vflip=...]`, as toyrun's --channelN.
export function parseChannelFlag(value, baseDir) {
  const parts = value.split(',').map((s) => s.trim());
  const ch = {};
  let explicit;
  for (const part of parts.slice(1)) {
    const eq = part.indexOf('=');
    if (eq < 0) throw new InputError(`channel '${value}': expected key=value, got '${part}'`);
    const k = lower(part.slice(0, eq).trim()), v = lower(part.slice(eq + 1).trim());
    if (k === 'type') {
      explicit = v === 'cube' || v === 'cubemap' ? 'cube' : v === 'keyboard' ? 'keyboard'
        : v === '3d' || v === 'volume' ? 'volume' : v === 'video' ? 'video'
          : v === 'music' ? 'music' : v === 'mic' ? 'mic' : 'texture';
    }
    else if (k === 'filter') ch.filter = v;
    else if (k === 'wrap') ch.wrap = v;
    else if (k === 'vflip') ch.vflip = ['true', '1', 'yes'].includes(v);
    else throw new InputError(`channel '${value}': unknown key '${k}'`);
  }
  let p = parts[0];
  if (lower(p) === 'keyboard') return { ...ch, type: 'keyboard', source: 'keyboard' };
  if (p.startsWith('builtin://')) throw new InputError(`${p}: built-in channels are not available in the reference renderer`);
  if (p.startsWith('file://')) p = p.slice(7);
  const source = path.isAbsolute(p) ? path.normalize(p) : path.normalize(path.join(baseDir, p));
  const type = explicit ?? (source.includes('{}') || isDir(source) ? 'cube'
    : path.extname(source).toLowerCase() === '.bin' ? 'volume' : mediaTypeOf(source) ?? 'texture');
  return { ...ch, type, source };
}

function finishChannels(channels, store) {
  return channels.map((ch) => {
    if (!ch) return null;
    const c = withDefaults(ch);
    if (['texture', 'cube', 'volume', 'video', 'music', 'mic'].includes(c.type)) c.image = store.add(c.type, c.source);
    return c;
  });
}

function loadGlslScene(file, overrides) {
  const store = new ImageStore();
  const image = { kind: 'image', name: 'Image', ...loadShaderFile(file) };
  overrides.forEach((o, i) => { if (o) image.channels[i] = o; });
  // Depth-first from the Image pass: each shader file met becomes a buffer, A, B, C, D in the
  // order first met; "self" is the pass itself.
  const buffers = [];
  const visit = (pass) => {
    pass.channels = pass.channels.map((ch) => {
      if (!ch || ch.type !== 'buffer') return ch;
      if (ch.source === 'self') {
        if (pass.kind === 'image') throw new InputError(`${file}: the Image pass cannot read itself`);
        return { ...ch, buffer: pass.buffer };
      }
      let b = buffers.findIndex((x) => x.file === ch.source);
      if (b < 0) {
        if (buffers.length === 4) throw new InputError(`${file}: more than four buffer passes`);
        b = buffers.length;
        const pb = { kind: 'buffer', buffer: b, name: 'Buffer ' + 'ABCD'[b], file: ch.source, ...loadShaderFile(ch.source) };
        buffers.push(pb);
        visit(pb);
      }
      return { ...ch, buffer: b };
    });
  };
  visit(image);
  const passes = [...buffers, image];
  for (const p of passes) p.channels = finishChannels(p.channels, store);
  return { common: null, passes: passes.map(({ file: _f, ...p }) => p), images: store.images };
}

const BUFFER_IDS = ['4dXGR8', 'XsXGR8', '4sXGR8', 'XdfGR8'];
function bufferIndex(id) {
  if (typeof id === 'number') return id >= 257 && id <= 260 ? id - 257 : -1;
  if (typeof id === 'string') return BUFFER_IDS.indexOf(id);
  return -1;
}

function str(v) {
  if (v === undefined || v === null) return '';
  return typeof v === 'string' ? v : typeof v === 'boolean' ? String(v) : JSON.stringify(v);
}

function loadJsonScene(file, overrides) {
  const dir = path.dirname(file);
  let doc;
  try {
    doc = JSON.parse(fs.readFileSync(file, 'utf8'));
  } catch (e) {
    throw new InputError(`${file}: not valid JSON (${e.message})`);
  }
  const list = Array.isArray(doc) ? doc : doc?.Shader?.renderpass ?? doc?.renderpass;
  if (!Array.isArray(list)) throw new InputError(`${file}: no "Shader": {"renderpass": [...]}`);
  const store = new ImageStore();
  let cubeId = null;
  for (const p of list) {
    if (p.type === 'cubemap' && p.outputs?.length) cubeId = p.outputs[0].id;
  }
  const findMedia = (src) => {
    const rel = src.replace(/^\/+/, '');
    for (const c of [path.join(dir, rel), path.join(dir, path.basename(rel))]) {
      if (isFile(c)) return c;
    }
    throw new InputError(`${file}: input '${src}' not found beside the JSON`);
  };
  let common = null;
  const buffers = [];  // in the export's order: the site draws them so, not A..D
  let cube = null, image = null;
  const loads = [];  // [pass, channel] in the order the site loads inputs (the list order)
  for (const p of list) {
    const type = str(p.type);
    if (type === 'common') { common = str(p.code); continue; }
    if (type === 'sound') continue;
    if (!['image', 'buffer', 'cubemap'].includes(type)) throw new InputError(`${file}: unknown pass type '${type}'`);
    const pass = { kind: type === 'cubemap' ? 'cube' : type, code: str(p.code), channels: [null, null, null, null] };
    if (type === 'buffer') {
      const b = bufferIndex(p.outputs?.[0]?.id);
      if (b < 0) throw new InputError(`${file}: a buffer pass without an output id 257-260`);
      pass.buffer = b;
      pass.name = 'Buffer ' + 'ABCD'[b];
    } else {
      pass.name = type === 'image' ? 'Image' : 'Cube A';
    }
    for (const input of p.inputs ?? []) {
      const c = input.channel;
      if (!(c >= 0 && c <= 3)) throw new InputError(`${file}: an input without channel 0-3`);
      const ctype = str(input.ctype) || str(input.type);
      const src = str(input.src) || str(input.filepath);
      let ch;
      if (ctype === 'buffer') {
        const b = bufferIndex(input.id);
        if (b < 0) throw new InputError(`${file}: a buffer input with an unknown id`);
        ch = { type: 'buffer', buffer: b };
      } else if (ctype === 'keyboard') {
        ch = { type: 'keyboard' };
      } else if (ctype === 'cubemap' && cubeId !== null && input.id === cubeId) {
        ch = { type: 'cubepass' };
      } else if (ctype === 'texture' || ctype === 'cubemap' || ctype === 'volume') {
        let source = findMedia(src);
        if (ctype === 'cubemap') {
          const ext = path.extname(source);
          source = source.slice(0, source.length - ext.length) + '{}' + ext;
        }
        ch = { type: ctype === 'cubemap' ? 'cube' : ctype === 'volume' ? 'volume' : 'texture', source };
      } else {
        continue;  // video, music, webcam...: an empty channel, as in toyrun
      }
      const s = input.sampler ?? {};
      if (['nearest', 'linear', 'mipmap'].includes(str(s.filter))) ch.filter = str(s.filter);
      if (['clamp', 'repeat'].includes(str(s.wrap))) ch.wrap = str(s.wrap);
      if (str(s.vflip) === 'true' || str(s.vflip) === 'false') ch.vflip = str(s.vflip) === 'true';
      pass.channels[c] = ch;
      loads.push([pass, c]);
    }
    if (pass.kind === 'image') image = pass;
    else if (pass.kind === 'cube') cube = pass;
    else buffers.push(pass);
  }
  if (!image) throw new InputError(`${file}: no image pass`);
  overrides.forEach((o, i) => { if (o) image.channels[i] = o; });
  const passes = [...buffers, ...(cube ? [cube] : []), image];
  for (const p of passes) p.channels = finishChannels(p.channels, store);
  // The site sets a buffer's wrap on its textures as each input loads: renderer.js replays this.
  const wrapLoads = loads.map(([pass, c]) => ({ pass: passes.indexOf(pass), channel: c }))
    .filter(({ pass, channel }) => passes[pass].channels[channel]?.type === 'buffer');
  return { common, passes, images: store.images, wrapLoads };
}

// overrides: up to four channel objects from parseChannelFlag (the Image pass's channels).
export function loadScene(file, overrides = []) {
  if (!isFile(file)) throw new InputError(`cannot read ${file}`);
  const scene = path.extname(file).toLowerCase() === '.json'
    ? loadJsonScene(file, overrides) : loadGlslScene(file, overrides);
  scene.stateful = scene.passes.some((p) => p.kind !== 'image');
  return scene;
}

// ---- timing, mouse and date, as toyrun computes them (runner/scene/src/uniforms.cpp) ----
const f32 = Math.fround;

export function parseMouse(text) {
  const v = text.split(',').map((s) => Number(s.trim()));
  if (v.some((x) => !Number.isFinite(x)) || (v.length !== 2 && v.length !== 4)) {
    throw new InputError(`--mouse '${text}': expected x,y or x,y,z,w`);
  }
  return v.length === 2 ? [v[0], v[1], v[0], -v[1]] : v;
}

export function parseDate(text) {
  const m = /^(\d{4})-(\d{2})-(\d{2})(?:[Tt ](\d{2}):(\d{2})(?::(\d{2})(?:\.(\d+))?)?)?$/.exec(text.trim());
  if (!m) throw new InputError(`--date '${text}': expected YYYY-MM-DD[THH:MM:SS[.fff]]`);
  const [, y, mo, d, h = '0', mi = '0', s = '0', frac = ''] = m;
  const seconds = Number(h) * 3600 + Number(mi) * 60 + Number(s) + (frac ? Number('0.' + frac) : 0);
  return [Number(y), Number(mo) - 1, Number(d), seconds];
}

export function timing(frame, time, fps) {
  if (!(fps > 0) || !Number.isFinite(fps)) fps = 60;
  const t = { frameRate: f32(fps), timeDelta: f32(1 / fps) };
  if (time !== undefined && time !== null) {
    t.time = f32(time);
    const f = Math.floor(time * fps + 1e-9);
    t.frame = frame ?? (f > 0 ? f : 0);
  } else {
    t.frame = frame ?? 0;
    t.time = f32(t.frame / fps);
  }
  return t;
}

// The frames to draw for one request and which of them to capture. A scene with buffers is a
// simulation: frame N is what frames 0..N made, so every earlier frame is drawn too (the Image
// pass only where captured).
export function planFrames(scene, opts) {
  const fps = opts.fps ?? 60;
  const mouse = opts.mouse ? parseMouse(opts.mouse) : [0, 0, 0, 0];
  const date = opts.date ? parseDate(opts.date) : null;
  const uniformsFor = (t) => ({
    ...t,
    mouse: mouse.map(f32),
    // toyrun: the default date is 2025-01-01 00:00:00 advanced by iTime; a given date stays.
    date: (date ?? [2025, 0, 1, 0]).map((x, i) => (i === 3 && !date ? f32(f32(x) + t.time) : f32(x))),
  });
  let capture;  // [{frame, time?}]
  if (opts.frames) {
    const [a, b] = String(opts.frames).split(':').map(Number);
    capture = [];
    for (let f = a; f <= (Number.isFinite(b) ? b : a); f++) capture.push({ frame: f });
  } else {
    capture = [{ frame: opts.frame, time: opts.time }];
  }
  const resolved = capture.map((c) => timing(c.frame, c.time, fps));
  const frames = [];
  if (scene.stateful) {
    const last = resolved[resolved.length - 1].frame;
    for (let f = 0; f <= last; f++) {
      const hit = resolved.find((r) => r.frame === f);
      frames.push({ uniforms: uniformsFor(hit ?? timing(f, undefined, fps)), capture: !!hit });
    }
  } else {
    for (const r of resolved) frames.push({ uniforms: uniformsFor(r), capture: true });
  }
  return frames;
}
