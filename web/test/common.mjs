// Shared by the browser test and the benchmark: Debian's Chromium through playwright-core
// (its own browser download does not work here), the native `tutor` binary, and a PNG reader.
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { inflateSync } from 'node:zlib';
import { chromium } from 'playwright-core';

export const CHROMIUM = process.env.TUTOR_CHROMIUM || '/usr/bin/chromium';
const FLAGS = ['--headless', '--no-sandbox', '--disable-gpu', '--no-first-run', '--disable-background-networking',
  '--disable-component-update', '--disable-sync', '--disable-quic'];

/** `--name value` pairs of the command line. */
export function options(defaults) {
  const o = { ...defaults };
  const argv = process.argv.slice(2);
  for (let i = 0; i < argv.length; i += 2) o[argv[i].replace(/^--/, '')] = argv[i + 1];
  return o;
}

export async function launch() {
  return chromium.launch({ executablePath: CHROMIUM, args: FLAGS });
}

/** The file:// address of a page of the site. */
export function pageUrl(site, name) {
  return pathToFileURL(resolve(site, name)).href;
}

/** `--model assets/cube.obj` for the cube, nothing for the sphere (`tutor render`'s own scene). */
function model(frame) {
  const cube = fileURLToPath(new URL('../../assets/cube.obj', import.meta.url));
  return frame.model === 'cube' ? ['--model', cube] : [];
}

const scratch = mkdtempSync(join(tmpdir(), 'tutor-web-'));

/** The native frame: `tutor render --shader S --interp I --angle A --size WxH`, as RGB bytes. */
export function nativeRender(tutor, frame) {
  const { shader, interp, angle, width, height } = frame;
  const out = join(scratch, `${frame.model || 'sphere'}-${shader}-${interp}-${angle}-${width}x${height}.png`);
  execFileSync(tutor, ['render', ...model(frame), '--shader', shader, '--interp', interp, `--angle=${angle}`,
    '--size', `${width}x${height}`, '-o', out], { env: nativeEnv(), stdio: ['ignore', 'ignore', 'inherit'] });
  return readPng(out);
}

/** `tutor trace X Y --json` of the same frame. */
export function nativeTrace(tutor, frame, x, y) {
  const { shader, interp, angle, width, height } = frame;
  const json = execFileSync(tutor, ['trace', String(x), String(y), '--json', ...model(frame), '--shader', shader, '--interp', interp,
    `--angle=${angle}`, '--size', `${width}x${height}`], { env: nativeEnv(), encoding: 'utf8' });
  return JSON.parse(json);
}

// The tutor's own scene: no GAMES101 data folder.
function nativeEnv() {
  const env = { ...process.env };
  delete env.TUTOR_GAMES101_DIR;
  return env;
}

/** An 8-bit RGB or RGBA, non-interlaced PNG (what the image crate writes) as {width, height, channels, data}. */
export function readPng(path) {
  const bytes = readFileSync(path);
  let pos = 8, width = 0, height = 0, channels = 0;
  const idat = [];
  while (pos < bytes.length) {
    const len = bytes.readUInt32BE(pos);
    const type = bytes.toString('latin1', pos + 4, pos + 8);
    const body = bytes.subarray(pos + 8, pos + 8 + len);
    if (type === 'IHDR') {
      width = body.readUInt32BE(0);
      height = body.readUInt32BE(4);
      if (body[8] !== 8 || body[12] !== 0) throw new Error(`${path}: only 8-bit non-interlaced PNGs are read here`);
      channels = { 2: 3, 6: 4 }[body[9]];
      if (!channels) throw new Error(`${path}: colour type ${body[9]} is not RGB or RGBA`);
    } else if (type === 'IDAT') idat.push(body);
    pos += 12 + len;
  }
  const raw = inflateSync(Buffer.concat(idat));
  const stride = width * channels;
  const data = new Uint8Array(height * stride);
  for (let y = 0; y < height; y++) {
    const filter = raw[y * (stride + 1)];
    const line = raw.subarray(y * (stride + 1) + 1, (y + 1) * (stride + 1));
    for (let x = 0; x < stride; x++) {
      const a = x >= channels ? data[y * stride + x - channels] : 0;
      const b = y > 0 ? data[(y - 1) * stride + x] : 0;
      const c = x >= channels && y > 0 ? data[(y - 1) * stride + x - channels] : 0;
      const p = a + b - c, pa = Math.abs(p - a), pb = Math.abs(p - b), pc = Math.abs(p - c);
      const paeth = pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
      const predictor = [0, a, b, (a + b) >> 1, paeth][filter];
      data[y * stride + x] = (line[x] + predictor) & 255;
    }
  }
  return { width, height, channels, data };
}

/** How an RGBA frame agrees with a native RGB(A) image: pixels within `tol` on every channel, exact ones, the worst. */
export function agreement(rgba, png, tol = 1) {
  const n = png.width * png.height;
  let within = 0, exact = 0, worst = 0, worstAt = null;
  for (let k = 0; k < n; k++) {
    let d = 0;
    for (let c = 0; c < 3; c++) d = Math.max(d, Math.abs(rgba[k * 4 + c] - png.data[k * png.channels + c]));
    within += d <= tol;
    exact += d === 0;
    if (d > worst) [worst, worstAt] = [d, [k % png.width, Math.floor(k / png.width)]];
  }
  return { within: within / n, exact: exact / n, worst, worstAt, pixels: n };
}

export function run(cmd, args) {
  return execFileSync(cmd, args, { encoding: 'utf8' });
}
