// The live lessons in the real browser (Debian's Chromium, headless, pages from file://):
// every page loads without errors; window.tutor.render agrees with `tutor render` for every
// shader, both interpolations and several angles; dragging the canvas and the naive/correct
// toggle change the picture; clicking a pixel shows the colour `tutor trace --json` gives.
//
// node web/test/browser.mjs --site DIR --tutor target/debug/tutor [--shots DIR]
import { mkdirSync, readdirSync, statSync } from 'node:fs';
import { join } from 'node:path';
import { agreement, launch, nativeRender, nativeTrace, options, pageUrl } from './common.mjs';

const o = options({ site: 'out/web', tutor: 'target/debug/tutor', shots: '' });
const SHADERS = ['normal', 'phong', 'texture', 'bump', 'displacement'];
const ANGLES = [140, 30, -75];
let passed = 0, failed = 0;

function check(ok, what, detail = '') {
  if (ok) passed++;
  else failed++;
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${what}${detail ? ` (${detail})` : ''}`);
}

async function open(browser, name, width = 1200) {
  const page = await browser.newPage({ viewport: { width, height: 900 } });
  const errors = [];
  page.on('pageerror', (e) => errors.push(e.message));
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('requestfailed', (r) => errors.push(`request failed: ${r.url()}`));
  // Nothing but the site's own files: no server, no network.
  page.on('request', (r) => { if (!/^(file|data|blob):/.test(r.url())) errors.push(`network request: ${r.url()}`); });
  await page.goto(pageUrl(o.site, name));
  await page.evaluate(() => window.tutor.ready);
  await page.waitForFunction(() => [...document.querySelectorAll('figure.live .frame-status')].every((s) => s.textContent.includes('ms')));
  return { page, errors };
}

const frames = () => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(() => setTimeout(r, 0))));
async function settled(page) { await page.evaluate(frames); }

async function canvasHash(page) {
  return page.evaluate(() => {
    const c = document.querySelector('figure.live canvas.frame');
    const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    let h = 0;
    for (let i = 0; i < d.length; i++) h = (h * 31 + d[i]) | 0;
    return h;
  });
}

const browser = await launch();
try {
  const pages = readdirSync(o.site).filter((f) => f.endsWith('.html')).sort();
  check(pages.length === 9, 'the site has index.html and eight lesson pages', pages.join(' '));
  const bytes = readdirSync(o.site).reduce((sum, f) => sum + statSync(join(o.site, f)).size, 0);
  check(bytes <= 8e6, 'the site is at most 8 MB', `${(bytes / 1e6).toFixed(2)} MB`);
  for (const name of pages) {
    for (const width of [1200, 800]) {
      const { page, errors } = await open(browser, name, width);
      if (o.shots) {
        mkdirSync(o.shots, { recursive: true });
        await page.screenshot({ path: join(o.shots, `${name.replace('.html', '')}-${width}.png`), fullPage: true });
      }
      const wide = await page.evaluate(() => document.documentElement.scrollWidth);
      check(wide <= width, `${name} fits ${width} px without scrolling sideways`, `${wide} px`);
      if (width === 1200) {
        const formulas = await page.evaluate(() => document.querySelectorAll('.formula math').length);
        check(errors.length === 0, `${name} loads without errors`, errors.join('; '));
        check(name === 'index.html' || formulas > 0, `${name} has its formulas as MathML`, `${formulas}`);
      }
      await page.close();
    }
  }

  // window.tutor.render against the native binary.
  const { page } = await open(browser, 'lesson1.html');
  const [width, height] = [200, 150];
  let worst = { within: 1 };
  for (const shader of SHADERS) {
    for (const interp of ['correct', 'naive']) {
      for (const angle of ANGLES) {
        const frame = { shader, interp, angle, width, height };
        const rgba = await page.evaluate(async (f) => Array.from((await window.tutor.render(f)).rgba), frame);
        const a = agreement(rgba, nativeRender(o.tutor, frame));
        if (a.within < worst.within || worst.within === 1) worst = { ...a, frame };
        check(a.within >= 0.999, `render ${shader} ${interp} angle ${angle} agrees with tutor render`,
          `${(a.within * 100).toFixed(3)}% within 1/255, ${(a.exact * 100).toFixed(3)}% exact, worst ${a.worst}/255${a.worstAt ? ` at ${a.worstAt}` : ''}`);
      }
    }
  }
  for (const interp of ['naive', 'correct']) {
    const frame = { model: 'cube', shader: 'texture', interp, angle: 140, width, height };
    const rgba = await page.evaluate(async (f) => Array.from((await window.tutor.render(f)).rgba), frame);
    const a = agreement(rgba, nativeRender(o.tutor, frame));
    check(a.within >= 0.999, `render of the cube, texture ${interp}, agrees with tutor render --model assets/cube.obj`,
      `${(a.within * 100).toFixed(3)}% within 1/255, ${(a.exact * 100).toFixed(3)}% exact, worst ${a.worst}/255`);
  }
  // Bad frames are refused with a one-line message, and the page draws on.
  const refusal = (f) => page.evaluate((f) => window.tutor.render(f).then(() => 'drawn', (e) => e.message), f);
  for (const [f, says] of [[{ width: -5 }, 'whole number of pixels'], [{ width: 8192, height: 8192 }, '8192x8192'],
    [{ shader: 'toon' }, "no shader 'toon'"], [{ interp: 'linear' }, '"correct" or "naive"'], [{ angle: 'east' }, 'degrees']]) {
    const message = await refusal(f);
    check(message.includes(says) && !message.includes('\n'), `render(${JSON.stringify(f)}) is refused in one line`, message);
  }
  check((await refusal({ width: 32, height: 32 })) === 'drawn', 'the page draws after a refusal');
  await page.close();

  // Dragging rotates the model; the toggle switches the interpolation.
  {
    const { page, errors } = await open(browser, 'lesson5.html');
    const canvas = page.locator('figure.live canvas.frame');
    const box = await canvas.boundingBox();
    const before = await canvasHash(page);
    await page.mouse.move(box.x + box.width * 0.3, box.y + box.height * 0.5);
    await page.mouse.down();
    await page.mouse.move(box.x + box.width * 0.6, box.y + box.height * 0.5, { steps: 8 });
    await page.mouse.up();
    await settled(page);
    const angle = await page.evaluate(() => document.querySelector('figure.live').live.state.angle);
    const dragged = await canvasHash(page);
    check(dragged !== before && angle !== 140, 'dragging the canvas rotates the model and changes the picture', `angle ${angle}`);
    await page.locator('figure.live .toggle button[data-value=naive]').click();
    await settled(page);
    const interp = await page.evaluate(() => document.querySelector('figure.live').live.state.interp);
    check((await canvasHash(page)) !== dragged && interp === 'naive', 'the naive/correct toggle changes the picture', interp);
    await canvas.focus();
    const beforeKey = await canvasHash(page);
    await page.keyboard.press('ArrowRight');
    await settled(page);
    check((await canvasHash(page)) !== beforeKey, 'the arrow keys rotate the model');

    // Clicking a pixel traces it: the colour shown is `tutor trace --json`'s and the canvas's.
    // Where the canvas is now: the toggle's click may have scrolled the page.
    await canvas.scrollIntoViewIfNeeded();
    const at = await canvas.boundingBox();
    for (const [fx, fy] of [[0.5, 0.5], [0.37, 0.62], [0.05, 0.05]]) {
      await page.mouse.click(at.x + at.width * fx, at.y + at.height * fy);
      await settled(page);
      const shown = await page.evaluate(() => {
        const out = document.querySelector('figure.live .trace-rgb');
        const fig = document.querySelector('figure.live');
        const [x, y] = [Number(out.dataset.x), Number(out.dataset.y)];
        const c = fig.querySelector('canvas.frame').getContext('2d').getImageData(x, y, 1, 1).data;
        return { x, y, rgb: out.dataset.rgb, canvas: `${c[0]},${c[1]},${c[2]}`, state: fig.live.state,
          links: fig.querySelectorAll('.trace a.taglink').length };
      });
      const t = nativeTrace(o.tutor, shown.state, shown.x, shown.y);
      check(shown.rgb === t.colour.join(',') && shown.canvas === shown.rgb,
        `clicking pixel (${shown.x}, ${shown.y}) shows tutor trace's colour`,
        `page ${shown.rgb}, canvas ${shown.canvas}, tutor trace ${t.colour.join(',')}, ${shown.links} formula links`);
    }
    check(errors.length === 0, 'no errors while dragging, toggling and clicking', errors.join('; '));
    await page.close();
  }

  // Dragging the light and the exponent slider move the highlight; the trace's formula tags
  // link to formulas on this page or on their own lesson's.
  {
    const { page, errors } = await open(browser, 'lesson4.html');
    const canvas = page.locator('figure.live canvas.frame');
    const before = await canvasHash(page);
    await page.locator('figure.live .toggle button[data-value=light]').click();
    // After the click, which may have scrolled the canvas partly out of view.
    await canvas.scrollIntoViewIfNeeded();
    const box = await canvas.boundingBox();
    await page.mouse.move(box.x + box.width * 0.5, box.y + box.height * 0.5);
    await page.mouse.down();
    await page.mouse.move(box.x + box.width * 0.2, box.y + box.height * 0.8, { steps: 6 });
    await page.mouse.up();
    await settled(page);
    const light = await page.evaluate(() => document.querySelector('figure.live').live.state.light);
    const moved = await canvasHash(page);
    check(moved !== before && light[0] < 0 && light[1] < 0, 'dragging the light moves the highlight', `light ${light.map((v) => v.toFixed(1))}`);
    await page.locator('figure.live input[aria-label="exponent p"]').fill('20');
    await settled(page);
    check((await canvasHash(page)) !== moved, 'the exponent slider changes the picture');
    const links = await page.evaluate(() => [...document.querySelectorAll('figure.live .trace a.taglink')].map((a) => a.getAttribute('href')));
    const here = links.filter((h) => h.startsWith('#'));
    const missing = await page.evaluate((ids) => ids.filter((h) => !document.getElementById(h.slice(1))), here);
    check(here.length > 0 && missing.length === 0 && links.every((h) => /^(lesson\d\.html)?#eq\d\.\d$/.test(h)),
      "the trace's formula tags link to the formulas", `${here.length} on this page, ${links.length - here.length} on others, missing ${missing.join(' ')}`);
    check(errors.length === 0, 'no errors while moving the light', errors.join('; '));
    await page.close();
  }

  // Lesson 2 steps through the scan; lesson 3 draws the error map.
  {
    const { page, errors } = await open(browser, 'lesson2.html');
    for (let k = 0; k < 5; k++) await page.locator('figure.live button.step', { hasText: 'step' }).first().click();
    const info = await page.evaluate(() => document.querySelector('figure.live').live.scan.visited.length);
    check(info === 5, 'lesson 2 steps through the scan pixel by pixel', `${info} pixels visited`);
    check(errors.length === 0, 'no errors while scanning', errors.join('; '));
    await page.close();
  }
  {
    const { page } = await open(browser, 'lesson3.html');
    const text = await page.locator('figure.live .error-numbers').textContent();
    check(/differ by more than 1\/255/.test(text) && !/^0\.00%/.test(text), 'lesson 3 shows the error map with its numbers', text);
    await page.close();
  }
} finally {
  await browser.close();
}
console.log(`\nbrowser: ${passed} passed, ${failed} failed`);
process.exit(failed === 0 ? 0 : 1);
