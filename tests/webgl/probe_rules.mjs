// Measures how SwiftShader rasterizes, with geometry placed exactly in window coordinates (an
// orthographic projection that maps eye x, y onto window x, y), through the WebGL 2 page:
//
//   1. vertex snapping and edge ownership: an edge through a pixel centre moved by 1/256 px
//      steps; where coverage flips gives the snapping (GL 2.1 §3.5.1, SUBPIXEL_BITS) and which
//      edges own the samples on them (left/right, bottom/top in GL's y-up window coordinates);
//   2. shared edges (§3.5.1: a sample on an edge shared by two triangles belongs to exactly
//      one): jittered triangle meshes, inside the viewport and across all four of its sides,
//      drawn with the page's 'coverage' method; every sample inside the mesh must count 1;
//   3. clipping against the viewport's sides (§2.12: primitives are clipped to the clip volume,
//      -w <= x, y <= w): a triangle whose far vertex moves along its edge's line outside the
//      viewport; if the sample coverage near the border depends on where that vertex lies, the
//      edge is snapped from the outside vertex (no x/y clipping); if not, from the clipped one.
//
//   node probe_rules.mjs NODE_TOOLS_DIR CHROMIUM
//
// Prints what it measured; exits 1 when a GL rule is broken (a double hit or a crack), 2 on a
// set-up error. Diagnostics for verify_webgl_swiftshader, not part of its verdict.
import { createRequire } from 'node:module';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const here = dirname(fileURLToPath(import.meta.url));
const [nodeTools, chromiumPath] = process.argv.slice(2);
if (!nodeTools || !chromiumPath) {
  console.error('usage: node probe_rules.mjs NODE_TOOLS_DIR CHROMIUM');
  process.exit(2);
}
const { chromium } = createRequire(join(resolve(nodeTools), 'package.json'))('playwright-core');
const args = ['--use-angle=swiftshader', '--use-gl=angle', '--enable-unsafe-swiftshader', '--no-sandbox',
              '--disable-background-networking', '--disable-component-update', '--disable-sync', '--no-first-run'];

const f32 = (a) => Buffer.from(new Float32Array(a).buffer).toString('base64');
const identity = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];
const white = { ambient: [0, 0, 0, 1], diffuse: [1, 1, 1, 1], specular: [0, 0, 0, 1], emission: [0, 0, 0, 1], shininess: 0 };
// Triangles [[x, y] x 3] in window coordinates of a W x H viewport (W, H powers of two keep the
// mapping exact in float), unlit white, double-sided.
function drawList(W, H, triangles) {
  const positions = [], colors = [], normals = [];
  for (const t of triangles)
    for (const [x, y] of t) {
      positions.push(x, y, -0.5);
      normals.push(0, 0, 1);
      colors.push(1, 1, 1, 1);
    }
  return {
    format: 'shadelab-webgl-drawlist', version: 1, width: W, height: H, eyeFromWorld: identity,
    clipFromEye: [2 / W, 0, 0, 0, 0, 2 / H, 0, 0, 0, 0, -2, 0, -1, -1, -1, 1],
    state: { lighting: false, lightModelAmbient: [0, 0, 0, 1], localViewer: false, twoSide: false, specular: 'blinn',
             normalize: true, background: [0, 0, 0],
             fog: { mode: 'none', distance: 'eye_plane', color: [0, 0, 0], start: 0, end: 1, density: 1, near: 0, far: 1,
                    nearScale: 1, farScale: 0 } },
    lights: [],
    meshes: [{ name: 'probe', modelview: identity, doubleSided: true, front: white, back: white,
               colorMaterial: { front: 'none', back: 'none' }, triangleCount: triangles.length,
               vertexCount: positions.length / 3, positions: f32(positions), normals: f32(normals), colors: f32(colors) }],
  };
}

