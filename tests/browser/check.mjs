// Opens every page that `tutor run all --out DIR` wrote (DIR/index.html and DIR/*/index.html)
// in headless Chromium at 1200 and 800 px wide, checks what a reader would notice, and saves
// a full-page screenshot of each: SHOTS/<page>-<width>.png.
//
//   node tests/browser/check.mjs DIR SHOTS
//
// Checks, per page and width:
//   images      every <img> loaded (complete, naturalWidth > 0)
//   overflow    the document is no wider than the viewport, and no element reaches past the
//               page's right edge unless it sits inside a box that scrolls on purpose
//               (a `pre` or a `.scroll`, with overflow-x auto)
//   mathml      no <merror>, no latex2mathml "PARSE ERROR", no ASCII hyphen-minus in any
//               formula (minus is U+2212), every <math> has a size (it rendered)
//   squeezed    no text column narrower than 12em that holds a sentence wrapped over several
//               lines (the old flex row squeezed each meaning into one word a line)
//   pixelated   no image drawn smaller than its pixels with image-rendering: pixelated
// Prints one line per failure and, last, "N passed, N failed"; exits 1 when any check failed.
// CHROMIUM overrides the browser's path (default /usr/bin/chromium).

import { readdirSync, existsSync, mkdirSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { pathToFileURL } from 'node:url';
import { chromium } from 'playwright-core';

const [dirArg, shotsArg] = process.argv.slice(2);
if (!dirArg || !shotsArg) {
  console.error('usage: node check.mjs DIR SHOTS   (DIR from `tutor run all --out DIR`)');
  process.exit(2);
}
const dir = resolve(dirArg);
const shots = resolve(shotsArg);
mkdirSync(shots, { recursive: true });

const pages = [];
if (existsSync(join(dir, 'index.html'))) pages.push(['contents', join(dir, 'index.html')]);
for (const entry of readdirSync(dir, { withFileTypes: true }).sort((a, b) => a.name.localeCompare(b.name))) {
  const page = join(dir, entry.name, 'index.html');
  if (entry.isDirectory() && existsSync(page)) pages.push([entry.name, page]);
}
if (pages.length === 0) {
  console.error(`no index.html in ${dir} or its folders; run \`tutor run all --out ${dirArg}\` first`);
  process.exit(2);
}

// Runs in the page: returns a list of problems, each a short string.
function inspect() {
  const problems = [];
  const vw = document.documentElement.clientWidth;
  const describe = (el) => {
    const text = (el.textContent || '').trim().replace(/\s+/g, ' ').slice(0, 60);
    const id = el.id ? `#${el.id}` : '';
    const cls = el.className && typeof el.className === 'string' ? `.${el.className.split(' ')[0]}` : '';
    return `<${el.tagName.toLowerCase()}${id}${cls}> "${text}"`;
  };
  for (const img of document.images) {
    if (!img.complete || img.naturalWidth === 0) problems.push(`images: ${img.getAttribute('src')} did not load`);
    const shown = img.getBoundingClientRect().width;
    const rendering = getComputedStyle(img).imageRendering;
    if (img.naturalWidth > 0 && shown < img.naturalWidth - 0.5 && rendering === 'pixelated') {
      problems.push(`pixelated: ${img.getAttribute('src')} is ${img.naturalWidth} px wide, shown at ${shown.toFixed(0)} px with image-rendering: pixelated`);
    }
  }
  const docWidth = document.documentElement.scrollWidth;
  if (docWidth > vw) problems.push(`overflow: the document is ${docWidth} px wide in a ${vw} px window`);
  const scrolls = (el) => {
    for (let p = el.parentElement; p; p = p.parentElement) {
      if ((p.tagName === 'PRE' || p.classList.contains('scroll')) && getComputedStyle(p).overflowX === 'auto') return true;
    }
    return false;
  };
  const wide = [];
  for (const el of document.body.querySelectorAll('*')) {
    const r = el.getBoundingClientRect();
    if (r.width === 0 || (r.right <= vw + 0.5 && r.left >= -0.5)) continue;
    if (scrolls(el)) continue;
    // Report the outermost offender only.
    if (wide.some((w) => w.contains(el))) continue;
    wide.push(el);
  }
  for (const el of wide) {
    const r = el.getBoundingClientRect();
    problems.push(`overflow: ${describe(el)} spans ${r.left.toFixed(0)}..${r.right.toFixed(0)} px in a ${vw} px window`);
  }
  for (const math of document.querySelectorAll('math')) {
    const r = math.getBoundingClientRect();
    if (math.querySelector('merror')) problems.push(`mathml: <merror> in ${describe(math)}`);
    if (math.textContent.includes('PARSE ERROR')) problems.push(`mathml: PARSE ERROR in ${describe(math)}`);
    if (math.textContent.includes('-')) problems.push(`mathml: ASCII '-' in ${describe(math)} (minus is U+2212)`);
    if (r.width === 0 || r.height === 0) problems.push(`mathml: ${describe(math)} has no size`);
  }
  if (document.body.textContent.includes('PARSE ERROR')) problems.push('mathml: "PARSE ERROR" on the page');
  const em = parseFloat(getComputedStyle(document.body).fontSize);
  for (const el of document.querySelectorAll('p, li, figcaption, td, .meaning, .say')) {
    const words = (el.textContent || '').trim().split(/\s+/).length;
    const r = el.getBoundingClientRect();
    // A text that fits on one line is not squeezed, however narrow its column ("10 × 7 = 70 像素").
    const style = getComputedStyle(el);
    const lineHeight = parseFloat(style.lineHeight) || 1.4 * parseFloat(style.fontSize);
    const content = r.height - parseFloat(style.paddingTop) - parseFloat(style.paddingBottom);
    const wraps = content > 1.5 * lineHeight;
    if (words >= 6 && wraps && r.width > 0 && r.width < 12 * em) problems.push(`squeezed: ${describe(el)} is ${r.width.toFixed(0)} px wide`);
  }
  return problems;
}

const executablePath = process.env.CHROMIUM || '/usr/bin/chromium';
const browser = await chromium.launch({
  executablePath,
  args: ['--headless', '--no-sandbox', '--disable-gpu', '--no-first-run', '--disable-background-networking'],
});
let passed = 0;
let failed = 0;
const started = Date.now();
try {
  for (const width of [1200, 800]) {
    const context = await browser.newContext({ viewport: { width, height: 900 } });
    const page = await context.newPage();
    const consoleErrors = [];
    page.on('console', (m) => { if (m.type() === 'error') consoleErrors.push(m.text()); });
    page.on('pageerror', (e) => consoleErrors.push(String(e)));
    for (const [name, file] of pages) {
      consoleErrors.length = 0;
      await page.goto(pathToFileURL(file).href, { waitUntil: 'load' });
      await page.evaluate(() => document.fonts.ready);
      const problems = await page.evaluate(inspect);
      for (const e of consoleErrors) problems.push(`console: ${e}`);
      await page.screenshot({ path: join(shots, `${name}-${width}.png`), fullPage: true });
      if (problems.length === 0) {
        passed += 1;
        console.log(`ok    ${name} at ${width} px`);
      } else {
        failed += 1;
        console.log(`FAIL  ${name} at ${width} px`);
        for (const p of problems) console.log(`        ${p}`);
      }
    }
    await context.close();
  }
} finally {
  await browser.close();
}
console.log(`screenshots in ${shots}; ${((Date.now() - started) / 1000).toFixed(1)} s`);
console.log(`${passed} passed, ${failed} failed`);
process.exit(failed === 0 ? 0 : 1);
