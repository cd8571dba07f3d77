// Runs the report's page script (src/analysis/report/assets/report.js) in node against a
// minimal DOM stand-in (no browser here), with the data of one scene page: the page's embedded
// PNG data URIs are decoded (tests/node/png.mjs), drawn to stub canvases, and the cursor
// readout for one pixel is printed. The page must embed the asset file as it is (its second
// script, after the data script). tests/browser/ runs the same page in Chromium.
// Usage: node page_script.mjs PAGE.html X Y ZOOM
import { readFileSync } from 'node:fs';
import { decodePng } from '../node/png.mjs';

const [page, px, py, zoomArg] = process.argv.slice(2);
const html = readFileSync(page, 'utf8');
const asset = new URL('../../src/analysis/report/assets/report.js', import.meta.url);
const script = readFileSync(asset, 'utf8');
// The page's scripts: its data (W, H, IMAGES), then the page script.
const scripts = [...html.matchAll(/<script>([\s\S]*?)<\/script>/g)].map((m) => m[1]);
if (scripts.length !== 2 || scripts[1].trim() !== script.trim()) {
  console.error(`${page}: want a data script and then ${asset.pathname} verbatim, found ${scripts.length} script(s)`);
  process.exit(1);
}
const data = scripts[0];

const elements = {};
const element = (id) => (elements[id] ??= { id, style: {}, value: '', textContent: '',
  getBoundingClientRect: () => ({ left: 0, top: 0 }) });
element('a').value = 'truth';
element('b').value = 'flat';
element('wipe').value = '50';
element('zoom').value = zoomArg;
globalThis.document = {
  getElementById: element,
  createElement: () => {
    let drawn = null;
    return { width: 0, height: 0, toDataURL: () => 'data:cropped',
      getContext: () => ({
        drawImage: (im) => { drawn = im.decoded; },
        getImageData: (x0, y0, w, h) => {
          const data = new Uint8ClampedArray(w * h * 4);
          for (let y = 0; y < h; ++y)
            for (let x = 0; x < w; ++x)
              for (let c = 0; c < 4; ++c) data[4 * (y * w + x) + c] = drawn.rgba[4 * ((y0 + y) * drawn.width + x0 + x) + c];
          return { data };
        } }) };
  } };
globalThis.Image = class {
  set src(uri) {
    if (!uri.startsWith('data:image/png;base64,')) return;
    this.decoded = decodePng(Buffer.from(uri.slice(22), 'base64'));
    this.naturalWidth = this.decoded.width; this.naturalHeight = this.decoded.height;
    queueMicrotask(() => this.onload());
  }
};
new Function(data + '\n' + script)();
await new Promise((r) => setTimeout(r, 0));
const z = +zoomArg;
element('view').onmousemove({ clientX: (+px + 0.5) * z, clientY: (+py + 0.5) * z });
if (element('ia').style.width !== '') console.log('ia.width ' + element('ia').style.width);
console.log('clip ' + element('ib').style.clipPath);
console.log(element('readout').textContent);
