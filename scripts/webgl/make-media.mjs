#!/usr/bin/env node
// Writes the video and audio files the media probes read (tests/webgl/probes/media/a/). They are
// committed; run this only to change them (then regenerate the references: regen-refs.sh).
//
//   node scripts/webgl/make-media.mjs --toyrun build/bin/toyrun
//
// * testcard.webm: the test pattern tests/webgl/probes/media/src/testcard.glsl written by toyrun
//   itself (`toyrun render --fps 10 --frames 0:29 -o testcard.webm`: VP9, tagged BT.601);
// * the same frames in other encodings, made with the ffmpeg program when it is installed
//   (apt-get install ffmpeg), for how browsers read a stream's colour tags:
//   testcard_bt709.webm (VP9 converted and tagged BT.709), testcard_untagged.webm (VP9 with
//   BT.601 values and no tags: what toyrun wrote before it tagged its videos),
//   testcard_vp8.webm (VP8, untagged) and testcard_h264.mp4 (H.264, untagged);
// * tones.wav: 1.5 s, mono, 16-bit, 44100 Hz: 440 Hz at 0.3, 2500 Hz at 0.1 and an exponential
//   sweep from 200 Hz to 8 kHz at 0.15 (computed here, so no tool is needed).
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
const root = path.join(here, '..', '..');
const out = path.join(root, 'tests', 'webgl', 'probes', 'media', 'a');
const card = path.join(root, 'tests', 'webgl', 'probes', 'media', 'src', 'testcard.glsl');

function wav(file, seconds, fn) {
  const rate = 44100, n = Math.round(seconds * rate);
  const b = Buffer.alloc(44 + 2 * n);
  b.write('RIFF', 0, 'latin1'); b.writeUInt32LE(36 + 2 * n, 4); b.write('WAVE', 8, 'latin1');
  b.write('fmt ', 12, 'latin1'); b.writeUInt32LE(16, 16); b.writeUInt16LE(1, 20); b.writeUInt16LE(1, 22);
  b.writeUInt32LE(rate, 24); b.writeUInt32LE(2 * rate, 28); b.writeUInt16LE(2, 32); b.writeUInt16LE(16, 34);
  b.write('data', 36, 'latin1'); b.writeUInt32LE(2 * n, 40);
  for (let i = 0; i < n; i++) {
    const v = Math.max(-1, Math.min(1, fn(i / rate, seconds)));
    b.writeInt16LE(Math.round(v * 32767), 44 + 2 * i);
  }
  fs.writeFileSync(file, b);
}

function tones(t, T) {
  const f0 = 200, f1 = 8000, k = Math.log(f1 / f0) / T;
  const sweep = Math.sin(2 * Math.PI * f0 * (Math.exp(k * t) - 1) / k);
  return 0.3 * Math.sin(2 * Math.PI * 440 * t) + 0.1 * Math.sin(2 * Math.PI * 2500 * t) + 0.15 * sweep;
}

function main() {
  const i = process.argv.indexOf('--toyrun');
  const toyrun = i > 0 ? process.argv[i + 1] : null;
  wav(path.join(out, 'tones.wav'), 1.5, tones);
  console.log('tones.wav written');
  if (!toyrun) {
    console.log('no --toyrun given: the videos are left as they are');
    return;
  }
  const render = ['render', card, '--size', '64x36', '--fps', '10', '--frames', '0:29'];
  execFileSync(toyrun, [...render, '-o', path.join(out, 'testcard.webm')], { stdio: 'inherit' });
  console.log('testcard.webm written');
  try {
    execFileSync('ffmpeg', ['-version'], { stdio: 'ignore' });
  } catch {
    console.log('no ffmpeg: the other encodings are left as they are');
    return;
  }
  const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'toyrun-media-'));
  execFileSync(toyrun, [...render, '-o', path.join(tmp, 'f%04d.png')], { stdio: 'inherit' });
  const input = ['-hide_banner', '-loglevel', 'error', '-y', '-framerate', '10', '-i', path.join(tmp, 'f%04d.png')];
  const yuv = (m) => ['-vf', `scale=out_color_matrix=${m}:out_range=tv,format=yuv420p`];
  const variants = {
    'testcard_bt709.webm': [...yuv('bt709'), '-c:v', 'libvpx-vp9', '-crf', '10', '-b:v', '0',
      '-colorspace', 'bt709', '-color_primaries', 'bt709', '-color_trc', 'bt709', '-color_range', 'tv'],
    'testcard_untagged.webm': [...yuv('bt601'), '-c:v', 'libvpx-vp9', '-crf', '10', '-b:v', '0'],
    'testcard_vp8.webm': [...yuv('bt601'), '-c:v', 'libvpx', '-crf', '10', '-b:v', '1M'],
    'testcard_h264.mp4': [...yuv('bt601'), '-c:v', 'libx264', '-crf', '10'],
  };
  for (const [name, args] of Object.entries(variants)) {
    execFileSync('ffmpeg', [...input, ...args, path.join(out, name)], { stdio: 'inherit' });
    console.log(`${name} written`);
  }
  fs.rmSync(tmp, { recursive: true, force: true });
}

main();
