// A small PNG decoder for the node-side tests: 8-bit greyscale, grey+alpha, RGB or RGBA,
// non-interlaced (what OIIO writes for shadelab's images and what Chromium's screenshots are).
// Returns {width, height, rgba: Uint8ClampedArray} with alpha 255 where the file has none.
import { inflateSync } from 'node:zlib';

const channelsOf = { 0: 1, 2: 3, 4: 2, 6: 4 };

export function decodePng(buf) {
  if (buf.length < 8 || buf.readUInt32BE(0) !== 0x89504e47) throw new Error('not a PNG file');
  let pos = 8, width = 0, height = 0, ctype = 0;
  const idat = [];
  while (pos + 8 <= buf.length) {
    const len = buf.readUInt32BE(pos), type = buf.toString('ascii', pos + 4, pos + 8);
    const data = buf.subarray(pos + 8, pos + 8 + len);
    if (type === 'IHDR') {
      width = data.readUInt32BE(0); height = data.readUInt32BE(4); ctype = data[9];
      if (data[8] !== 8 || !(ctype in channelsOf) || data[12] !== 0)
        throw new Error(`unsupported PNG (bit depth ${data[8]}, colour type ${ctype}, interlace ${data[12]})`);
    } else if (type === 'IDAT') idat.push(data);
    else if (type === 'IEND') break;
    pos += 12 + len;
  }
  const bpp = channelsOf[ctype], stride = width * bpp;
  const raw = inflateSync(Buffer.concat(idat));
  const out = new Uint8Array(width * height * bpp);
  // Undo the per-row filters (PNG spec §9): None, Sub, Up, Average, Paeth.
  for (let y = 0; y < height; ++y) {
    const f = raw[y * (stride + 1)], src = raw.subarray(y * (stride + 1) + 1, (y + 1) * (stride + 1));
    for (let i = 0; i < stride; ++i) {
      const a = i >= bpp ? out[y * stride + i - bpp] : 0, b = y ? out[(y - 1) * stride + i] : 0;
      const c = i >= bpp && y ? out[(y - 1) * stride + i - bpp] : 0;
      let v = src[i];
      if (f === 1) v += a;
      else if (f === 2) v += b;
      else if (f === 3) v += (a + b) >> 1;
      else if (f === 4) {
        const p = a + b - c, pa = Math.abs(p - a), pb = Math.abs(p - b), pc = Math.abs(p - c);
        v += pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
      }
      out[y * stride + i] = v & 255;
    }
  }
  const rgba = new Uint8ClampedArray(width * height * 4);
  for (let k = 0; k < width * height; ++k) {
    const s = out.subarray(bpp * k, bpp * k + bpp);
    const grey = bpp <= 2;
    rgba[4 * k] = s[0];
    rgba[4 * k + 1] = grey ? s[0] : s[1];
    rgba[4 * k + 2] = grey ? s[0] : s[2];
    rgba[4 * k + 3] = bpp === 2 ? s[1] : bpp === 4 ? s[3] : 255;
  }
  return { width, height, rgba };
}
