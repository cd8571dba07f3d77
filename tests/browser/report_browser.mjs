// The report in a real browser: Debian's Chromium, headless, driven by playwright-core.
//
//   node report_browser.mjs REPORT_DIR NODE_TOOLS_DIR CHROMIUM
//
// Every HTML page of REPORT_DIR is opened from file:// and must load without script errors or
// failed requests; every <img> must decode, at the size of its file for PNGs, and every SVG
// plot must draw something (non-white pixels in several colours). On each scene page (one with
// the wipe view) the interactive parts are checked against the PNG files themselves, decoded
// here, never against the page's own pixel copies:
//   - wipe: the screenshot of the view shows image A left of the slider's position and image B
//     right of it, and moving the slider moves the boundary;
//   - selection: choosing another right-hand image shows that image;
//   - zoom: the view grows by the zoom factor and shows nearest-neighbour blocks;
//   - readout: moving the cursor over a pixel prints that pixel's position and its 8-bit values
//     in every image, at zoom 1 and at a larger zoom.
// Prints one line per check; exits 1 when any check failed, 2 on a usage or set-up error.
import { createRequire } from 'node:module';
import { existsSync, readdirSync, readFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { pathToFileURL } from 'node:url';

const [reportDir, nodeTools, chromiumPath] = process.argv.slice(2);
if (!reportDir || !nodeTools || !chromiumPath) {
  console.error('usage: node report_browser.mjs REPORT_DIR NODE_TOOLS_DIR CHROMIUM');
  process.exit(2);
}
if (!existsSync(chromiumPath)) {
  console.error(`report_browser: no browser at ${chromiumPath}; install Debian's chromium (make deps)`);
  process.exit(2);
}
let chromium, decodePng;
try {
  ({ chromium } = createRequire(join(resolve(nodeTools), 'package.json'))('playwright-core'));
  ({ decodePng } = await import(pathToFileURL(join(resolve(nodeTools), 'png.mjs')).href));
} catch (e) {
  console.error(`report_browser: cannot load playwright-core from ${nodeTools} (make deps installs it): ${e.message}`);
  process.exit(2);
}

let failures = 0;
function check(ok, what) {
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${what}`);
  if (!ok) ++failures;
  return ok;
}

const pngCache = new Map();
function readPng(path) {
  if (!pngCache.has(path)) pngCache.set(path, decodePng(readFileSync(path)));
  return pngCache.get(path);
}
function pixel(im, x, y) {
  const i = 4 * (y * im.width + x);
  return [im.rgba[i], im.rgba[i + 1], im.rgba[i + 2]];
}
const maxChannelDiff = (p, q) => Math.max(...p.map((v, c) => Math.abs(v - q[c])));

// Compares the screenshot `shot` (zoom z, image origin at 0,0) with image `im` over the image
// columns [x0, x1); returns {mismatches, informative}: informative counts pixels where `im`
// differs from `other` by more than 8/255, i.e. where the comparison tells A from B.
function compareColumns(shot, z, im, other, x0, x1) {
  let mismatches = 0, informative = 0;
  for (let y = 0; y < im.height; ++y) {
    for (let x = Math.max(0, x0); x < Math.min(im.width, x1); ++x) {
      const want = pixel(im, x, y);
      if (other && maxChannelDiff(want, pixel(other, x, y)) > 8) ++informative;
      // sample the centre of the zoomed block
      const got = pixel(shot, Math.floor((x + 0.5) * z), Math.floor((y + 0.5) * z));
      if (maxChannelDiff(want, got) > 2) ++mismatches;
    }
  }
  return { mismatches, informative };
}

const browser = await chromium.launch({
  executablePath: chromiumPath,
  headless: true,
  // root in a container: no sandbox; no GPU here; nothing may reach the network.
  args: ['--no-sandbox', '--disable-gpu', '--disable-background-networking', '--disable-component-update',
         '--disable-sync', '--no-first-run'],
});
const context = await browser.newContext({ viewport: { width: 1600, height: 1200 }, deviceScaleFactor: 1 });

async function openPage(file) {
  const page = await context.newPage();
  const problems = [];
  page.on('pageerror', (e) => problems.push(`script error: ${e.message}`));
  page.on('console', (m) => { if (m.type() === 'error') problems.push(`console error: ${m.text()}`); });
  page.on('requestfailed', (r) => problems.push(`request failed: ${r.url().slice(0, 120)}`));
  page.on('response', (r) => { if (r.status() >= 400) problems.push(`HTTP ${r.status()}: ${r.url()}`); });
  await page.goto(pathToFileURL(join(reportDir, file)).href, { waitUntil: 'load' });
  return { page, problems };
}

// ---- every page: loads, images decode, plots draw, links resolve ----
async function checkStaticPage(file) {
  const { page, problems } = await openPage(file);
  const images = await page.$$eval('img', (ims) => ims.map((im, i) => ({
    i, src: im.getAttribute('src') || '', complete: im.complete, width: im.naturalWidth, height: im.naturalHeight })));
  let plots = 0, pngs = 0;
  const bad = [];
  for (const im of images) {
    if (im.src.startsWith('data:') || im.src === '') continue;  // the wipe view, checked below
    if (!(im.complete && im.width > 0 && im.height > 0)) { bad.push(`${im.src} does not decode`); continue; }
    if (im.src.endsWith('.png')) {
      ++pngs;
      const f = readPng(join(reportDir, im.src));
      if (f.width !== im.width || f.height !== im.height)
        bad.push(`${im.src} shows ${im.width}x${im.height}, its file is ${f.width}x${f.height}`);
    } else if (im.src.endsWith('.svg')) {
      ++plots;
      const shot = decodePng(await page.locator('img').nth(im.i).screenshot());
      const colours = new Set();
      let ink = 0;
      for (let k = 0; k < shot.width * shot.height; ++k) {
        const [r, g, b] = [shot.rgba[4 * k], shot.rgba[4 * k + 1], shot.rgba[4 * k + 2]];
        if (r < 240 || g < 240 || b < 240) ++ink;
        colours.add((r >> 4) << 8 | (g >> 4) << 4 | (b >> 4));
      }
      check(ink > 0.005 * shot.width * shot.height && colours.size >= 4,
            `${file}: plot ${im.src} draws (${(100 * ink / (shot.width * shot.height)).toFixed(1)}% ink, ${colours.size} colours)`);
    }
  }
  if (pngs || bad.length) check(bad.length === 0, `${file}: ${pngs} PNG images decode at their files' sizes${bad.length ? ': ' + bad.join('; ') : ''}`);
  const links = await page.$$eval('a[href]', (as) => as.map((a) => a.getAttribute('href')));
  const local = links.filter((h) => !/^[a-z]+:/.test(h) && !h.startsWith('#'));
  const missing = local.filter((h) => !existsSync(join(reportDir, decodeURIComponent(h.split('#')[0]))));
  check(missing.length === 0, `${file}: ${local.length} local links resolve${missing.length ? ' (missing: ' + missing.join(', ') + ')' : ''}`);
  check(problems.length === 0, `${file}: no script errors or failed requests${problems.length ? ': ' + problems.join('; ') : ''}`);
  await page.close();
  return { plots, hasView: (await fileHasView(file)) };
}
async function fileHasView(file) {
  return readFileSync(join(reportDir, file), 'utf8').includes('id="view"');
}

// ---- a scene page: wipe, selection, zoom, readout ----
async function checkInteractive(file) {
  const { page, problems } = await openPage(file);
  const options = await page.$$eval('#a option', (os) => os.map((o) => o.value));
  const fileOf = async (id) => page.$eval(`img[src$="/${id}.png"]`, (im) => im.getAttribute('src')).catch(() => null);
  const [truthSrc, flatSrc, gsSrc] = [await fileOf('truth'), await fileOf('flat'), await fileOf('gouraud-screen')];
  if (!check(options.includes('truth') && options.includes('flat') && truthSrc && flatSrc && gsSrc,
             `${file}: the selectors offer truth, flat and gouraud-screen (${options.length} images)`)) {
    await page.close();
    return;
  }
  const truth = readPng(join(reportDir, truthSrc)), flat = readPng(join(reportDir, flatSrc));
  const gouraudScreen = readPng(join(reportDir, gsSrc));
  const W = truth.width, H = truth.height;
  // The page reads every image's pixels when it loads; the readout needs them.
  await page.waitForFunction(() => document.getElementById('ia').complete && document.getElementById('ib').complete);

  // The view's screenshot at zoom z. The page puts the view on whole device pixels, but the
  // box Playwright reports may still be rounded differently: capture a pixel more on every
  // side and keep the integer offset at which the capture best shows `expect(x)` (the image
  // that should be visible at image column x, or null to skip the column). A one-pixel shift
  // cannot make a wrong wipe or selection look right.
  const view = async (z, expect) => {
    const box = await page.locator('#ia').boundingBox();
    const x0 = Math.floor(box.x) - 1, y0 = Math.floor(box.y) - 1, w = W * z, h = H * z;
    const big = decodePng(await page.screenshot({ clip: { x: x0, y: y0, width: w + 3, height: h + 3 } }));
    let best = null;
    for (let dy = 0; dy <= 2; ++dy)
      for (let dx = 0; dx <= 2; ++dx) {
        let bad = 0;
        for (let Y = 0; Y < h; ++Y)
          for (let X = 0; X < w; ++X) {
            const im = expect(Math.floor(X / z));
            if (!im) continue;
            if (maxChannelDiff(pixel(im, Math.floor(X / z), Math.floor(Y / z)), pixel(big, X + dx, Y + dy)) > 2) ++bad;
          }
        if (!best || bad < best.bad) best = { bad, dx, dy };
      }
    const rgba = new Uint8ClampedArray(w * h * 4);
    for (let y = 0; y < h; ++y)
      rgba.set(big.rgba.subarray(4 * ((y + best.dy) * big.width + best.dx), 4 * ((y + best.dy) * big.width + best.dx + w)), 4 * y * w);
    return { box, shot: { width: w, height: h, rgba } };
  };
  // Wipe positions inside the span of columns where truth and flat differ, so that each region
  // checked can tell the two apart.
  const tellingColumns = [];
  for (let x = 0; x < W; ++x)
    for (let y = 0; y < H; ++y)
      if (maxChannelDiff(pixel(truth, x, y), pixel(flat, x, y)) > 8) { tellingColumns.push(x); break; }
  if (!check(tellingColumns.length >= 12, `${file}: truth and flat differ in ${tellingColumns.length} columns (12 needed)`)) {
    await page.close();
    return;
  }
  const cmin = tellingColumns[0], cmax = tellingColumns[tellingColumns.length - 1];
  const p1 = Math.round((100 * (cmin + (cmax - cmin) / 3)) / W), p2 = Math.round((100 * (cmin + (2 * (cmax - cmin)) / 3)) / W);
  const at1 = Math.round((p1 / 100) * W), at2 = Math.round((p2 / 100) * W);
  const showing = (leftIm, rightIm, at) => (x) => (x < at - 2 ? leftIm : x > at + 2 ? rightIm : null);

  await page.selectOption('#a', 'truth');
  await page.selectOption('#b', 'flat');
  await page.fill('#zoom', '1');
  await page.fill('#wipe', String(p1));
  let { box, shot } = await view(1, showing(truth, flat, at1));
  check(Math.round(box.width) === W && Math.round(box.height) === H, `${file}: zoom 1 shows ${W}x${H} (got ${box.width}x${box.height})`);
  let left = compareColumns(shot, 1, truth, flat, 0, at1 - 2);
  let right = compareColumns(shot, 1, flat, truth, at1 + 3, W);
  check(left.mismatches === 0 && left.informative > 0,
        `${file}: wipe ${p1}%: left of the line shows truth (${left.mismatches} mismatches, ${left.informative} telling pixels)`);
  check(right.mismatches === 0 && right.informative > 0,
        `${file}: wipe ${p1}%: right of the line shows flat (${right.mismatches} mismatches, ${right.informative} telling pixels)`);

  await page.fill('#wipe', String(p2));
  ({ shot } = await view(1, showing(truth, flat, at2)));
  const band = compareColumns(shot, 1, truth, flat, at1 + 3, at2 - 2);
  right = compareColumns(shot, 1, flat, truth, at2 + 3, W);
  check(band.mismatches === 0 && band.informative > 0,
        `${file}: wipe moved to ${p2}%: the band ${p1}-${p2}% now shows truth (${band.mismatches} mismatches, ${band.informative} telling pixels)`);
  check(right.mismatches === 0 && right.informative > 0,
        `${file}: wipe ${p2}%: right of the line still shows flat (${right.mismatches} mismatches, ${right.informative} telling pixels)`);

  await page.selectOption('#b', 'gouraud-screen');
  ({ shot } = await view(1, showing(truth, gouraudScreen, at2)));
  right = compareColumns(shot, 1, gouraudScreen, flat, at2 + 3, W);
  check(right.mismatches === 0 && right.informative > 0,
        `${file}: choosing gouraud-screen on the right shows it (${right.mismatches} mismatches, ${right.informative} telling pixels)`);
  const names = await page.$eval('#nameB', (e) => e.textContent);
  check(names === 'gouraud-screen', `${file}: the caption names the right image ("${names}")`);

  const z = 3;
  await page.fill('#zoom', String(z));
  ({ box, shot } = await view(z, showing(truth, gouraudScreen, at2)));
  check(Math.round(box.width) === z * W, `${file}: zoom ${z} widens the view to ${z * W} px (got ${box.width})`);
  left = compareColumns(shot, z, truth, flat, 0, at2 - 2);
  // nearest pixels: every block of z x z screen pixels holds one image pixel's value
  let blocky = 0;
  for (let y = 0; y < H; y += 7)
    for (let x = 0; x < at2 - 2; x += 7)
      if (maxChannelDiff(pixel(shot, z * x, z * y), pixel(shot, z * x + z - 1, z * y + z - 1)) > 2) ++blocky;
  check(left.mismatches === 0 && left.informative > 0 && blocky === 0,
        `${file}: zoom ${z} shows nearest-pixel blocks of truth (${left.mismatches} mismatches, ${left.informative} telling pixels, ${blocky} blended blocks)`);

  // The readout at a pixel where truth and flat differ, at zoom 1 and zoom z.
  let target = null;
  for (let y = 0; y < H && !target; ++y)
    for (let x = 0; x < W && !target; ++x)
      if (maxChannelDiff(pixel(truth, x, y), pixel(flat, x, y)) > 8) target = [x, y];
  for (const zoom of [1, z]) {
    await page.fill('#zoom', String(zoom));
    const b = await page.locator('#ia').boundingBox();
    const [x, y] = target;
    await page.mouse.move(b.x + (x + 0.5) * zoom, b.y + (y + 0.5) * zoom);
    const text = await page.$eval('#readout', (e) => e.textContent);
    const line = (name) => text.split('\n').find((l) => l.split(/\s+/)[0] === name) || '';
    const want = (im) => pixel(im, x, y).map((v) => (v / 255).toFixed(3)).join('  ');
    check(text.includes(`pixel (${x}, ${y})`), `${file}: zoom ${zoom}: the readout names the pixel under the cursor (${x}, ${y}): "${text.split('\n')[0]}"`);
    check(line('truth').endsWith(want(truth)) && line('flat').endsWith(want(flat)),
          `${file}: zoom ${zoom}: the readout gives truth ${want(truth)} and flat ${want(flat)} ("${line('truth').trim()}", "${line('flat').trim()}")`);
  }
  check(problems.length === 0, `${file}: no script errors while interacting${problems.length ? ': ' + problems.join('; ') : ''}`);
  await page.close();
}

try {
  const pages = readdirSync(reportDir).filter((f) => f.endsWith('.html')).sort();
  check(pages.includes('index.html'), `${reportDir}: has index.html (${pages.length} pages)`);
  let plots = 0, interactive = 0;
  for (const file of pages) {
    const r = await checkStaticPage(file);
    plots += r.plots;
    if (r.hasView) {
      await checkInteractive(file);
      ++interactive;
    }
  }
  check(plots > 0 && interactive > 0, `${plots} SVG plots and ${interactive} interactive scene pages checked`);
} finally {
  await browser.close();
}
console.log(failures ? `report_browser: ${failures} check(s) failed` : 'report_browser: all checks passed');
process.exit(failures ? 1 : 0);
