// The in-page media inputs of the reference renderer, through the browser's own machinery as the
// site's effect.js uses it (render.mjs injects this before renderer.js):
//  * video: a muted <video> per input, its file as a blob: URL; before each frame it is seeked
//    to the channel's time (the shader's time modulo the video's duration: what the site's
//    <video loop> has reached), and after `seeked` uploaded with texImage2D(RGBA8) with
//    UNPACK_FLIP_Y_WEBGL = the input's vflip, its filter and wrap, mipmaps regenerated;
//  * music / mic: the file decoded by decodeAudioData into an OfflineAudioContext at 44100 Hz
//    and played from time 0 (music looping) through an AnalyserNode left at its defaults (as the
//    site's createAnalyser()); the rendering is suspended at each frame's time k / fps, k = 0..N,
//    and getByteFrequencyData + getByteTimeDomainData are called once there (as the site calls
//    them once per animation frame, so the smoothing runs once per frame); the first 512 bytes of
//    each go to rows 0 and 1 of an R8 512x2 texture, LINEAR, CLAMP_TO_EDGE, not flipped.
'use strict';
(function () {
  const SAMPLE_RATE = 44100;
  const AUDIO_WIDTH = 512;

  function decodeBase64(b64) {
    const bin = atob(b64);
    const out = new Uint8Array(bin.length);
    for (let i = 0; i < bin.length; i++) out[i] = bin.charCodeAt(i);
    return out;
  }

  function fail(message) {
    const e = new Error(message);
    e.details = {};
    return e;
  }

  async function openVideo(media) {
    const video = document.createElement('video');
    video.muted = true;
    video.loop = true;
    video.preload = 'auto';
    video.playsInline = true;
    document.body.appendChild(video);
    video.src = URL.createObjectURL(new Blob([decodeBase64(media.bytes)], { type: media.mime }));
    await new Promise((resolve, reject) => {
      video.addEventListener('loadeddata', resolve, { once: true });
      video.addEventListener('error', () => reject(fail(
        'the browser cannot play ' + media.files[0] + ': ' + (video.error ? video.error.message : '?'))),
      { once: true });
    });
    return video;
  }

  // Seeks and waits until the frame at `t` is the one presented: `seeked` alone can come before
  // the new frame replaces the old one in the element (texImage2D then uploads the old one), so
  // it also waits for requestVideoFrameCallback (with a time limit: a seek that lands on the
  // frame already shown presents nothing new).
  async function seek(video, t) {
    const presented = new Promise((resolve) => {
      if (!video.requestVideoFrameCallback) return resolve(null);
      video.requestVideoFrameCallback((now, meta) => resolve(meta));
      setTimeout(() => resolve(null), 1000);
    });
    await new Promise((resolve) => {
      video.addEventListener('seeked', resolve, { once: true });
      video.currentTime = t;
    });
    return presented;
  }

  // The per-frame analyser bytes of one audio input: {bytes: Map(frame -> Uint8Array(1024)),
  // duration, suspended: [{frame, requested, at}]} for frames 0..last.
  async function analyseAudio(media, loop, times, wanted) {
    const last = times.length - 1;
    const length = Math.ceil((times[last] + 0.1) * SAMPLE_RATE);
    const ctx = new OfflineAudioContext(1, length, SAMPLE_RATE);
    const encoded = decodeBase64(media.bytes);
    const buffer = await ctx.decodeAudioData(encoded.buffer);
    const source = ctx.createBufferSource();
    source.buffer = buffer;
    source.loop = loop;
    const analyser = ctx.createAnalyser();
    source.connect(analyser);
    analyser.connect(ctx.destination);
    source.start(0);
    const freq = new Uint8Array(analyser.frequencyBinCount);
    const wave = new Uint8Array(analyser.frequencyBinCount);
    const bytes = new Map();
    const suspended = [];
    times.forEach((t, k) => {
      ctx.suspend(t).then(() => {
        analyser.getByteFrequencyData(freq);
        analyser.getByteTimeDomainData(wave);
        if (wanted.has(k)) {
          const b = new Uint8Array(2 * AUDIO_WIDTH);
          b.set(freq.subarray(0, AUDIO_WIDTH), 0);
          b.set(wave.subarray(0, AUDIO_WIDTH), AUDIO_WIDTH);
          bytes.set(k, b);
          suspended.push({ frame: k, requested: t, at: ctx.currentTime });
        }
        ctx.resume();
      });
    });
    await ctx.startRendering();
    return { bytes, duration: buffer.duration, suspended };
  }

  // Opens every video and analyses every audio input of the scene. Returns the media object the
  // renderer asks for textures, uploads and channel times.
  async function prepare(gl, scene, frames, applyFilterWrap) {
    const entries = new Map();  // "pass|channel" -> entry
    const f32 = Math.fround;
    const fps = frames.length ? frames[0].uniforms.frameRate : 60;
    const lastFrame = Math.max(0, ...frames.map((f) => f.uniforms.frame));
    const times = [];
    for (let k = 0; k <= lastFrame; k++) times.push(k / fps);
    for (const f of frames) times[f.uniforms.frame] = f.uniforms.time;  // toyrun: the frame's own iTime
    const wanted = new Set(frames.map((f) => f.uniforms.frame));
    for (let p = 0; p < scene.passes.length; p++) {
      for (let c = 0; c < 4; c++) {
        const ch = scene.passes[p].channels[c];
        if (!ch || !['video', 'music', 'mic'].includes(ch.type)) continue;
        const media = scene.images[ch.image];
        const tex = gl.createTexture();
        gl.bindTexture(gl.TEXTURE_2D, tex);
        const entry = { ch, tex, target: gl.TEXTURE_2D, lastTime: null };
        if (ch.type === 'video') {
          entry.video = await openVideo(media);
          entry.duration = entry.video.duration;
          entry.resolution = [entry.video.videoWidth, entry.video.videoHeight, 1];
        } else {
          gl.texImage2D(gl.TEXTURE_2D, 0, gl.R8, AUDIO_WIDTH, 2, 0, gl.RED, gl.UNSIGNED_BYTE,
                        new Uint8Array(2 * AUDIO_WIDTH));
          applyFilterWrap(gl.TEXTURE_2D, { filter: 'linear', wrap: 'clamp' }, true);
          entry.audio = await analyseAudio(media, ch.type === 'music', times, wanted);
          entry.duration = entry.audio.duration;
          entry.resolution = [AUDIO_WIDTH, 2, 1];
        }
        entries.set(p + '|' + c, entry);
      }
    }
    return {
      entry: (p, c) => entries.get(p + '|' + c) || null,
      // iChannelTime: the looped playback time; the microphone is live (0).
      channelTime(entry, time) {
        if (entry.ch.type === 'mic') return 0;
        return entry.duration > 0 ? f32(time % entry.duration) : f32(time);
      },
      async update(frame) {
        const u = frame.uniforms;
        for (const entry of entries.values()) {
          gl.bindTexture(gl.TEXTURE_2D, entry.tex);
          if (entry.audio) {
            const b = entry.audio.bytes.get(u.frame);
            if (b) gl.texSubImage2D(gl.TEXTURE_2D, 0, 0, 0, AUDIO_WIDTH, 2, gl.RED, gl.UNSIGNED_BYTE, b);
            continue;
          }
          const t = entry.duration > 0 ? u.time % entry.duration : u.time;
          if (entry.lastTime === t) continue;
          const meta = await seek(entry.video, t);
          entry.presented = meta ? meta.mediaTime : null;
          gl.bindTexture(gl.TEXTURE_2D, entry.tex);
          gl.pixelStorei(gl.UNPACK_FLIP_Y_WEBGL, !!entry.ch.vflip);
          gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA8, gl.RGBA, gl.UNSIGNED_BYTE, entry.video);
          gl.pixelStorei(gl.UNPACK_FLIP_Y_WEBGL, false);
          applyFilterWrap(gl.TEXTURE_2D, entry.ch, true);
          if (entry.ch.filter === 'mipmap') gl.generateMipmap(gl.TEXTURE_2D);
          entry.lastTime = t;
        }
      },
      log() {
        const out = [];
        for (const [key, e] of entries) {
          out.push({ channel: key, type: e.ch.type, duration: e.duration, resolution: e.resolution,
                     presented: e.presented,
                     suspended: e.audio ? e.audio.suspended : undefined });
        }
        return out;
      },
    };
  }

  window.toyrunMedia = { prepare };
})();