const browser = await chromium.launch({ executablePath: chromiumPath, headless: true, args });
let broken = 0;
try {
  const page = await browser.newPage();
  await page.goto(pathToFileURL(join(here, 'fixed_function.html')).href, { waitUntil: 'load' });
  const info = await page.evaluate(() => window.shadelabWebgl.info());
  if (!/swiftshader/i.test(info.unmaskedRenderer || '')) {
    console.error(`probe_rules: not SwiftShader: ${info.unmaskedRenderer}`);
    process.exit(2);
  }
  // Red of every pixel, GL rows (row 0 at the bottom).
  const red = async (W, H, triangles, method) => {
    const r = await page.evaluate(([l, m]) => window.shadelabWebgl.draw(l, m), [drawList(W, H, triangles), method]);
    const b = Buffer.from(r.pixels, 'base64');
    return (x, y) => b[4 * (y * W + x)];
  };

  // 1. Snapping and ownership: the sample (10.5, 32.5) or (32.5, 10.5) against an edge at
  // 10.5 + k/256.
  const flips = {};
  const edges = {
    left: (a) => [[a, -8], [40, 32], [a, 72]],
    right: (a) => [[a, 72], [-20, 32], [a, -8]],
    bottom: (a) => [[-8, a], [72, a], [32, 50]],
    top: (a) => [[72, a], [-8, a], [32, -30]],
  };
  for (const [name, tri] of Object.entries(edges)) {
    const covered = [];
    for (let k = -24; k <= 24; ++k) {
      const px = await red(64, 64, [tri(10.5 + k / 256)], 'gouraud');
      covered.push([k, (name === 'left' || name === 'right' ? px(10, 32) : px(32, 10)) > 0]);
    }
    const owned = covered.filter(([k]) => Math.abs(k) < 8).map(([, c]) => c);
    flips[name] = { owns: owned.every((c) => c), never: owned.every((c) => !c),
                    list: covered.filter(([, c], i) => i > 0 && c !== covered[i - 1][1]).map(([k]) => k) };
  }
  for (const [name, f] of Object.entries(flips))
    console.log(`snapping/ownership: a ${name} edge at sample + k/256 px: coverage flips at k = ${f.list.join(', ')}; ` +
                `samples on it (|k| < 8, snapped onto the sample) ${f.owns ? 'belong to it' : f.never ? 'do not belong to it' : 'vary'}`);

  // 2. Shared edges: an n x n grid of jittered cells, each split by a random diagonal, whose
  // outer vertices stay on the rectangle [x0, x1] x [y0, y1].
  let seed = 12345;
  const random = () => ((seed = (1103515245 * seed + 12345) % 2147483648) / 2147483648);
  const mesh = (x0, y0, x1, y1, n, jitter, grid) => {
    const at = [];
    for (let j = 0; j <= n; ++j)
      for (let i = 0; i <= n; ++i) {
        let x = x0 + ((x1 - x0) * i) / n, y = y0 + ((y1 - y0) * j) / n;
        if (i > 0 && i < n) x += jitter * (random() - 0.5) * ((x1 - x0) / n);
        if (j > 0 && j < n) y += jitter * (random() - 0.5) * ((y1 - y0) / n);
        if (grid) [x, y] = [Math.round(x * grid) / grid, Math.round(y * grid) / grid];
        at.push([x, y]);
      }
    const v = (i, j) => at[j * (n + 1) + i], tris = [];
    for (let j = 0; j < n; ++j)
      for (let i = 0; i < n; ++i)
        if (random() < 0.5) tris.push([v(i, j), v(i + 1, j), v(i + 1, j + 1)], [v(i, j), v(i + 1, j + 1), v(i, j + 1)]);
        else tris.push([v(i, j), v(i + 1, j), v(i, j + 1)], [v(i + 1, j), v(i + 1, j + 1), v(i, j + 1)]);
    return tris;
  };
  const cases = [];
  for (let r = 0; r < 6; ++r) {
    // Vertices anywhere (float), on the 1/16 grid, and on pixel centres (edges through samples).
    for (const [grid, what] of [[0, 'anywhere'], [16, 'on the 1/16 grid'], [2, 'on half pixels']])
      cases.push({ what: `inside, vertices ${what}`, W: 64, H: 64, rect: [4.25, 4.25, 59.75, 59.75], n: 9, grid });
    cases.push({ what: 'across all four sides', W: 64, H: 64, rect: [-23.37, -17.81, 85.13, 91.59], n: 13, grid: 0 });
    cases.push({ what: 'across all four sides, far outside', W: 64, H: 64, rect: [-3000.3, -2500.7, 2800.1, 3100.9], n: 7, grid: 0 });
  }
  const totals = {};
  for (const c of cases) {
    const [x0, y0, x1, y1] = c.rect;
    const px = await red(c.W, c.H, mesh(x0, y0, x1, y1, c.n, 0.6, c.grid), 'coverage');
    const t = (totals[c.what] ??= { samples: 0, doubles: [], cracks: [] });
    for (let y = 0; y < c.H; ++y)
      for (let x = 0; x < c.W; ++x) {
        const sx = x + 0.5, sy = y + 0.5;
        if (!(sx > x0 + 0.01 && sx < x1 - 0.01 && sy > y0 + 0.01 && sy < y1 - 0.01)) continue;
        ++t.samples;
        const n = px(x, y);
        if (n > 1) t.doubles.push(`(${x}, ${y}) x${n}`);
        if (n === 0) t.cracks.push(`(${x}, ${y})`);
      }
  }
  for (const [what, t] of Object.entries(totals)) {
    const ok = !t.doubles.length && !t.cracks.length;
    if (!ok) ++broken;
    console.log(`shared edges (GL 2.1 §3.5.1), meshes ${what}: ${t.samples} samples inside, ` +
                `${t.doubles.length} hit twice or more${t.doubles.length ? ' ' + t.doubles.slice(0, 8).join(' ') : ''}, ` +
                `${t.cracks.length} not hit${t.cracks.length ? ' ' + t.cracks.slice(0, 8).join(' ') : ''} (GL rows)` +
                (ok ? '' : ': VIOLATION'));
  }

  // 3. Clipping at the viewport's left side: the edge from B = (8.284536, 117.835353) towards
  // A = (-9.373711, 112.537879) (a floor triangle of an oracle scene at 511x384, placed here at
  // 512x384), A moved along the line to s times as far outside. The sample (0.5, 115.5) lies
  // 0.02 px outside the edge when A and B are snapped to 1/16 as they are, inside when the
  // edge is cut at x = 0 and the cut is snapped. Coverage that does not change with s means
  // the edge is drawn from the clipped vertex.
  const A = [-9.373711, 112.537879], B = [8.284536, 117.835353], C = [28.88582, 117.835353];
  const seen = [];
  for (const s of [1, 1.5, 2, 4, 16, 128]) {
    const As = [B[0] + s * (A[0] - B[0]), B[1] + s * (A[1] - B[1])];
    const px = await red(512, 384, [[As, C, B]], 'gouraud');
    seen.push(`s=${s}: A=(${As[0].toFixed(3)}, ${As[1].toFixed(3)}) sample (0.5, 115.5) ${px(0, 115) ? 'covered' : 'not covered'}`);
  }
  console.log(`clipping at x = -w (GL 2.1 §2.12): ${seen.join('; ')}`);
} finally {
  await browser.close();
}
process.exit(broken ? 1 : 0);
