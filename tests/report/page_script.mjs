// Runs a report page's script in node against a minimal DOM stand-in (no browser here): the
// page's embedded PNG data URIs are decoded with zlib, drawn to stub canvases, and the cursor
// readout for one pixel is printed. Usage: node page_script.mjs PAGE.html X Y ZOOM
import { readFileSync } from 'node:fs';
import { inflateSync } from 'node:zlib';

const [page, px, py, zoomArg] = process.argv.slice(2);
const html = readFileSync(page, 'utf8');
const script = html.slice(html.lastIndexOf('<script>') + 8, html.lastIndexOf('</script>'));

// 8-bit RGB / RGBA non-interlaced PNG -> {width, height, rgba}
function decodePng(buf) {
  let pos = 8, width = 0, height = 0, ctype = 0;
  const idat = [];
  while (pos < buf.length) {
    const len = buf.readUInt32BE(pos), type = buf.toString('ascii', pos + 4, pos + 8);
    const data = buf.subarray(pos + 8, pos + 8 + len);
    if (type === 'IHDR') {
      width = data.readUInt32BE(0); height = data.readUInt32BE(4); ctype = data[9];
      if (data[8] !== 8 || (ctype !== 2 && ctype !== 6) || data[12] !== 0) throw new Error('unsupported PNG');
    } else if (type === 'IDAT') idat.push(data);
    pos += 12 + len;
  }
  const bpp = ctype === 6 ? 4 : 3, stride = width * bpp;
  const raw = inflateSync(Buffer.concat(idat));
  const out = new Uint8Array(width * height * bpp);
  for (let y = 0; y < height; ++y) {
    const f = raw[y * (stride + 1)], src = raw.subarray(y * (stride + 1) + 1, (y + 1) * (stride + 1));
    for (let i = 0; i < stride; ++i) {
      const a = i >= bpp ? out[y * stride + i - bpp] : 0, b = y ? out[(y - 1) * stride + i] : 0;
      const c = i >= bpp && y ? out[(y - 1) * stride + i - bpp] : 0;
      let v = src[i];
      if (f === 1) v += a; else if (f === 2) v += b; else if (f === 3) v += (a + b) >> 1;
      else if (f === 4) { const p = a + b - c, pa = Math.abs(p - a), pb = Math.abs(p - b), pc = Math.abs(p - c);
        v += pa <= pb && pa <= pc ? a : pb <= pc ? b : c; }
      out[y * stride + i] = v & 255;
    }
  }
  const rgba = new Uint8ClampedArray(width * height * 4);
  for (let k = 0; k < width * height; ++k) {
    for (let c = 0; c < 3; ++c) rgba[4 * k + c] = out[bpp * k + c];
    rgba[4 * k + 3] = bpp === 4 ? out[bpp * k + 3] : 255;
  }
  return { width, height, rgba };
}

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
new Function(script)();
await new Promise((r) => setTimeout(r, 0));
const z = +zoomArg;
element('view').onmousemove({ clientX: (+px + 0.5) * z, clientY: (+py + 0.5) * z });
if (element('ia').style.width !== '') console.log('ia.width ' + element('ia').style.width);
console.log('clip ' + element('ib').style.clipPath);
console.log(element('readout').textContent);
