// Draws draw lists (shadelab-webgl-drawlist) with the WebGL 2 page (fixed_function.html) in
// headless Chromium on SwiftShader, one browser session for every case, into RGB PNGs.
//
//   node run_webgl.mjs CASES.json NODE_TOOLS_DIR CHROMIUM
//
// CASES.json: {"cases": [{"id": "...", "drawList": "x.json", "method": "flat|gouraud|phong",
// "output": "x.png"}, ...]} (method "primid" draws each triangle's index + 1 as 24-bit RGB, for
// diagnostics). Chromium is started with ANGLE on SwiftShader (--use-angle=swiftshader
// --use-gl=angle --enable-unsafe-swiftshader); the unmasked GL_RENDERER string must name
// SwiftShader, or nothing is drawn. The PNGs are written top row first (readPixels' rows
// flipped), so they need no --flip-y.
// Prints the renderer, then one line per case; exits 0 when every case was drawn, 1 when one
// failed (the others are still drawn), 2 on a usage or set-up error (no browser, no package, no
// WebGL 2, not SwiftShader).
import { createRequire } from 'node:module';
import { existsSync, readFileSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { encodePngRgb, writeFileAtomically } from './png_write.mjs';

const here = dirname(fileURLToPath(import.meta.url));
const [casesFile, nodeTools, chromiumPath] = process.argv.slice(2);
const setupError = (why) => {
  console.error(`run_webgl: ${why}`);
  process.exit(2);
};
if (!casesFile || !nodeTools || !chromiumPath) setupError('usage: node run_webgl.mjs CASES.json NODE_TOOLS_DIR CHROMIUM');
if (!existsSync(chromiumPath)) setupError(`no browser at ${chromiumPath}; install Debian's chromium (.ci/install-deps)`);
let chromium;
try {
  ({ chromium } = createRequire(join(resolve(nodeTools), 'package.json'))('playwright-core'));
} catch (e) {
  setupError(`cannot load playwright-core from ${nodeTools} (.ci/install-deps installs it): ${e.message}`);
}
let cases;
try {
  cases = JSON.parse(readFileSync(casesFile, 'utf8')).cases;
  if (!Array.isArray(cases)) throw new Error('no "cases" array');
} catch (e) {
  setupError(`${casesFile}: ${e.message}`);
}

// The flags the SwiftShader path needs: ANGLE's SwiftShader (Vulkan) back end, allowed
// although it is a software renderer; no sandbox (root in a container), nothing on the network.
export const chromiumArgs = ['--use-angle=swiftshader', '--use-gl=angle', '--enable-unsafe-swiftshader', '--no-sandbox',
                             '--disable-background-networking', '--disable-component-update', '--disable-sync',
                             '--no-first-run'];
const browser = await chromium.launch({ executablePath: chromiumPath, headless: true, args: chromiumArgs });
let failures = 0;
try {
  const page = await browser.newPage();
  const problems = [];
  page.on('pageerror', (e) => problems.push(`script error: ${e.message}`));
  page.on('console', (m) => { if (m.type() === 'error') problems.push(`console error: ${m.text()}`); });
  await page.goto(pathToFileURL(join(here, 'fixed_function.html')).href, { waitUntil: 'load' });
  if (problems.length) setupError(`the page does not load: ${problems.join('; ')}`);
  let info;
  try {
    info = await page.evaluate(() => window.shadelabWebgl.info());
  } catch (e) {
    setupError(`no WebGL 2 context: ${e.message}`);
  }
  console.log(`GL_RENDERER: ${info.renderer}; unmasked: ${info.unmaskedRenderer} (${info.unmaskedVendor}); ` +
              `${info.version}; SUBPIXEL_BITS ${info.subpixelBits}`);
  if (!/swiftshader/i.test(info.unmaskedRenderer || ''))
    setupError(`the WebGL renderer is not SwiftShader (unmasked GL_RENDERER '${info.unmaskedRenderer}'); ` +
               `this Chromium does not honour ${chromiumArgs.slice(0, 3).join(' ')}`);

  for (const c of cases) {
    const t0 = performance.now();
    try {
      const list = JSON.parse(readFileSync(c.drawList, 'utf8'));
      const r = await page.evaluate(([l, m]) => window.shadelabWebgl.draw(l, m), [list, c.method]);
      if (r.depthBits !== 24) throw new Error(`the depth renderbuffer has ${r.depthBits} bits, not 24`);
      const rgba = Buffer.from(r.pixels, 'base64');
      const rgb = new Uint8Array(r.width * r.height * 3);
      // readPixels' row 0 is GL's bottom row; the file's row 0 is the top.
      for (let y = 0; y < r.height; ++y)
        for (let x = 0; x < r.width; ++x) {
          const s = 4 * ((r.height - 1 - y) * r.width + x), d = 3 * (y * r.width + x);
          rgb[d] = rgba[s];
          rgb[d + 1] = rgba[s + 1];
          rgb[d + 2] = rgba[s + 2];
        }
      writeFileAtomically(c.output, encodePngRgb(r.width, r.height, rgb));
      console.log(`drew ${c.id} ${r.width}x${r.height} ${c.method} in ${(performance.now() - t0).toFixed(0)} ms`);
    } catch (e) {
      ++failures;
      console.log(`FAIL ${c.id} ${c.method}: ${e.message.split('\n')[0]}`);
    }
  }
  if (problems.length) {
    ++failures;
    console.log(`FAIL the page reported: ${problems.join('; ')}`);
  }
} finally {
  await browser.close();
}
process.exit(failures ? 1 : 0);
