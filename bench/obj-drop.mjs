// `node bench/obj-drop.mjs FILE [--reps N]`: the browser row of OBJ in (issue 16 item 1,
// docs/building.md#build-obj-worker). Opens the optimised static build (dist/, `npm run build`) in
// headless Chromium at #/surfaces with one cotan panel, opens FILE in the file input and times, from
// the input's change event (the moment a person has chosen the file): the first frame with the new
// mesh (the canvas's render-vertex count is the file's and a frame was drawn after), the mesh report
// in the info panel, and the progress bar gone (the flow set up); and, from the lab's user-timing
// marks, when the parsed arrays arrived from the worker and when every view had the mesh. Beside them the longest main-thread
// task in that time (Long Tasks API): the page stays responsive while the worker parses.
// A timing row, not a test: it prints JSON lines that scripts/bench.mjs puts in a table.
import { statSync } from 'node:fs';
import { basename } from 'node:path';
import { CHROMIUM_ARGS } from '../scripts/chromium-args.mjs';
import { CHROMIUM } from '../scripts/lib.mjs';
import { startStaticServer } from '../scripts/serve-static.mjs';

const [file, ...rest] = process.argv.slice(2);
const repsAt = rest.indexOf('--reps');
const reps = repsAt >= 0 ? Math.max(1, Number(rest[repsAt + 1]) || 3) : 3;
const median = (xs) => [...xs].sort((a, b) => a - b)[xs.length >> 1];

/** Installs the recorders before the file is chosen: the file's vertex count and name. */
function record([vertices, name]) {
  const w = window;
  const t = (w.__drop = { change: 0, frame: 0, info: 0, flows: 0, longest: 0 });
  new PerformanceObserver((l) => l.getEntries().forEach((e) => t.change && (t.longest = Math.max(t.longest, e.duration)))).observe({ type: 'longtask' });
  const input = document.querySelector('#lab-surfaces input[type=file]');
  input.addEventListener('change', () => (t.change = performance.now()), { capture: true });
  const canvas = document.querySelector('#surface-viewport canvas');
  new MutationObserver(() => {
    if (!t.frame && t.change && canvas.dataset.renderVertices === String(vertices)) {
      const n = canvas.dataset.frames;
      // the first frame drawn with the new vertex count: this change or the next frame count
      const seen = () => (canvas.dataset.frames !== n ? (t.frame = performance.now()) : requestAnimationFrame(seen));
      seen();
    }
  }).observe(canvas, { attributes: true });
  const lab = document.getElementById('lab-surfaces');
  const bar = lab.querySelector('.load-progress');
  new MutationObserver(() => {
    if (!t.change || lab.dataset.mesh !== name) return; // the file's mesh, not the example's before it
    if (!t.info && lab.dataset.meshInfo === 'ready') t.info = performance.now();
    if (!t.flows && bar.hidden) t.flows = performance.now();
  }).observe(lab, { attributes: true, subtree: true, attributeFilter: ['data-mesh', 'data-mesh-info', 'hidden'] });
}

async function once(browser, url, vertices) {
  const context = await browser.newContext({ viewport: { width: 1000, height: 700 } });
  const page = await context.newPage();
  await page.goto(`${url}#/surfaces?ops=cotan&mesh=noisy-torus`);
  await page.waitForSelector('#surface-viewport[data-ready="true"]', { state: 'attached', timeout: 120_000 });
  await page.evaluate(record, [vertices, basename(file)]);
  await page.locator('#lab-surfaces input[type=file]').setInputFiles(file);
  await page.waitForFunction(() => window.__drop.flows > 0 && window.__drop.info > 0, undefined, { timeout: 300_000, polling: 100 });
  const t = await page.evaluate(() => {
    const mark = (n) => performance.getEntriesByName(n).at(-1)?.startTime ?? NaN;
    return { ...window.__drop, parsed: mark('decflow:obj-parsed'), drawn: mark('decflow:mesh-drawn') };
  });
  await context.close();
  const since = (k) => t[k] - t.change;
  return { parsed: since('parsed'), drawn: since('drawn'), frame: since('frame'), info: since('info'), flows: since('flows'), longest: t.longest };
}

const vertices = Number(process.env.DECFLOW_DROP_VERTICES ?? 1_000_000);
const { chromium } = await import('@playwright/test');
const browser = await chromium.launch({ executablePath: CHROMIUM, args: CHROMIUM_ARGS });
// DECFLOW_DROP_URL: time a server already running instead (e.g. `npm start`'s dev server)
const server = process.env.DECFLOW_DROP_URL ? undefined : await startStaticServer({ port: 0 });
const url = process.env.DECFLOW_DROP_URL ?? `http://127.0.0.1:${server.address().port}/`;
const runs = [];
try {
  for (let i = 0; i < reps; i++) runs.push(await once(browser, url, vertices));
} finally {
  await browser.close();
  server?.close();
}
const mb = (statSync(file).size / 1e6).toFixed(0);
const row = (name, key) => ({ name: `browser: ${name} (${mb} MB OBJ, ${vertices} V)`, median_ms: median(runs.map((r) => r[key])), runs: runs.map((r) => Math.round(r[key])) });
for (const r of [row('choose file → parsed (worker done, arrays here)', 'parsed'), row('choose file → mesh in every view (upload done)', 'drawn'), row('choose file → first frame', 'frame'), row('choose file → mesh report', 'info'), row('choose file → flow set up', 'flows'), row('longest main-thread task', 'longest')])
  console.log(JSON.stringify(r));
