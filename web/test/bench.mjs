// Frames per second in headless Chromium: window.tutor.render of SHADER at 512×512,
// perspective-correct, the angle moving a degree a frame as a drag does; `ms` is the core's
// time for the frame (render and RGBA), `with canvas` adds the copy out and putImageData.
//
// node web/test/bench.mjs --site DIR [--shader phong] [--frames 60] [--exponent 150]
//   [--native target/release/examples/bench]
import { execFileSync } from 'node:child_process';
import { cpus, loadavg } from 'node:os';
import { launch, options, pageUrl } from './common.mjs';

const o = options({ site: 'out/web', shader: 'phong', frames: '60', native: '', exponent: '150' });
const frames = Number(o.frames);
const stats = (ms) => {
  const s = [...ms].sort((a, b) => a - b);
  return { median: s[s.length >> 1], min: s[0], p90: s[Math.floor(s.length * 0.9)] };
};
const show = (s) => `median ${s.median.toFixed(1)} ms, min ${s.min.toFixed(1)} ms, 90th percentile ${s.p90.toFixed(1)} ms`;

const browser = await launch();
const page = await browser.newPage({ viewport: { width: 1200, height: 900 } });
await page.goto(pageUrl(o.site, 'lesson4.html'));
await page.evaluate(() => window.tutor.ready);
// Frames one after another, as a drag asks for them; `ms` is the core's own time.
const loop = ({ shader, frames, first, exponent }) => (async () => {
  const core = [], whole = [];
  const canvas = document.createElement('canvas');
  canvas.width = canvas.height = 512;
  const ctx = canvas.getContext('2d');
  for (let k = 0; k < frames; k++) {
    const t0 = performance.now();
    const f = await window.tutor.render({ shader, interp: 'correct', angle: first + k, width: 512, height: 512, exponent });
    ctx.putImageData(new ImageData(new Uint8ClampedArray(f.rgba.buffer), 512, 512), 0, 0);
    core.push(f.ms);
    whole.push(performance.now() - t0);
  }
  return { core, whole };
})();
// 20 frames warm the module up (Liftoff, then TurboFan); then the main thread's CPU time
// (Chromium's ThreadTime) over the measured frames, which the machine's other load does not
// inflate the way it does the wall clock.
await page.evaluate(loop, { shader: o.shader, frames: 20, first: 120, exponent: Number(o.exponent) });
const cdp = await page.context().newCDPSession(page);
await cdp.send('Performance.enable');
const threadTime = async () => (await cdp.send('Performance.getMetrics')).metrics.find((m) => m.name === 'ThreadTime').value;
const cpu0 = await threadTime();
const result = await page.evaluate(loop, { shader: o.shader, frames, first: 140, exponent: Number(o.exponent) });
const cpuMs = ((await threadTime()) - cpu0) * 1000 / frames;
await browser.close();

console.log(`load average ${loadavg().map((l) => l.toFixed(1)).join(' ')} on ${cpus().length} cores`);
console.log(`chromium ${o.shader} 512x512 (${frames} frames): ${show(stats(result.core))}`);
console.log(`chromium ${o.shader} 512x512 with canvas: ${show(stats(result.whole))}`);
console.log(`chromium ${o.shader} 512x512 main-thread CPU time: ${cpuMs.toFixed(1)} ms per frame with canvas`);
if (o.native) console.log(execFileSync(o.native, [o.shader, String(frames)], { encoding: 'utf8' }).trim());
