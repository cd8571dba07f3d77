// The verdicts of verify_webgl_swiftshader, and diagnostics of the refused images.
//
//   node report_webgl.mjs OUT_DIR SHADELAB NODE_TOOLS_DIR
//
// Reads OUT_DIR/cases.json and verify's JSON of each case (OUT_DIR/verify/ID.json) and prints
// one line per image: scene, size, method, violating pixels, max excess in 8-bit steps; for a
// refused image its worst pixels (pixel, channel, value, admitted range, excess); then a
// summary. Heatmaps of conformant images are removed (those of refused ones are the evidence).
//
// Diagnostics, not part of the verdict: each refused case is also rendered by shadelab's own
// rasterizer at GL's minimum precision (`render --subpixel-bits 4 --eval direct`), and the
// pixels where it and SwiftShader differ by more than one 8-bit step are counted and listed;
// `inspect --pixel` at the worst pixels is written beside (OUT_DIR/diagnostics/).
// Exits 0 when every image has zero violating pixels, 1 otherwise (or when a verdict is missing).
import { existsSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { spawnSync } from 'node:child_process';
import { join, resolve } from 'node:path';
import { pathToFileURL } from 'node:url';

const [out, shadelab, nodeTools] = process.argv.slice(2);
if (!out || !shadelab || !nodeTools) {
  console.error('usage: node report_webgl.mjs OUT_DIR SHADELAB NODE_TOOLS_DIR');
  process.exit(2);
}
const { decodePng } = await import(pathToFileURL(join(resolve(nodeTools), 'png.mjs')).href);
const cases = JSON.parse(readFileSync(join(out, 'cases.json'), 'utf8')).cases;
const channelIndex = { R: 0, G: 1, B: 2 };

let refused = 0, missing = 0, violatingTotal = 0, pixelsTotal = 0;
const failing = [];
const byMethod = {};
for (const c of cases) {
  const jsonFile = join(out, 'verify', `${c.id}.json`);
  const m = (byMethod[c.method] ??= { images: 0, refused: 0 });
  ++m.images;
  if (!existsSync(jsonFile)) {
    ++missing;
    console.log(`${c.name} ${c.size} ${c.method}: NO VERDICT (verify wrote no JSON; see verify.log)`);
    continue;
  }
  const v = JSON.parse(readFileSync(jsonFile, 'utf8'));
  pixelsTotal += v.pixels;
  violatingTotal += v.violating;
  const line = `${c.name} ${c.size} ${c.method}: ${v.violating} violating pixels, max excess ${v.max_excess_steps.toFixed(2)} steps`;
  if (v.violating === 0) {
    console.log(`ok   ${line}`);
    rmSync(join(out, 'heatmaps', `${c.id}.png`), { force: true });
    continue;
  }
  ++refused;
  ++m.refused;
  console.log(`FAIL ${line}`);
  for (const w of v.worst)
    console.log(`       pixel (${w.x}, ${w.y}) ${w.channel}: value ${Math.round(w.value_code)}, admitted ` +
                `[${w.admitted[0]}, ${w.admitted[1]}], excess ${w.excess_steps.toFixed(2)}`);
  failing.push({ c, v });
}
console.log(`summary: ${cases.length} images (${Object.entries(byMethod).map(([k, m]) =>
  `${m.images} ${k}, ${m.refused} refused`).join('; ')}); ${refused} refused, ${missing} without a verdict; ` +
  `${violatingTotal} violating pixels of ${pixelsTotal}`);

// ---- diagnostics (not the verdict) ----
const pixel = (im, x, y) => [0, 1, 2].map((k) => im.rgba[4 * (y * im.width + x) + k]);
for (const { c, v } of failing) {
  const [W, H] = c.size.split('x').map(Number);
  const base = join(out, 'diagnostics', c.id);
  const r = spawnSync(shadelab, ['render', c.scene, '--method', c.method, '--size', c.size, '--subpixel-bits', '4',
                                 '--eval', 'direct', '--threads', '2', '-o', `${base}-shadelab-4bit.png`], { encoding: 'utf8' });
  if (r.status !== 0) {
    console.log(`diagnostic ${c.id}: shadelab render failed: ${(r.stderr || '').trim()}`);
    continue;
  }
  const ours = decodePng(readFileSync(`${base}-shadelab-4bit.png`));
  const theirs = decodePng(readFileSync(c.output));
  const differing = [];
  for (let y = 0; y < H; ++y)
    for (let x = 0; x < W; ++x) {
      const a = pixel(ours, x, y), b = pixel(theirs, x, y);
      const d = Math.max(...a.map((q, k) => Math.abs(q - b[k])));
      if (d > 1) differing.push({ x, y, d, a, b });
    }
  differing.sort((p, q) => q.d - p.d || p.y - q.y || p.x - q.x);
  console.log(`diagnostic ${c.id}: shadelab (4 subpixel bits, direct) and SwiftShader differ by more than 1/255 ` +
              `on ${differing.length} of ${W * H} pixels` +
              (differing.length ? `; largest: ${differing.slice(0, 6).map((p) =>
                `(${p.x}, ${p.y}) ${p.d} [shadelab ${p.a.join(',')} SwiftShader ${p.b.join(',')}]`).join(', ')}` : ''));
  for (const w of v.worst.slice(0, 3)) {
    const s = pixel(ours, w.x, w.y), t = pixel(theirs, w.x, w.y);
    console.log(`  at violating pixel (${w.x}, ${w.y}) ${w.channel}: SwiftShader ${t[channelIndex[w.channel]]}, ` +
                `shadelab 4-bit ${s[channelIndex[w.channel]]}, admitted [${w.admitted[0]}, ${w.admitted[1]}]`);
    const probe = spawnSync(shadelab, ['inspect', c.scene, '--size', c.size, '--method', c.method, '--subpixel-bits',
                                       '4', '--eval', 'direct', '--pixel', `${w.x},${w.y}`], { encoding: 'utf8' });
    writeFileSync(`${base}-pixel-${w.x}-${w.y}.txt`, (probe.stdout || '') + (probe.stderr || ''));
  }
}
process.exit(refused || missing ? 1 : 0);
