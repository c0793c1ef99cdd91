// The live lessons: instantiates the tutor's core (WebAssembly, base64 in tutor-wasm.js, built
// by `cargo xtask web`) and draws every live figure of the page with it. The pictures and the
// traces are the Rust code of `tutor render` and `tutor trace`; this file only moves numbers
// and bytes between the page and the module.
(function () {
  'use strict';

  const SHADERS = ['normal', 'phong', 'texture', 'bump', 'displacement'];
  // The models, as web/src/app.rs lists them: the sphere is `tutor render`'s scene, the cube is
  // `tutor render --model assets/cube.obj`.
  const MODELS = ['sphere', 'cube'];
  // The assignment's first light, kh, kn and specular exponent (games101::Params::default()).
  const DEFAULTS = { light: [20, 20, 20], kh: 0.2, kn: 0.1, exponent: 150 };
  const PAGE = decodeURIComponent(location.pathname.split('/').pop() || 'index.html');
  const FORMULAS = window.TUTOR_FORMULAS || {};

  let core = null;

  function decode(b64) {
    const s = atob(b64);
    const bytes = new Uint8Array(s.length);
    for (let i = 0; i < s.length; i++) bytes[i] = s.charCodeAt(i);
    return bytes;
  }

  const ready = (async () => {
    if (!window.TUTOR_WASM) throw new Error('tutor-wasm.js did not load: rebuild with `cargo xtask web --out DIR`');
    const { instance } = await WebAssembly.instantiate(decode(window.TUTOR_WASM), {});
    const e = instance.exports;
    const app = e.tutor_new();
    if (!app) throw new Error("the core could not load the tutor's scene");
    core = { e, app };
    return window.tutor;
  })();

  function copyOut(ptr, len) {
    return new Uint8Array(core.e.memory.buffer, ptr, len).slice();
  }

  function text() {
    return new TextDecoder().decode(copyOut(core.e.tutor_text(core.app), core.e.tutor_text_len(core.app)));
  }

  function check(ok) {
    if (!ok) throw new Error(text());
  }

  // The numbers of one frame, checked: what `tutor render` takes as flags.
  function frameOf(o) {
    const shader = SHADERS.indexOf(o.shader || 'phong');
    if (shader < 0) throw new Error(`no shader '${o.shader}'; shaders are ${SHADERS.join(', ')}`);
    const interp = o.interp || 'correct';
    if (interp !== 'correct' && interp !== 'naive') throw new Error(`interp is "correct" or "naive", not '${interp}'`);
    // The defaults of `tutor render`: 700×700, angle 140, perspective-correct.
    const width = o.width || 700;
    const height = o.height || width;
    const angle = o.angle === undefined ? 140 : Number(o.angle);
    for (const [name, v] of [['width', width], ['height', height]]) {
      if (!Number.isInteger(v) || v < 1 || v > 0xffffffff) throw new Error(`${name} is a whole number of pixels from 1, not ${v}`);
    }
    if (!Number.isFinite(angle)) throw new Error(`angle is a number of degrees, not ${o.angle}`);
    const model = MODELS.indexOf(o.model || 'sphere');
    if (model < 0) throw new Error(`no model '${o.model}'; models are ${MODELS.join(', ')}`);
    core.e.tutor_set_model(core.app, model);
    const light = o.light || DEFAULTS.light;
    core.e.tutor_set_params(core.app, light[0], light[1], light[2],
      o.kh ?? DEFAULTS.kh, o.kn ?? DEFAULTS.kn, o.exponent ?? DEFAULTS.exponent);
    return { shader, interp: interp === 'naive' ? 0 : 1, angle, width, height };
  }

  function renderNow(o) {
    const f = frameOf(o);
    const t0 = performance.now();
    check(core.e.tutor_render(core.app, f.shader, f.interp, f.angle, f.width, f.height));
    const ms = performance.now() - t0;
    const rgba = copyOut(core.e.tutor_rgba(core.app), core.e.tutor_rgba_len(core.app));
    return { width: f.width, height: f.height, rgba, ms };
  }

  function traceNow(o, x, y) {
    const f = frameOf(o);
    check(core.e.tutor_trace(core.app, f.shader, f.interp, f.angle, f.width, f.height, x, y));
    return JSON.parse(text());
  }

  function errorMapNow(o) {
    const f = frameOf(o);
    const t0 = performance.now();
    check(core.e.tutor_error_map(core.app, f.shader, f.angle, f.width, f.height));
    const ms = performance.now() - t0;
    const rgba = copyOut(core.e.tutor_rgba(core.app), core.e.tutor_rgba_len(core.app));
    return { width: f.width, height: f.height, rgba, ms, numbers: JSON.parse(text()) };
  }

  // The API for tests and scripts: render({shader, angle, interp, width, height}) resolves to
  // {width, height, rgba, ms}, rgba row 0 at the top, as `tutor render` draws the frame (and,
  // optionally, model 'cube', light [x, y, z], kh, kn, exponent).
  window.tutor = {
    ready,
    shaders: SHADERS,
    render: (o = {}) => ready.then(() => renderNow(o)),
    trace: (o, x, y) => ready.then(() => traceNow(o, x, y)),
    errorMap: (o = {}) => ready.then(() => errorMapNow(o)),
  };

  // ---- the page's figures ----

  function el(tag, attrs = {}, ...children) {
    const node = document.createElement(tag);
    for (const [k, v] of Object.entries(attrs)) {
      if (k === 'class') node.className = v;
      else if (k.startsWith('on')) node.addEventListener(k.slice(2), v);
      else node.setAttribute(k, v);
    }
    for (const c of children) node.append(c);
    return node;
  }

  function tagLink(tag) {
    const f = FORMULAS[tag];
    const page = f && f.page !== PAGE ? f.page : '';
    const a = el('a', { href: `${page}#eq${tag}`, class: 'taglink' }, `(${tag})`);
    if (f) a.title = f.text;
    return a;
  }

  function fmt(v) {
    if (typeof v === 'number') return Number.isInteger(v) ? String(v) : v.toFixed(4);
    if (typeof v === 'boolean') return v ? 'yes' : 'no';
    // A matrix or a list of vectors: one row a line, under its name.
    if (Array.isArray(v) && Array.isArray(v[0])) return '\n' + v.map((x) => `[${fmt(x)}]`).join('\n');
    if (Array.isArray(v)) return v.map(fmt).join(', ');
    return String(v);
  }

  // One pixel's story beside the picture: every stage, its formula linked to the page's.
  function showTrace(aside, t) {
    aside.replaceChildren();
    const [r, g, b] = t.colour;
    const rgb = el('output', { class: 'trace-rgb', 'data-x': t.pixel[0], 'data-y': t.pixel[1], 'data-rgb': `${r},${g},${b}` }, `rgb ${r} ${g} ${b}`);
    aside.append(el('h3', {}, `Pixel (${t.pixel[0]}, ${t.pixel[1]}) `, el('span', { class: 'swatch', style: `background: rgb(${r},${g},${b})` }), rgb));
    aside.append(el('div', { class: 'status' }, `${t.shader}, ${t.interpolation}` + (t.covered ? `, triangle ${t.triangle}` : ', not covered')));
    for (const s of t.stages) {
      const head = el('div', {}, el('b', {}, s.stage));
      if (s.tag) head.append(' ', tagLink(s.tag));
      if (s.function) head.append(el('span', { class: 'status' }, `  ${s.function}()`));
      const step = el('div', { class: 'step' }, head);
      for (const [k, v] of Object.entries(s.values)) {
        const kv = el('div', { class: 'kv' }, el('span', { class: 'k' }, `${k} = `), fmt(v));
        if (k === 'covered' || k === 'passes') kv.classList.add(v ? 'hit' : 'miss');
        step.append(kv);
      }
      aside.append(step);
    }
  }

  function slider(name, min, max, step, value, oninput) {
    const out = el('output', {}, String(value));
    const input = el('input', { type: 'range', min, max, step, value, 'aria-label': name });
    input.addEventListener('input', () => { out.textContent = input.value; oninput(Number(input.value)); });
    return el('label', {}, name, input, out);
  }

  function toggle(options, current, onchange, label) {
    const box = el('span', { class: 'toggle', role: 'group', 'aria-label': label });
    const buttons = options.map(([value, text]) => {
      const b = el('button', { type: 'button', 'data-value': value, 'aria-pressed': String(value === current) }, text);
      b.addEventListener('click', () => {
        for (const o of buttons) o.setAttribute('aria-pressed', String(o === b));
        onchange(value);
      });
      return b;
    });
    box.append(...buttons);
    return box;
  }

  function put(canvas, frame) {
    canvas.width = frame.width;
    canvas.height = frame.height;
    canvas.getContext('2d').putImageData(new ImageData(new Uint8ClampedArray(frame.rgba.buffer), frame.width, frame.height), 0, 0);
  }

  // The image pixel under a pointer event on `canvas` (which CSS may scale).
  function pixelAt(canvas, ev) {
    const r = canvas.getBoundingClientRect();
    const x = Math.floor(((ev.clientX - r.left) / r.width) * canvas.width);
    const y = Math.floor(((ev.clientY - r.top) / r.height) * canvas.height);
    return [Math.min(Math.max(x, 0), canvas.width - 1), Math.min(Math.max(y, 0), canvas.height - 1)];
  }

  class Live {
    constructor(figure) {
      this.figure = figure;
      this.kind = figure.dataset.figure;
      this.state = {
        shader: figure.dataset.shader || 'phong', interp: figure.dataset.interp || 'correct', angle: 140,
        model: figure.dataset.model || 'sphere',
        light: DEFAULTS.light.slice(), kh: DEFAULTS.kh, kn: DEFAULTS.kn, exponent: DEFAULTS.exponent,
        width: { error: 384, scan: 128 }[this.kind] || 512,
      };
      this.state.height = this.state.width;
      this.drag = 'model';
      this.dragging = false;
      this.pending = false;
      // The centre pixel's story is shown from the start; a click shows another's.
      this.traced = [this.state.width >> 1, this.state.height >> 1];
      this.build();
      this.scan = this.kind === 'scan' ? new Scan(this) : null;
      this.redraw();
    }

    build() {
      const body = this.figure.querySelector('.live-body');
      body.replaceChildren();
      this.canvas = el('canvas', { class: `frame ${this.kind}`, tabindex: '0', 'aria-label': 'the live frame: drag to rotate, arrow keys too, click a pixel to trace it' });
      this.status = el('div', { class: 'status frame-status' });
      // Where the drag put the first light: x and y of its view-space position over ±30, the
      // picture's width and height (z stays 20).
      this.marker = el('div', { class: 'light-marker', title: 'the first light', hidden: '' });
      const pictures = el('div', { class: 'pictures' }, el('div', { class: 'picture' }, this.canvas, this.marker, this.status));
      if (this.kind === 'error') {
        this.errorCanvas = el('canvas', { class: 'error', 'aria-label': 'naive versus perspective-correct error map' });
        this.errorNumbers = el('div', { class: 'error-numbers' });
        pictures.append(el('div', { class: 'picture' }, this.errorCanvas,
          el('div', { class: 'label' }, 'error map: the largest channel difference, naive vs perspective-correct (black: none, yellow: 32/255 or more)'), this.errorNumbers));
      }
      this.aside = el('aside', { class: 'trace', 'aria-live': 'polite' }, el('p', { class: 'status' }, 'Click a pixel to follow it through every stage.'));
      const s = this.state;
      const select = el('select', { 'aria-label': 'shader' }, ...SHADERS.map((n) => el('option', { value: n }, n)));
      select.value = s.shader;
      select.addEventListener('change', () => this.set({ shader: select.value }));
      const model = el('select', { 'aria-label': 'model' }, ...MODELS.map((n) => el('option', { value: n }, n)));
      model.value = s.model;
      model.addEventListener('change', () => this.set({ model: model.value }));
      const controls = el('div', { class: 'controls' },
        el('label', {}, 'model', model),
        el('label', {}, 'shader', select),
        toggle([['naive', 'naive (3.1)'], ['correct', 'perspective-correct (3.2)']], s.interp, (v) => this.set({ interp: v }), 'interpolation'),
        el('label', {}, 'drag', toggle([['model', 'model'], ['light', 'light']], 'model', (v) => { this.drag = v; this.placeMarker(); }, 'what dragging moves')),
        slider('kh', 0, 1, 0.01, s.kh, (v) => this.set({ kh: v })),
        slider('kn', 0, 0.5, 0.005, s.kn, (v) => this.set({ kn: v })),
        slider('exponent p', 1, 400, 1, s.exponent, (v) => this.set({ exponent: v })));
      body.append(pictures, this.aside, controls);
      this.listen();
    }

    listen() {
      const c = this.canvas;
      let down = null;
      c.addEventListener('pointerdown', (ev) => {
        down = { x: ev.clientX, y: ev.clientY, angle: this.state.angle, moved: 0 };
        c.setPointerCapture(ev.pointerId);
        c.focus();
      });
      c.addEventListener('pointermove', (ev) => {
        if (!down) return;
        const dx = ev.clientX - down.x;
        down.moved = Math.max(down.moved, Math.abs(dx), Math.abs(ev.clientY - down.y));
        if (down.moved < 3) return;
        this.dragging = true;
        if (this.drag === 'model') {
          this.set({ angle: (down.angle + dx * 0.5) % 360 });
        } else {
          const r = c.getBoundingClientRect();
          const u = (ev.clientX - r.left) / r.width * 2 - 1;
          const v = 1 - (ev.clientY - r.top) / r.height * 2;
          this.set({ light: [u * 30, v * 30, 20] });
        }
      });
      c.addEventListener('pointerup', (ev) => {
        if (down && down.moved < 3) this.click(pixelAt(c, ev));
        down = null;
        // The trace beside the picture follows once the drag ends (not at every frame of it).
        if (this.dragging) {
          this.dragging = false;
          this.redraw();
        }
      });
      // A and D as in the course's framework (angle += 10 and −= 10), and the arrow keys.
      c.addEventListener('keydown', (ev) => {
        const step = { a: 10, ArrowLeft: 10, d: -10, ArrowRight: -10 }[ev.key];
        if (step === undefined) return;
        ev.preventDefault();
        this.set({ angle: (this.state.angle + step) % 360 });
      });
    }

    set(change) {
      Object.assign(this.state, change);
      this.placeMarker();
      this.redraw();
    }

    placeMarker() {
      this.marker.hidden = this.drag !== 'light';
      const [x, y] = this.state.light;
      this.marker.style.left = `${((x / 30 + 1) / 2) * this.canvas.clientWidth}px`;
      this.marker.style.top = `${((1 - y / 30) / 2) * this.canvas.clientHeight}px`;
    }

    redraw() {
      if (this.pending) return;
      this.pending = true;
      requestAnimationFrame(() => {
        this.pending = false;
        ready.then(() => this.draw()).catch((e) => this.fail(e));
      });
    }

    draw() {
      const frame = renderNow(this.state);
      put(this.canvas, frame);
      const s = this.state;
      this.status.textContent = `${frame.ms.toFixed(1)} ms · ${s.width}×${s.height} · ${s.model}, ${s.shader}, ${s.interp} · angle ${s.angle.toFixed(0)}° · light (${s.light.map((v) => v.toFixed(0)).join(', ')})`;
      if (this.errorCanvas) {
        const map = errorMapNow(this.state);
        put(this.errorCanvas, map);
        const n = map.numbers;
        this.errorNumbers.textContent = `${((1 - n.within) * 100).toFixed(2)}% of pixels differ by more than 1/255; the largest difference is ${n.max}/255, at (${n.max_at[0]}, ${n.max_at[1]})`;
      }
      if (this.dragging) return;
      if (this.traced) this.showPixel(this.traced);
      if (this.scan) this.scan.frameChanged(frame);
    }

    click(pixel) {
      this.traced = pixel;
      this.showPixel(pixel);
      if (this.scan) this.scan.pick(pixel);
    }

    showPixel([x, y]) {
      showTrace(this.aside, traceNow(this.state, x, y));
    }

    fail(e) {
      this.figure.querySelector('.live-body').replaceChildren(el('p', { class: 'miss' }, `The live figure failed: ${e.message}`));
      throw e;
    }
  }

  // Lesson 2: the scan of one triangle's bounding box (2.5), pixel by pixel in the draw's order
  // (screen rows from the bottom, columns from the left), each centre tested with the edge
  // functions (2.1) and the top-left rule (2.3), read from the trace of that pixel.
  class Scan {
    constructor(live) {
      this.live = live;
      this.canvas = el('canvas', { class: 'scan', width: 384, height: 384, 'aria-label': "the scan of one triangle's bounding box" });
      this.info = el('div', { class: 'status' });
      const step = el('button', { type: 'button', class: 'step', onclick: () => this.step() }, 'step');
      this.playButton = el('button', { type: 'button', class: 'step', onclick: () => this.play() }, 'play');
      const reset = el('button', { type: 'button', class: 'step', onclick: () => this.reset() }, 'reset');
      live.figure.querySelector('.pictures').append(el('div', { class: 'picture' }, this.canvas,
        el('div', {}, step, ' ', this.playButton, ' ', reset), this.info));
      this.seed = [Math.floor(live.state.width / 2), Math.floor(live.state.height / 2)];
      this.timer = null;
    }

    frameChanged(frame) {
      this.frame = frame;
      this.pick(this.seed);
    }

    // The triangle that covers image pixel `seed`, its screen points and bounding box.
    pick(seed) {
      this.seed = seed;
      const t = traceNow(this.live.state, seed[0], seed[1]);
      this.triangle = t.triangle;
      const mine = (name) => t.stages.find((s) => s.stage === name && s.values.triangle === t.triangle);
      if (t.triangle === null || t.triangle === undefined) {
        this.box = null;
        this.info.textContent = 'No triangle covers this pixel: click one on the sphere.';
        this.paint();
        return;
      }
      this.points = mine('screen vertices').values.p_screen;
      const box = mine('bounding box').values;
      this.box = { x0: box.columns[0], x1: box.columns[1], y0: box['screen rows'][0], y1: box['screen rows'][1] };
      this.reset();
    }

    reset() {
      if (this.timer) this.play();
      this.visited = [];
      this.next = this.box ? [this.box.x0, this.box.y0] : null;
      if (this.box) this.info.textContent = `Triangle ${this.triangle}: its bounding box is columns ${this.box.x0}–${this.box.x1}, screen rows ${this.box.y0}–${this.box.y1} (${(this.box.x1 - this.box.x0 + 1) * (this.box.y1 - this.box.y0 + 1)} pixels). Press step.`;
      this.paint();
    }

    step() {
      if (!this.next) return false;
      const [i, j] = this.next;
      const H = this.live.state.height;
      const t = traceNow(this.live.state, i, H - 1 - j);
      const of = (name) => t.stages.find((s) => s.stage === name && s.values.triangle === this.triangle);
      const inside = of('inside');
      const edges = of('edge functions');
      const depth = of('depth test');
      const covered = inside ? inside.values.covered : false;
      this.visited.push({ i, j, covered });
      const e = edges ? edges.values['E12 E20 E01'].map((v) => fmt(v)).join(', ') : '?';
      this.info.textContent = `Screen pixel (${i}, ${j}), image pixel (${i}, ${H - 1 - j}): E12 E20 E01 = ${e} → ${covered ? 'inside' : 'outside: ' + (inside && inside.values['missed because'])}` +
        (depth ? `; depth test ${depth.values.passes ? 'passes' : 'fails'}` : '');
      showTrace(this.live.aside, t);
      this.next = i < this.box.x1 ? [i + 1, j] : j < this.box.y1 ? [this.box.x0, j + 1] : null;
      this.paint();
      return true;
    }

    play() {
      if (this.timer) {
        clearInterval(this.timer);
        this.timer = null;
        this.playButton.textContent = 'play';
        return;
      }
      this.playButton.textContent = 'pause';
      this.timer = setInterval(() => { if (!this.step()) this.play(); }, 90);
    }

    // The box with a margin, magnified: the frame's pixels, the scanned ones marked, the
    // triangle's edges and the pixel centres.
    paint() {
      const ctx = this.canvas.getContext('2d');
      ctx.fillStyle = '#111';
      ctx.fillRect(0, 0, this.canvas.width, this.canvas.height);
      if (!this.box || !this.frame) return;
      const b = this.box;
      const n = Math.max(b.x1 - b.x0, b.y1 - b.y0) + 5;
      const scale = this.canvas.width / n;
      const left = b.x0 - 2, top = b.y1 + 3;
      const H = this.frame.height, W = this.frame.width;
      const sx = (x) => (x - left) * scale, sy = (y) => (top - y) * scale;
      for (let j = top - n; j < top; j++) {
        for (let i = left; i < left + n; i++) {
          if (i < 0 || j < 0 || i >= W || j >= H) continue;
          const k = ((H - 1 - j) * W + i) * 4;
          const c = this.frame.rgba;
          ctx.fillStyle = `rgb(${c[k] * 0.45},${c[k + 1] * 0.45},${c[k + 2] * 0.45})`;
          ctx.fillRect(sx(i), sy(j + 1), scale, scale);
        }
      }
      ctx.strokeStyle = '#888';
      ctx.setLineDash([4, 4]);
      ctx.strokeRect(sx(b.x0), sy(b.y1 + 1), (b.x1 - b.x0 + 1) * scale, (b.y1 - b.y0 + 1) * scale);
      ctx.setLineDash([]);
      for (const v of this.visited) {
        ctx.fillStyle = v.covered ? 'rgba(60, 200, 90, 0.75)' : 'rgba(220, 60, 60, 0.55)';
        ctx.fillRect(sx(v.i) + 1, sy(v.j + 1) + 1, scale - 2, scale - 2);
      }
      if (this.next) {
        ctx.strokeStyle = '#ffd84a';
        ctx.lineWidth = 2;
        ctx.strokeRect(sx(this.next[0]), sy(this.next[1] + 1), scale, scale);
      }
      ctx.fillStyle = '#ddd';
      for (let j = b.y0; j <= b.y1; j++) {
        for (let i = b.x0; i <= b.x1; i++) ctx.fillRect(sx(i + 0.5) - 1.5, sy(j + 0.5) - 1.5, 3, 3);
      }
      ctx.strokeStyle = '#7ab8ff';
      ctx.lineWidth = 2;
      ctx.beginPath();
      this.points.forEach((p, k) => (k ? ctx.lineTo(sx(p[0]), sy(p[1])) : ctx.moveTo(sx(p[0]), sy(p[1]))));
      ctx.closePath();
      ctx.stroke();
    }
  }

  function start() {
    for (const figure of document.querySelectorAll('figure.live')) {
      try {
        figure.live = new Live(figure);
      } catch (e) {
        figure.querySelector('.live-body').textContent = `The live figure failed: ${e.message}`;
        throw e;
      }
    }
  }

  if (document.readyState === 'loading') document.addEventListener('DOMContentLoaded', start);
  else start();
})();
