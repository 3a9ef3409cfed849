// toyrun review page: status and name filters, the A/B flip and the zoom with pixel values.
// Works from file:// (no server): the images are plain files beside the page; the zoom reads
// pixels from img/N/pixels.js (the same PNGs as data: URLs), since a canvas that drew a
// file:// image is tainted and cannot be read.
'use strict';

(function () {
  const cases = Array.from(document.querySelectorAll('.case'));
  const statusBoxes = Array.from(document.querySelectorAll('input[name=status]'));
  const nameInput = document.getElementById('name-filter');
  const shown = document.getElementById('shown');

  // Name filter: a glob when it holds * ? or [, else a substring (as `toyrun test --filter`).
  function nameMatcher(text) {
    if (text === '') return () => true;
    if (!/[*?[]/.test(text)) return (name) => name.includes(text);
    let re = '';
    for (let i = 0; i < text.length; ++i) {
      const c = text[i];
      if (c === '*') re += '.*';
      else if (c === '?') re += '.';
      else if (c === '[') {
        const end = text.indexOf(']', i + 1);
        if (end < 0) { re += '\\['; continue; }
        let set = text.slice(i + 1, end).replace(/\\/g, '\\\\');
        if (set.startsWith('!')) set = '^' + set.slice(1);
        re += '[' + set + ']';
        i = end;
      } else re += c.replace(/[.+^${}()|\\\]]/g, '\\$&');
    }
    const rx = new RegExp('^' + re + '$');
    return (name) => rx.test(name);
  }

  function applyFilters() {
    const wanted = new Set(statusBoxes.filter((b) => b.checked).map((b) => b.value));
    const match = nameMatcher(nameInput.value.trim());
    let n = 0;
    for (const c of cases) {
      const visible = wanted.has(c.dataset.status) && match(c.dataset.name);
      c.hidden = !visible;
      if (visible) ++n;
    }
    shown.textContent = n + ' of ' + cases.length + ' cases shown';
  }
  for (const b of statusBoxes) b.addEventListener('change', applyFilters);
  nameInput.addEventListener('input', applyFilters);
  applyFilters();

  // A/B flip: a click swaps the image between the actual render (A) and the golden (B).
  for (const img of document.querySelectorAll('img.ab')) {
    img.addEventListener('click', () => {
      const toB = !img.classList.contains('showing-b');
      img.classList.toggle('showing-b', toB);
      img.src = toB ? img.dataset.b : img.dataset.a;
      const cap = img.closest('figure').querySelector('.ab-label');
      if (cap) cap.textContent = toB ? 'B: golden' : 'A: actual';
    });
  }

  // Pixels of each case, decoded from img/N/pixels.js on the first move over its images.
  const pixels = new Map();    // index -> {actual, golden, diff}: ImageData
  const requested = new Set();
  window.toyrunReviewPixels = function (index, urls) {
    const out = {};
    const names = Object.keys(urls);
    let left = names.length;
    for (const name of names) {
      const im = new Image();
      im.onload = () => {
        const cv = document.createElement('canvas');
        cv.width = im.naturalWidth;
        cv.height = im.naturalHeight;
        const ctx = cv.getContext('2d');
        ctx.drawImage(im, 0, 0);
        out[name] = ctx.getImageData(0, 0, cv.width, cv.height);
        if (--left === 0) {
          pixels.set(String(index), out);
          const c = document.querySelector('.case[data-index="' + index + '"]');
          if (c && c.lastPointer) showZoom(c, c.lastPointer.img, c.lastPointer.x, c.lastPointer.y);
        }
      };
      im.onerror = () => { --left; };
      im.src = urls[name];
    }
  };
  function requestPixels(c) {
    const index = c.dataset.index;
    if (requested.has(index) || !c.dataset.pixels) return;
    requested.add(index);
    const s = document.createElement('script');
    s.src = c.dataset.pixels;
    document.body.appendChild(s);
  }

  function rgba(data, x, y) {
    if (!data || x >= data.width || y >= data.height) return '-';
    const i = (y * data.width + x) * 4;
    const d = data.data;
    return d[i] + ' ' + d[i + 1] + ' ' + d[i + 2] + ' ' + d[i + 3];
  }

  const kZoomPixels = 13;  // pixels across the zoom window; the centre one is under the cursor
  function showZoom(c, img, x, y) {
    const canvas = c.querySelector('.zoom canvas');
    const label = c.querySelector('.zoom .pixel');
    if (!canvas || !label) return;
    const p = pixels.get(c.dataset.index);
    if (!p) {
      label.textContent = '(' + x + ', ' + y + ') loading pixels...';
      return;
    }
    const which = img.classList.contains('heatmap') ? 'diff'
                : img.classList.contains('showing-b') ? 'golden' : 'actual';
    const src = p[which] || p.actual;
    const ctx = canvas.getContext('2d');
    const cell = canvas.width / kZoomPixels;
    const half = Math.floor(kZoomPixels / 2);
    ctx.imageSmoothingEnabled = false;
    ctx.fillStyle = '#eee';
    ctx.fillRect(0, 0, canvas.width, canvas.height);
    if (src) {
      for (let j = 0; j < kZoomPixels; ++j) {
        for (let i = 0; i < kZoomPixels; ++i) {
          const sx = x - half + i, sy = y - half + j;
          if (sx < 0 || sy < 0 || sx >= src.width || sy >= src.height) continue;
          const k = (sy * src.width + sx) * 4;
          const d = src.data;
          ctx.fillStyle = 'rgba(' + d[k] + ',' + d[k + 1] + ',' + d[k + 2] + ',' + d[k + 3] / 255 + ')';
          ctx.fillRect(i * cell, j * cell, cell, cell);
        }
      }
    }
    ctx.strokeStyle = '#f0f';
    ctx.lineWidth = 2;
    ctx.strokeRect(half * cell, half * cell, cell, cell);
    let text = 'pixel (' + x + ', ' + y + ') from the top left, zoom of ' + which + '\n' +
               'A actual  ' + rgba(p.actual, x, y) + '\n' +
               'B golden  ' + rgba(p.golden, x, y);
    if (p.diff) text += '\nheatmap   ' + rgba(p.diff, x, y);
    label.textContent = text;
  }

  for (const c of cases) {
    for (const img of c.querySelectorAll('.images img')) {
      img.addEventListener('mouseenter', () => requestPixels(c));
      img.addEventListener('mousemove', (e) => {
        // The content box: the border is not part of the picture.
        const r = img.getBoundingClientRect();
        const w = img.clientWidth, h = img.clientHeight;
        if (!img.naturalWidth || w === 0 || h === 0) return;
        const px = e.clientX - r.left - img.clientLeft, py = e.clientY - r.top - img.clientTop;
        const x = Math.min(img.naturalWidth - 1, Math.max(0, Math.floor(px * img.naturalWidth / w)));
        const y = Math.min(img.naturalHeight - 1, Math.max(0, Math.floor(py * img.naturalHeight / h)));
        c.lastPointer = { img, x, y };
        requestPixels(c);
        showZoom(c, img, x, y);
      });
    }
  }
})();
