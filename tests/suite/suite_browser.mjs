// A suite run's index.html in a real browser: Debian's Chromium, headless, driven by
// playwright-core.
//
//   node suite_browser.mjs RESULTS NODE_TOOLS_DIR CHROMIUM
//
// The page is opened from file:// and must load without errors or failed requests; checked
// against RESULTS/results.csv (read here, never through the page):
//   - the results table lists every case once, with its status and diagnosis, regressions
//     first (then unexpected passes, flakes, expected failures, skips, passes);
//   - the counts table gives each status's count;
//   - every image decodes at its file's size, and each failing verdict shows the renderer's
//     image, the heatmap and the ground truth;
//   - each case that did not pass links to its section;
// and RESULTS/junit.xml must parse as XML with one testcase per case and one failure per
// regression. Prints one line per check; exits 1 when any check failed, 2 on a set-up error.
import { createRequire } from 'node:module';
import { existsSync, readFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { pathToFileURL } from 'node:url';

const [resultsDir, nodeTools, chromiumPath] = process.argv.slice(2);
if (!resultsDir || !nodeTools || !chromiumPath) {
  console.error('usage: node suite_browser.mjs RESULTS NODE_TOOLS_DIR CHROMIUM');
  process.exit(2);
}
let chromium, decodePng;
try {
  ({ chromium } = createRequire(join(resolve(nodeTools), 'package.json'))('playwright-core'));
  ({ decodePng } = await import(pathToFileURL(join(resolve(nodeTools), 'png.mjs')).href));
} catch (e) {
  console.error(`suite_browser: cannot load playwright-core from ${nodeTools}: ${e.message}`);
  process.exit(2);
}

let failures = 0;
function check(ok, what) {
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${what}`);
  if (!ok) ++failures;
  return ok;
}

const rank = { Fail: 0, Crash: 0, Timeout: 0, Missing: 0, UnexpectedPass: 1, Flake: 2, ExpectedFail: 3, Skip: 4, Pass: 5 };
const regression = (s) => rank[s] <= 1;
const csv = readFileSync(join(resultsDir, 'results.csv'), 'utf8').trim().split('\n').slice(1).map((l) => {
  const [name, status, violating, diagnosis] = l.split(',');
  return { name, status, violating, diagnosis };
});
const byName = new Map(csv.map((r) => [r.name, r]));

const browser = await chromium.launch({
  executablePath: chromiumPath,
  headless: true,
  args: ['--no-sandbox', '--disable-gpu', '--disable-background-networking', '--disable-component-update',
         '--disable-sync', '--no-first-run'],
});
const page = await (await browser.newContext({ viewport: { width: 1400, height: 1000 } })).newPage();
const problems = [];
page.on('pageerror', (e) => problems.push(`script error: ${e.message}`));
page.on('console', (m) => { if (m.type() === 'error') problems.push(`console error: ${m.text()}`); });
page.on('requestfailed', (r) => problems.push(`request failed: ${r.url().slice(-80)}`));
await page.goto(pathToFileURL(join(resultsDir, 'index.html')).href, { waitUntil: 'load' });

const rows = await page.$$eval('#results tbody tr', (trs) => trs.map((tr) => {
  const td = [...tr.querySelectorAll('td')].map((c) => c.textContent);
  return { name: td[0], status: td[1], violating: td[2], diagnosis: td[3].replace(/ \(\d+%\)$/, '') };
}));
check(rows.length === csv.length && new Set(rows.map((r) => r.name)).size === csv.length,
      `the table lists the ${csv.length} cases of results.csv once each (it has ${rows.length} rows)`);
const wrong = rows.filter((r) => { const c = byName.get(r.name); return !c || c.status !== r.status || c.diagnosis !== r.diagnosis || c.violating !== r.violating; });
check(wrong.length === 0, `each row's status, violating pixels and diagnosis are results.csv's${wrong.length ? ': not ' + wrong.map((r) => r.name).join(', ') : ''}`);
let ordered = true;
for (let i = 1; i < rows.length; ++i) if (rank[rows[i].status] < rank[rows[i - 1].status]) ordered = false;
const nRegressions = csv.filter((r) => regression(r.status)).length;
check(ordered && rows.slice(0, nRegressions).every((r) => regression(r.status)),
      `the ${nRegressions} regressions come first, then the other statuses in order (${rows.map((r) => r.status).join(' ')})`);

const counts = await page.$$eval('#counts tbody tr', (trs) => trs.map((tr) => ({ status: tr.dataset.status, n: Number(tr.querySelector('.count').textContent) })));
const want = {};
for (const r of csv) want[r.status] = (want[r.status] || 0) + 1;
const got = Object.fromEntries(counts.map((c) => [c.status, c.n]));
check(JSON.stringify(Object.keys(want).sort().map((k) => [k, want[k]])) === JSON.stringify(Object.keys(got).sort().map((k) => [k, got[k]])),
      `the counts match results.csv (${JSON.stringify(want)}; the page says ${JSON.stringify(got)})`);

const images = await page.$$eval('img', (ims) => ims.map((im) => ({ src: im.getAttribute('src'), complete: im.complete, width: im.naturalWidth, height: im.naturalHeight })));
const bad = [];
for (const im of images) {
  if (!(im.complete && im.width > 0)) { bad.push(`${im.src} does not load`); continue; }
  const f = decodePng(readFileSync(join(resultsDir, im.src)));
  if (f.width !== im.width || f.height !== im.height) bad.push(`${im.src} shows ${im.width}x${im.height}, its file is ${f.width}x${f.height}`);
}
check(images.length > 0 && bad.length === 0, `${images.length} images load at their files' sizes${bad.length ? ': ' + bad.join('; ') : ''}`);
const verdicts = csv.filter((r) => r.status === 'Fail');
const shown = await page.$$eval('section', (ss) => ss.map((s) => ({ id: s.id, images: s.querySelectorAll('img').length, text: s.textContent })));
const incomplete = verdicts.filter((r) => { const s = shown.find((x) => x.id === `case-${r.name}`); return !s || s.images !== 3 || (r.diagnosis && !s.text.includes(r.diagnosis.replace(/-/g, ' '))); });
check(incomplete.length === 0, `each of the ${verdicts.length} failed verdicts shows its image, heatmap, ground truth and diagnosis${incomplete.length ? ': not ' + incomplete.map((r) => r.name).join(', ') : ''}`);
const anchors = await page.$$eval('a[href^="#"]', (as) => as.map((a) => ({ href: a.getAttribute('href'), ok: !!document.getElementById(a.getAttribute('href').slice(1)) })));
const dangling = anchors.filter((a) => !a.ok).map((a) => a.href);
check(anchors.length === csv.filter((r) => r.status !== 'Pass' && r.status !== 'Skip').length && dangling.length === 0,
      `each case that did not pass links to its section (${anchors.length} links${dangling.length ? '; dangling: ' + dangling.join(', ') : ''})`);
check(problems.length === 0, `no errors or failed requests${problems.length ? ': ' + problems.join('; ') : ''}`);

const junit = readFileSync(join(resultsDir, 'junit.xml'), 'utf8');
const parsed = await page.evaluate((text) => {
  const doc = new DOMParser().parseFromString(text, 'application/xml');
  if (doc.querySelector('parsererror')) return { error: doc.querySelector('parsererror').textContent };
  return { cases: doc.querySelectorAll('testsuite > testcase').length, failures: doc.querySelectorAll('testcase > failure').length,
           declared: Number(doc.querySelector('testsuite').getAttribute('failures')) };
}, junit);
check(!parsed.error && parsed.cases === csv.length && parsed.failures === nRegressions && parsed.declared === nRegressions,
      `junit.xml parses, ${csv.length} testcases, ${nRegressions} failures (${JSON.stringify(parsed)})`);

await browser.close();
process.exit(failures ? 1 : 0);
