// The in-page half of the reference renderer: shadertoy.com's way of running a scene, on WebGL2.
// render.mjs injects this file into a blank page (no network) and calls
// `toyrunReference.render(scene, request)`. Everything here follows shadertoy.com's player:
//  * the fragment source: `#version 300 es`, the precision lines, HW_PERFORMANCE, the uniforms in
//    the site's order, iChannel0..3 (samplerCube for cube maps, sampler2D otherwise), the
//    mainImage / mainCubemap prototype, the output and main() itself, all before the user's code
//    (Common first, followed by a newline); `#line 1` before it keeps line numbers the user's;
//  * Image: alpha forced to 1; buffers A-D: RGBA32F ping-pong, cleared to zero, alpha kept;
//    Cube A: six 1024x1024 RGBA16F faces, rays from the site's per-face corners;
//  * per frame the buffers run in the export's order, then Cube A, then Image; a reader of a
//    buffer that already ran this frame sees this frame, a reader of itself or a later one the
//    previous frame; a buffer no pass writes reads zeros;
//  * a buffer's sampler state lives on its textures: the wrap set as inputs load (the last wins),
//    the filter set by each reader as it binds;
//  * textures: RGBA8, no premultiplication or colour conversion, vflip on upload, filters
//    nearest / linear / mipmap (LINEAR_MIPMAP_LINEAR + generateMipmap), wrap clamp / repeat;
//  * the Image pass is drawn into an RGBA8 framebuffer and read back with readPixels.
'use strict';
(function () {
  const HEADER =
    '#version 300 es\n' +
    '#ifdef GL_ES\n' +
    'precision highp float;\n' +
    'precision highp int;\n' +
    'precision mediump sampler3D;\n' +
    '#endif\n' +
    '#define HW_PERFORMANCE 1\n';
  const UNIFORMS =
    'uniform vec3 iResolution;\n' +
    'uniform float iTime;\n' +
    'uniform float iChannelTime[4];\n' +
    'uniform vec4 iMouse;\n' +
    'uniform vec4 iDate;\n' +
    'uniform float iSampleRate;\n' +
    'uniform vec3 iChannelResolution[4];\n' +
    'uniform int iFrame;\n' +
    'uniform float iTimeDelta;\n' +
    'uniform float iFrameRate;\n';
  const CUBE_SIZE = 1024;

  // The site's Cube A corners per face (+X, -X, +Y, -Y, +Z, -Z): A, B, C, D; the ray through
  // uv is mix(mix(A, B, u), mix(D, C, u), v) from the apex (0, 0, 0).
  const CUBE_CORNERS = [
    [[1, 1, 1], [1, 1, -1], [1, -1, -1], [1, -1, 1]],
    [[-1, 1, -1], [-1, 1, 1], [-1, -1, 1], [-1, -1, -1]],
    [[-1, 1, -1], [1, 1, -1], [1, 1, 1], [-1, 1, 1]],
    [[-1, -1, 1], [1, -1, 1], [1, -1, -1], [-1, -1, -1]],
    [[-1, 1, 1], [1, 1, 1], [1, -1, 1], [-1, -1, 1]],
    [[1, 1, -1], [-1, 1, -1], [-1, -1, -1], [1, -1, -1]],
  ];

  function fragmentSource(pass, common) {
    let s = HEADER + UNIFORMS;
    for (let i = 0; i < 4; i++) {
      const ch = pass.channels[i];
      const cube = ch && (ch.type === 'cube' || ch.type === 'cubepass');
      const volume = ch && ch.type === 'volume';  // the site: 'uniform highp sampler3D'
      s += 'uniform ' + (cube ? 'samplerCube' : volume ? 'highp sampler3D' : 'sampler2D') + ' iChannel' + i + ';\n';
    }
    if (pass.kind === 'cube') {
      s += 'void mainCubemap(out vec4 c, in vec2 f, in vec3 ro, in vec3 rd);\n';
      s += 'uniform vec4 unViewport;\nuniform vec3 unCorners[5];\n';
    } else {
      s += 'void mainImage(out vec4 c, in vec2 f);\n';
    }
    s += 'out vec4 outColor;\n';
    if (pass.kind === 'image') {
      s += 'void main() {\n' +
           '  vec4 color = vec4(0.0, 0.0, 0.0, 1.0);\n' +
           '  mainImage(color, gl_FragCoord.xy);\n' +
           '  color.w = 1.0;\n' +
           '  outColor = color;\n' +
           '}\n';
    } else if (pass.kind === 'buffer') {
      s += 'void main() {\n' +
           '  vec4 color = vec4(0.0, 0.0, 0.0, 1.0);\n' +
           '  mainImage(color, gl_FragCoord.xy);\n' +
           '  outColor = color;\n' +
           '}\n';
    } else {
      s += 'void main() {\n' +
           '  vec4 color = vec4(0.0, 0.0, 0.0, 1.0);\n' +
           '  vec3 ro = unCorners[4];\n' +
           '  vec2 uv = (gl_FragCoord.xy - unViewport.xy) / unViewport.zw;\n' +
           '  vec3 rd = normalize(mix(mix(unCorners[0], unCorners[1], uv.x),\n' +
           '                          mix(unCorners[3], unCorners[2], uv.x), uv.y) - ro);\n' +
           '  mainCubemap(color, gl_FragCoord.xy - unViewport.xy, ro, rd);\n' +
           '  outColor = color;\n' +
           '}\n';
    }
    s += '#line 1\n';
    if (common !== null && common !== undefined) s += common + '\n';
    s += pass.code;
    return s;
  }

  const VERTEX =
    '#version 300 es\n' +
    'layout(location = 0) in vec2 pos;\n' +
    'void main() { gl_Position = vec4(pos.xy, 0.0, 1.0); }\n';

  function decodeBase64(b64) {
    const bin = atob(b64);
    const out = new Uint8Array(bin.length);
    for (let i = 0; i < bin.length; i++) out[i] = bin.charCodeAt(i);
    return out;
  }

  function encodeBase64(bytes) {
    let s = '';
    const chunk = 0x8000;
    for (let i = 0; i < bytes.length; i += chunk) {
      s += String.fromCharCode.apply(null, bytes.subarray(i, i + chunk));
    }
    return btoa(s);
  }

  class RenderError extends Error {
    constructor(message, details) {
      super(message);
      this.details = details || {};
    }
  }

  async function render(scene, request) {
    const canvas = new OffscreenCanvas(scene.width, scene.height);
    const gl = canvas.getContext('webgl2', {
      alpha: true, antialias: false, depth: false, stencil: false,
      premultipliedAlpha: false, preserveDrawingBuffer: true,
    });
    if (!gl) throw new RenderError('WebGL2 is not available in this browser');
    const info = gl.getExtension('WEBGL_debug_renderer_info');
    const device = {
      renderer: info ? gl.getParameter(info.UNMASKED_RENDERER_WEBGL) : gl.getParameter(gl.RENDERER),
      vendor: info ? gl.getParameter(info.UNMASKED_VENDOR_WEBGL) : gl.getParameter(gl.VENDOR),
      version: gl.getParameter(gl.VERSION),
      glsl: gl.getParameter(gl.SHADING_LANGUAGE_VERSION),
    };
    // Buffers, and reads of a buffer that no pass writes (the site still has its textures).
    const usesBuffers = scene.passes.some((p) => p.kind !== 'image' ||
                                           p.channels.some((ch) => ch && ch.type === 'buffer'));
    if (usesBuffers && !gl.getExtension('EXT_color_buffer_float')) {
      throw new RenderError('EXT_color_buffer_float is missing: no RGBA32F buffers');
    }
    gl.getExtension('OES_texture_float_linear');
    gl.disable(gl.DITHER);
    gl.disable(gl.BLEND);
    gl.disable(gl.DEPTH_TEST);
    gl.pixelStorei(gl.PACK_ALIGNMENT, 1);
    gl.pixelStorei(gl.UNPACK_ALIGNMENT, 1);
    gl.pixelStorei(gl.UNPACK_PREMULTIPLY_ALPHA_WEBGL, false);
    gl.pixelStorei(gl.UNPACK_COLORSPACE_CONVERSION_WEBGL, gl.NONE);

    // The site's full-screen triangle.
    const vao = gl.createVertexArray();
    gl.bindVertexArray(vao);
    const vbo = gl.createBuffer();
    gl.bindBuffer(gl.ARRAY_BUFFER, vbo);
    gl.bufferData(gl.ARRAY_BUFFER, new Float32Array([-1, -1, 3, -1, -1, 3]), gl.STATIC_DRAW);
    gl.enableVertexAttribArray(0);
    gl.vertexAttribPointer(0, 2, gl.FLOAT, false, 0, 0);

    const vs = gl.createShader(gl.VERTEX_SHADER);
    gl.shaderSource(vs, VERTEX);
    gl.compileShader(vs);

    const debugShaders = request.translated ? gl.getExtension('WEBGL_debug_shaders') : null;
    const translated = {};
    const programs = scene.passes.map((pass) => {
      const fs = gl.createShader(gl.FRAGMENT_SHADER);
      const source = fragmentSource(pass, scene.common);
      gl.shaderSource(fs, source);
      gl.compileShader(fs);
      if (!gl.getShaderParameter(fs, gl.COMPILE_STATUS)) {
        throw new RenderError(pass.name + ': compile error', {
          pass: pass.name, log: gl.getShaderInfoLog(fs), source,
        });
      }
      if (debugShaders) translated[pass.name] = debugShaders.getTranslatedShaderSource(fs);
      const prog = gl.createProgram();
      gl.attachShader(prog, vs);
      gl.attachShader(prog, fs);
      gl.bindAttribLocation(prog, 0, 'pos');
      gl.linkProgram(prog);
      if (!gl.getProgramParameter(prog, gl.LINK_STATUS)) {
        throw new RenderError(pass.name + ': link error', {
          pass: pass.name, log: gl.getProgramInfoLog(prog), source,
        });
      }
      const loc = {};
      for (const u of ['iResolution', 'iTime', 'iChannelTime', 'iMouse', 'iDate', 'iSampleRate',
                       'iChannelResolution', 'iFrame', 'iTimeDelta', 'iFrameRate', 'unViewport',
                       'unCorners', 'iChannel0', 'iChannel1', 'iChannel2', 'iChannel3']) {
        loc[u] = gl.getUniformLocation(prog, u);
      }
      return { prog, loc };
    });

    // Image textures and cube maps, one GL texture per (image, sampler), as the site uploads one
    // per input. Rows arrive top row first, as in the file; GL's row 0 is the bottom one, so
    // vflip=true uploads them reversed (what UNPACK_FLIP_Y_WEBGL does to an <img>).
    const textureCache = new Map();
    function flipped(bytes, w, h) {
      const out = new Uint8Array(bytes.length);
      const row = w * 4;
      for (let y = 0; y < h; y++) out.set(bytes.subarray(y * row, (y + 1) * row), (h - 1 - y) * row);
      return out;
    }
    function applyFilterWrap(target, ch, canRepeat) {
      const f = ch.filter;
      gl.texParameteri(target, gl.TEXTURE_MAG_FILTER, f === 'nearest' ? gl.NEAREST : gl.LINEAR);
      gl.texParameteri(target, gl.TEXTURE_MIN_FILTER,
                       f === 'nearest' ? gl.NEAREST : f === 'linear' ? gl.LINEAR
                                                                     : gl.LINEAR_MIPMAP_LINEAR);
      const wrap = ch.wrap === 'repeat' && canRepeat ? gl.REPEAT : gl.CLAMP_TO_EDGE;
      gl.texParameteri(target, gl.TEXTURE_WRAP_S, wrap);
      gl.texParameteri(target, gl.TEXTURE_WRAP_T, wrap);
      gl.texParameteri(target, gl.TEXTURE_WRAP_R, wrap);
    }
    // A volume, as the site's piRenderer CreateTexture(TEXTYPE.T3D): texImage3D of the bytes
    // after the header, R8/RED for one channel, RGBA8/RGBA for four; filters as for textures
    // (generateMipmap(TEXTURE_3D) for mipmap), the wrap on S, T and R; no flip.
    function volumeTexture(ch, key) {
      const v = scene.images[ch.image];
      const tex = gl.createTexture();
      gl.bindTexture(gl.TEXTURE_3D, tex);
      const grey = v.channels === 1;
      gl.texImage3D(gl.TEXTURE_3D, 0, grey ? gl.R8 : gl.RGBA8, v.width, v.height, v.depth, 0,
                    grey ? gl.RED : gl.RGBA, gl.UNSIGNED_BYTE, decodeBase64(v.faces[0]));
      applyFilterWrap(gl.TEXTURE_3D, ch, true);
      if (ch.filter === 'mipmap') gl.generateMipmap(gl.TEXTURE_3D);
      const entry = { tex, target: gl.TEXTURE_3D, resolution: [v.width, v.height, v.depth] };
      textureCache.set(key, entry);
      return entry;
    }
    function imageTexture(ch) {
      const key = ch.image + '|' + ch.filter + '|' + ch.wrap + '|' + ch.vflip;
      if (textureCache.has(key)) return textureCache.get(key);
      if (ch.type === 'volume') return volumeTexture(ch, key);
      const img = scene.images[ch.image];
      const tex = gl.createTexture();
      const cube = ch.type === 'cube';
      const target = cube ? gl.TEXTURE_CUBE_MAP : gl.TEXTURE_2D;
      gl.bindTexture(target, tex);
      // The site's cube maps with vflip (piRenderer's CreateTextureFromImage, UNPACK_FLIP_Y_WEBGL
      // = vflip): each face flipped, and +Y gets image[3], -Y image[2].
      const order = cube && ch.vflip ? [0, 1, 3, 2, 4, 5] : [0, 1, 2, 3, 4, 5];
      img.faces.forEach((_, f) => {
        let bytes = decodeBase64(img.faces[cube ? order[f] : f]);
        if (ch.vflip) bytes = flipped(bytes, img.width, img.height);
        gl.texImage2D(cube ? gl.TEXTURE_CUBE_MAP_POSITIVE_X + f : gl.TEXTURE_2D, 0, gl.RGBA8,
                      img.width, img.height, 0, gl.RGBA, gl.UNSIGNED_BYTE, bytes);
      });
      applyFilterWrap(target, ch, true);
      if (ch.filter === 'mipmap') gl.generateMipmap(target);
      const entry = { tex, target, resolution: [img.width, cube ? img.width : img.height, 1] };
      textureCache.set(key, entry);
      return entry;
    }

    // Buffers A-D and Cube A: two textures each, cleared to zero.
    function makeTarget(cube) {
      const t = { cube, textures: [], fbos: [], current: 0, stale: true };
      const w = cube ? CUBE_SIZE : scene.width, h = cube ? CUBE_SIZE : scene.height;
      for (let k = 0; k < 2; k++) {
        const tex = gl.createTexture();
        const target = cube ? gl.TEXTURE_CUBE_MAP : gl.TEXTURE_2D;
        gl.bindTexture(target, tex);
        if (cube) {
          for (let f = 0; f < 6; f++) {
            gl.texImage2D(gl.TEXTURE_CUBE_MAP_POSITIVE_X + f, 0, gl.RGBA16F, w, h, 0, gl.RGBA,
                          gl.HALF_FLOAT, null);
          }
        } else {
          gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA32F, w, h, 0, gl.RGBA, gl.FLOAT, null);
        }
        gl.texParameteri(target, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
        gl.texParameteri(target, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
        const fbos = [];
        for (let f = 0; f < (cube ? 6 : 1); f++) {
          const fbo = gl.createFramebuffer();
          gl.bindFramebuffer(gl.FRAMEBUFFER, fbo);
          gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0,
                                  cube ? gl.TEXTURE_CUBE_MAP_POSITIVE_X + f : gl.TEXTURE_2D, tex, 0);
          const status = gl.checkFramebufferStatus(gl.FRAMEBUFFER);
          if (status !== gl.FRAMEBUFFER_COMPLETE) {
            throw new RenderError('cannot render into ' + (cube ? 'an RGBA16F cube map' :
                                  'an RGBA32F buffer') + ' (status 0x' + status.toString(16) + ')');
          }
          gl.viewport(0, 0, w, h);
          gl.clearColor(0, 0, 0, 0);
          gl.clear(gl.COLOR_BUFFER_BIT);
          fbos.push(fbo);
        }
        t.textures.push(tex);
        t.fbos.push(fbos);
      }
      return t;
    }
    const targets = scene.passes.map((p) => (p.kind === 'image' ? null : makeTarget(p.kind === 'cube')));
    const bufferPass = [-1, -1, -1, -1];
    let cubePass = -1;
    scene.passes.forEach((p, i) => {
      if (p.kind === 'buffer') bufferPass[p.buffer] = i;
      if (p.kind === 'cube') cubePass = i;
    });

    // Which buffers some reader samples with mipmaps (the site regenerates only those).
    const needsMips = targets.map(() => false);
    // A buffer that no pass writes still exists on the site, cleared, and is never drawn.
    const bufferTarget = (b) => {
      if (bufferPass[b] < 0) {
        bufferPass[b] = targets.length;
        targets.push(makeTarget(false));
        needsMips.push(false);
      }
      return bufferPass[b];
    };
    // Buffer reads, the site's way: no sampler objects; the sampler state lives on the buffer's
    // two textures. The wrap is set as each input loads (the last one loaded holds for every
    // reader); the filter is set by each reader when it binds the texture.
    const samplers = scene.passes.map((pass) => pass.channels.map((ch) => {
      if (!ch || (ch.type !== 'buffer' && ch.type !== 'cubepass')) return null;
      const src = ch.type === 'buffer' ? bufferTarget(ch.buffer) : cubePass;
      if (src < 0) throw new RenderError(pass.name + ': reads Cube A, which the scene lacks');
      if (ch.filter === 'mipmap') needsMips[src] = true;
      return { source: src, filter: ch.filter };
    }));
    const setTextureParam = (tg, pname, value) => {
      const target = tg.cube ? gl.TEXTURE_CUBE_MAP : gl.TEXTURE_2D;
      for (const tex of tg.textures) {
        gl.bindTexture(target, tex);
        gl.texParameteri(target, pname, value);
      }
      gl.bindTexture(target, null);
    };
    const loads = scene.wrapLoads.length ? scene.wrapLoads :
      scene.passes.flatMap((pass, p) => pass.channels.map((ch, c) => ({ pass: p, channel: c })));
    for (const { pass, channel } of loads) {
      const s = samplers[pass][channel];
      if (!s) continue;
      const wrap = scene.passes[pass].channels[channel].wrap === 'repeat' ? gl.REPEAT : gl.CLAMP_TO_EDGE;
      for (const pname of [gl.TEXTURE_WRAP_S, gl.TEXTURE_WRAP_T, gl.TEXTURE_WRAP_R]) {
        setTextureParam(targets[s.source], pname, wrap);
      }
    }
    // The keyboard: 256x3, one byte per key code (rows: down, pressed, toggled); nothing held.
    let keyboard = null;
    function keyboardTexture() {
      if (keyboard) return keyboard;
      const tex = gl.createTexture();
      gl.bindTexture(gl.TEXTURE_2D, tex);
      gl.texImage2D(gl.TEXTURE_2D, 0, gl.R8, 256, 3, 0, gl.RED, gl.UNSIGNED_BYTE, new Uint8Array(256 * 3));
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.CLAMP_TO_EDGE);
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE);
      keyboard = { tex, target: gl.TEXTURE_2D, resolution: [256, 3, 1] };
      return keyboard;
    }
    const inputs = scene.passes.map((pass) => pass.channels.map((ch) => {
      if (ch && ch.type === 'keyboard') return keyboardTexture();
      if (!ch || (ch.type !== 'texture' && ch.type !== 'cube' && ch.type !== 'volume')) return null;
      return imageTexture(ch);
    }));

    // Video and audio inputs (page/media.js): a <video> seeked per frame, an OfflineAudioContext
    // with an AnalyserNode suspended at each frame's time.
    const media = await window.toyrunMedia.prepare(gl, scene, request.frames, applyFilterWrap);

    // The Image pass's RGBA8 target.
    const imageTex = gl.createTexture();
    gl.bindTexture(gl.TEXTURE_2D, imageTex);
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA8, scene.width, scene.height, 0, gl.RGBA,
                  gl.UNSIGNED_BYTE, null);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
    const imageFbo = gl.createFramebuffer();
    gl.bindFramebuffer(gl.FRAMEBUFFER, imageFbo);
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, imageTex, 0);

    function bindInputs(p) {
      const res = new Float32Array(12);
      for (let i = 0; i < 4; i++) {
        gl.activeTexture(gl.TEXTURE0 + i);
        const s = samplers[p][i];
        const t = inputs[p][i] || media.entry(p, i);
        gl.bindTexture(gl.TEXTURE_2D, null);
        gl.bindTexture(gl.TEXTURE_CUBE_MAP, null);
        gl.bindTexture(gl.TEXTURE_3D, null);
        if (s) {
          const tg = targets[s.source];
          const target = tg.cube ? gl.TEXTURE_CUBE_MAP : gl.TEXTURE_2D;
          gl.bindTexture(target, tg.textures[tg.current]);
          gl.bindSampler(i, null);
          gl.texParameteri(target, gl.TEXTURE_MAG_FILTER, s.filter === 'nearest' ? gl.NEAREST : gl.LINEAR);
          gl.texParameteri(target, gl.TEXTURE_MIN_FILTER, s.filter === 'nearest' ? gl.NEAREST :
                           s.filter === 'linear' ? gl.LINEAR : gl.LINEAR_MIPMAP_LINEAR);
          const size = tg.cube ? CUBE_SIZE : null;
          res.set([size || scene.width, size || scene.height, 1], i * 3);
        } else if (t) {
          gl.bindSampler(i, null);
          gl.bindTexture(t.target, t.tex);
          res.set(t.resolution, i * 3);
        } else {
          gl.bindSampler(i, null);
        }
      }
      return res;
    }

    function setUniforms(p, frame, w, h) {
      const { loc } = programs[p];
      const res = bindInputs(p);
      const u = frame.uniforms;
      if (loc.iResolution) gl.uniform3f(loc.iResolution, w, h, 1.0);
      if (loc.iTime) gl.uniform1f(loc.iTime, u.time);
      if (loc.iChannelTime) {
        const times = new Float32Array(4);
        for (let i = 0; i < 4; i++) {
          const m = media.entry(p, i);
          if (m) times[i] = media.channelTime(m, u.time);
        }
        gl.uniform1fv(loc.iChannelTime, times);
      }
      if (loc.iMouse) gl.uniform4fv(loc.iMouse, u.mouse);
      if (loc.iDate) gl.uniform4fv(loc.iDate, u.date);
      if (loc.iSampleRate) gl.uniform1f(loc.iSampleRate, 44100.0);
      if (loc.iChannelResolution) gl.uniform3fv(loc.iChannelResolution, res);
      if (loc.iFrame) gl.uniform1i(loc.iFrame, u.frame);
      if (loc.iTimeDelta) gl.uniform1f(loc.iTimeDelta, u.timeDelta);
      if (loc.iFrameRate) gl.uniform1f(loc.iFrameRate, u.frameRate);
      for (let i = 0; i < 4; i++) if (loc['iChannel' + i]) gl.uniform1i(loc['iChannel' + i], i);
    }

    const captured = [];
    for (const frame of request.frames) {
      await media.update(frame);
      scene.passes.forEach((pass, p) => {
        if (pass.kind === 'image' && !frame.capture) return;  // nothing reads the Image pass
        gl.useProgram(programs[p].prog);
        if (pass.kind === 'image') {
          gl.bindFramebuffer(gl.FRAMEBUFFER, imageFbo);
          gl.viewport(0, 0, scene.width, scene.height);
          setUniforms(p, frame, scene.width, scene.height);
          gl.drawArrays(gl.TRIANGLES, 0, 3);
          return;
        }
        const t = targets[p];
        const dst = 1 - t.current;
        if (pass.kind === 'buffer') {
          gl.bindFramebuffer(gl.FRAMEBUFFER, t.fbos[dst][0]);
          gl.viewport(0, 0, scene.width, scene.height);
          setUniforms(p, frame, scene.width, scene.height);
          gl.drawArrays(gl.TRIANGLES, 0, 3);
        } else {
          setUniforms(p, frame, CUBE_SIZE, CUBE_SIZE);
          const { loc } = programs[p];
          for (let f = 0; f < 6; f++) {
            gl.bindFramebuffer(gl.FRAMEBUFFER, t.fbos[dst][f]);
            gl.viewport(0, 0, CUBE_SIZE, CUBE_SIZE);
            const c = CUBE_CORNERS[f];
            if (loc.unCorners) gl.uniform3fv(loc.unCorners, new Float32Array([...c[0], ...c[1], ...c[2], ...c[3], 0, 0, 0]));
            if (loc.unViewport) gl.uniform4f(loc.unViewport, 0, 0, CUBE_SIZE, CUBE_SIZE);
            gl.drawArrays(gl.TRIANGLES, 0, 3);
          }
        }
        if (needsMips[p]) {
          const target = t.cube ? gl.TEXTURE_CUBE_MAP : gl.TEXTURE_2D;
          gl.activeTexture(gl.TEXTURE0);
          gl.bindTexture(target, t.textures[dst]);
          gl.generateMipmap(target);
          gl.bindTexture(target, null);
        }
        t.current = dst;
      });
      if (frame.capture) {
        gl.bindFramebuffer(gl.FRAMEBUFFER, imageFbo);
        const px = new Uint8Array(scene.width * scene.height * 4);
        gl.readPixels(0, 0, scene.width, scene.height, gl.RGBA, gl.UNSIGNED_BYTE, px);
        // GL's first row is the bottom one; PNG wants the top row first.
        captured.push({ frame: frame.uniforms.frame, rgba: encodeBase64(flipped(px, scene.width, scene.height)) });
      }
      const err = gl.getError();
      if (err !== gl.NO_ERROR) throw new RenderError('GL error 0x' + err.toString(16) + ' while drawing');
    }
    const lose = gl.getExtension('WEBGL_lose_context');
    if (lose) lose.loseContext();
    return { device, frames: captured, translated, media: media.log() };
  }

  window.toyrunReference = {
    async render(scene, request) {
      try {
        return { ok: true, ...(await render(scene, request)) };
      } catch (e) {
        return { ok: false, error: String(e.message || e), details: e.details || {} };
      }
    },
    fragmentSource,
  };
})();
