// The scene page's interactive comparison: a wipe between two selected images, a nearest-pixel
// zoom, and a readout of every image's 8-bit values under the cursor. Embedded into each scene
// page at build time (report_assets.h), after a script that defines the page's data:
//   W, H     the image size in pixels;
//   IMAGES   id -> PNG data: URI, for every image and heatmap ("<id>-error") of the page.
// It expects the page's elements: selects #a and #b, range #wipe, number #zoom, #view holding
// images #ia and #ib and #wipeLine, #nameA, #nameB and #readout. tests/report/page_script.mjs
// runs it in node, tests/browser/report_browser.mjs in Chromium.
const sel = (id) => document.getElementById(id);
const pix = {};
function loadPixels(name) {
  const im = new Image();
  im.onload = () => {
    const c = document.createElement('canvas');
    c.width = W; c.height = H;
    const g = c.getContext('2d');
    g.drawImage(im, 0, 0);
    pix[name] = g.getImageData(0, 0, W, H).data;
    // Heatmaps carry a legend below the map: the wipe shows the W x H map only.
    if (im.naturalWidth !== W || im.naturalHeight !== H) { IMAGES[name] = c.toDataURL(); choose(); }
  };
  im.src = IMAGES[name];
}
// Nearest pixels need the images on whole device pixels: text above the view can leave it at a
// fractional position, where the browser would repeat one row and drop another.
function snapToDevicePixels() {
  const v = sel('view'), d = globalThis.devicePixelRatio || 1;
  v.style.marginTop = v.style.marginLeft = '0px';
  const r = v.getBoundingClientRect();
  const top = r.top + (globalThis.scrollY || 0), left = r.left + (globalThis.scrollX || 0);
  v.style.marginTop = (Math.ceil(top * d) / d - top) + 'px';
  v.style.marginLeft = (Math.ceil(left * d) / d - left) + 'px';
}
function layout() {
  snapToDevicePixels();
  const z = Math.max(1, Math.min(32, +sel('zoom').value || 1));
  for (const id of ['ia', 'ib']) { sel(id).style.width = (W * z) + 'px'; sel(id).style.height = (H * z) + 'px'; }
  const w = +sel('wipe').value;
  sel('ib').style.clipPath = 'inset(0 0 0 ' + w + '%)';
  sel('wipeLine').style.left = (W * z * w / 100) + 'px';
}
function choose() {
  sel('ia').src = IMAGES[sel('a').value];
  sel('ib').src = IMAGES[sel('b').value];
  sel('nameA').textContent = sel('a').value;
  sel('nameB').textContent = sel('b').value;
}
function readout(ev) {
  const z = Math.max(1, Math.min(32, +sel('zoom').value || 1));
  // The left image's box, not the view's: the view's border would shift every pixel by one.
  const r = sel('ia').getBoundingClientRect();
  const x = Math.floor((ev.clientX - r.left) / z), y = Math.floor((ev.clientY - r.top) / z);
  if (x < 0 || y < 0 || x >= W || y >= H) return;
  let t = 'pixel (' + x + ', ' + y + ') from the top left, 8-bit values / 255\n';
  for (const name of Object.keys(IMAGES)) {
    const d = pix[name];
    if (!d) continue;
    const i = 4 * (y * W + x);
    const v = [d[i], d[i + 1], d[i + 2]].map((c) => (c / 255).toFixed(3));
    t += name.padEnd(27) + ' ' + v.join('  ') + '\n';
  }
  sel('readout').textContent = t;
}
for (const name of Object.keys(IMAGES)) loadPixels(name);
sel('a').onchange = sel('b').onchange = choose;
sel('wipe').oninput = sel('zoom').oninput = layout;
sel('view').onmousemove = readout;
globalThis.onresize = layout;
choose(); layout();
