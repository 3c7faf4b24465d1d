// Embedding: the library build's custom elements on plain static pages (only the built module),
// attribute changes, a long page with six elements, a copy of the library under another path,
// no renderer wasm on a curves-only page, and the app's Embed snippet reproducing the view.
import { cpSync, mkdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { expect, test, type Locator, type Page } from '@playwright/test';
import { COPY_PATH } from '../../scripts/serve-static.mjs';
import { pixelDiff, pixelStats } from './pixels';

const ROOT = join(import.meta.dirname, '..', '..');

const curveStep = (host: Locator, flow: string) => host.locator(`[data-panel="${flow}"]`).getAttribute('data-step').then(Number);
const curveMetric = (host: Locator, flow: string, m: string) =>
  host.locator(`[data-panel="${flow}"] [data-metric="${m}"]`).getAttribute('data-value').then(Number);
const surfaceSteps = (host: Locator) => host.locator('.flow-panel').first().getAttribute('data-steps').then((v) => Number(v ?? 0));

async function ready(host: Locator) {
  await expect(host).toHaveAttribute('data-ready', 'true', { timeout: 30_000 });
}

async function surfaceCanvas(host: Locator) {
  const canvas = host.locator('.flow-panel .viewport canvas').first();
  await expect.poll(async () => Number(await canvas.getAttribute('data-frames')), { timeout: 30_000 }).toBeGreaterThan(0);
  return canvas;
}

test('two elements on a static page render, animate, and follow attribute changes', async ({ page }) => {
  await page.goto('/embed-pages/two.html');
  const curve = page.locator('#c'), surface = page.locator('#s');
  await ready(curve);
  await ready(surface);
  await expect(curve.locator('.curve-panel:not(.draw-panel)')).toHaveCount(2);
  await expect(curve.locator('.curve-toolbar')).toBeHidden();
  await expect(curve.locator('.curve-plots').first()).toBeHidden();
  await expect(surface.locator('.flow-panel')).toHaveCount(2);
  const cview = curve.locator('[data-panel="isometric-closed"] canvas');
  const sview = await surfaceCanvas(surface);
  expect(pixelStats(await cview.screenshot()).covered).toBeGreaterThan(0.005);
  expect(pixelStats(await sview.screenshot()).covered).toBeGreaterThan(0.05);

  // Both animate.
  await expect.poll(() => curveStep(curve, 'positions'), { timeout: 20_000 }).toBeGreaterThan(40);
  await expect.poll(() => surfaceSteps(surface), { timeout: 30_000 }).toBeGreaterThan(2);
  await expect(curve).toHaveAttribute('data-playing', 'true');

  // Attributes pass through: a new preset, one flow, a point count.
  await curve.evaluate((el) => el.removeAttribute('autoplay'));
  await curve.evaluate((el: HTMLElement & { updated?: Promise<void> }) => el.updated);
  await expect(curve).toHaveAttribute('data-playing', 'false');
  const before = await cview.screenshot();
  const energyStar = await curveMetric(curve, 'isometric-closed', 'energy');
  await curve.evaluate((el) => el.setAttribute('preset', 'ellipse'));
  await expect.poll(() => curveMetric(curve, 'isometric-closed', 'energy')).not.toBe(energyStar);
  expect(await curveStep(curve, 'isometric-closed')).toBe(0);
  expect(pixelDiff(before, await cview.screenshot())).toBeGreaterThan(0.003);
  await curve.evaluate((el) => el.setAttribute('flows', 'isometric'));
  await expect(curve.locator('.curve-panel:not(.draw-panel)')).toHaveCount(1);
  await expect(curve.locator('[data-panel="isometric"]')).toBeVisible();
  await curve.evaluate((el) => el.setAttribute('controls', ''));
  await expect(curve.locator('#curve-preset')).toHaveValue('ellipse');
  await curve.evaluate((el) => el.setAttribute('step', '0.6'));
  await expect(curve.locator('#curve-iso-tau-value')).toHaveText('0.60');

  // The surface: another example and colour map.
  await surface.evaluate((el) => el.setAttribute('example', 'torus'));
  await expect(surface.locator('[data-info="betti"]')).toHaveText('1 2 1', { timeout: 30_000 });
  await ready(surface);
  const torus = await surfaceCanvas(surface);
  expect(pixelStats(await torus.screenshot()).covered).toBeGreaterThan(0.05);
  await surface.evaluate((el) => el.setAttribute('operators', 'cotan'));
  await expect(surface.locator('.flow-panel')).toHaveCount(1);
  await expect(surface.locator('.flow-panel select.panel-laplacian')).toHaveValue('cotan');
});

test('six elements on a long page: offscreen ones pause, no long task over 200 ms', async ({ page }) => {
  await page.addInitScript(() => {
    const w = window as unknown as { longTasks: number[] };
    w.longTasks = [];
    new PerformanceObserver((list) => list.getEntries().forEach((e) => w.longTasks.push(e.duration))).observe({ type: 'longtask', buffered: true });
  });
  await page.goto('/embed-pages/six.html');
  const ids = ['e1', 'e2', 'e3', 'e4', 'e5', 'e6'];
  for (const id of ids) await ready(page.locator(`#${id}`));
  const first = page.locator('#e1'), last = page.locator('#e6');
  await expect.poll(() => curveStep(first, 'positions'), { timeout: 20_000 }).toBeGreaterThan(10);
  await expect(last).toHaveAttribute('data-visible', 'false');
  const lastStep = await curveStep(last, 'positions');
  await page.evaluate(() => ((window as unknown as { longTasks: number[] }).longTasks = []));

  // Scroll down the page in steps, like a reader.
  const height = await page.evaluate(() => document.body.scrollHeight);
  for (let y = 0; y <= height; y += 350) {
    await page.evaluate((y) => window.scrollTo(0, y), y);
    await page.waitForTimeout(150);
  }
  await expect(last).toHaveAttribute('data-visible', 'true');
  await expect.poll(() => curveStep(last, 'positions'), { timeout: 20_000 }).toBeGreaterThan(lastStep + 10);
  // The first is now far above: it stops.
  await expect(first).toHaveAttribute('data-visible', 'false');
  const frozen = await curveStep(first, 'positions');
  await page.waitForTimeout(800);
  expect(await curveStep(first, 'positions')).toBe(frozen);
  const long = await page.evaluate(() => (window as unknown as { longTasks: number[] }).longTasks);
  expect(Math.max(0, ...long), `long tasks: ${long.map((d) => d.toFixed(0)).join(', ')}`).toBeLessThan(200);
  // Back up: the first resumes.
  await page.evaluate(() => window.scrollTo(0, 0));
  await expect.poll(() => curveStep(first, 'positions'), { timeout: 20_000 }).toBeGreaterThan(frozen);
});

test('a curves-only page loads the kernels wasm once and never the renderer', async ({ page }) => {
  const urls: string[] = [];
  page.on('request', (r) => urls.push(new URL(r.url()).pathname));
  await page.goto('/embed-pages/curve-only.html');
  await ready(page.locator('#a'));
  await ready(page.locator('#b'));
  await expect.poll(() => curveStep(page.locator('#b'), 'isometric-closed')).toBeGreaterThan(20);
  expect(urls.filter((u) => /decflow_wasm_bg.*\.wasm$/.test(u))).toHaveLength(1);
  expect(urls.filter((u) => /decflow_render/.test(u))).toEqual([]);
  expect(urls.filter((u) => /\/chunks\/lab-/.test(u))).toEqual([]);
  // The inline points made a curve of the requested size: n = 64 points, read back through the
  // element's own JSON export once its controls are on; the five given points span [−1, 1]².
  const b = page.locator('#b');
  await expect(b).not.toHaveAttribute('data-ready', 'error');
  await b.evaluate((el) => el.setAttribute('controls', ''));
  await expect(b.locator('#curve-n')).toHaveValue('64');
  const [json] = await Promise.all([page.waitForEvent('download'), b.locator('#curve-export-json').click()]);
  const j = JSON.parse(readFileSync((await json.path())!, 'utf8'));
  const pts: [number, number][] = j.panels['isometric-closed'].points;
  expect(pts).toHaveLength(64);
  expect(j.initial.points).toHaveLength(64);
  const span = (c: 0 | 1) => Math.max(...j.initial.points.map((p: number[]) => p[c])) - Math.min(...j.initial.points.map((p: number[]) => p[c]));
  expect(span(0) / span(1)).toBeCloseTo(1, 1);
});

test('the library works when copied to another folder and served under another sub-path', async ({ page }) => {
  const copy = join(ROOT, 'test-results', 'lib-copy');
  rmSync(copy, { recursive: true, force: true });
  mkdirSync(join(copy, 'figures'), { recursive: true });
  cpSync(join(ROOT, 'dist-lib'), join(copy, 'vendor', 'decflow'), { recursive: true });
  writeFileSync(join(copy, 'figures', 'cube.obj'), 'v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n' +
    'f 1 4 3\nf 1 3 2\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\nf 2 3 7\nf 2 7 6\nf 3 4 8\nf 3 8 7\nf 4 1 5\nf 4 5 8\n');
  writeFileSync(join(copy, 'figures', 'page.html'), `<!doctype html><meta charset="utf-8"><link rel="icon" href="data:,">
<script type="module" src="../vendor/decflow/decflow.js"></script>
<decflow-curve id="c" preset="star" n="64" autoplay></decflow-curve>
<decflow-surface id="s" src="cube.obj" operators="cotan" controls></decflow-surface>`);
  const urls: string[] = [];
  page.on('request', (r) => urls.push(new URL(r.url()).pathname));
  await page.goto(`${COPY_PATH}figures/page.html`);
  await ready(page.locator('#c'));
  await ready(page.locator('#s'));
  await expect.poll(() => curveStep(page.locator('#c'), 'positions')).toBeGreaterThan(10);
  await expect(page.locator('#s [data-info="betti"]')).toHaveText('1 0 1');
  await expect(page.locator('#s [data-info="counts"]')).toHaveText('8 / 18 / 12');
  expect(pixelStats(await (await surfaceCanvas(page.locator('#s'))).screenshot()).covered).toBeGreaterThan(0.02);
  expect(urls.filter((u) => u.endsWith('.wasm')).length).toBeGreaterThanOrEqual(2);
  for (const u of urls) expect(u.startsWith(COPY_PATH), u).toBe(true);
});

async function snippetFrom(page: Page, button: string): Promise<string> {
  await page.click(button);
  const text = page.locator('#embed-snippet');
  await expect(text).toBeVisible();
  const snippet = await text.inputValue();
  await page.click('#embed-close');
  return snippet;
}

async function freshPage(page: Page, snippet: string): Promise<Page> {
  const fresh = await page.context().newPage();
  await fresh.route('**/embed-pages/fresh.html', (r) => r.fulfill({ contentType: 'text/html', body: `<!doctype html><meta charset="utf-8"><link rel="icon" href="data:,">\n${snippet}` }));
  await fresh.goto('/embed-pages/fresh.html');
  return fresh;
}

test('the Embed snippet of the Curves lab reproduces the view in a fresh page', async ({ page }) => {
  await page.goto('./#/curves?preset=ellipse&n=64&tau=0.4&spf=3');
  await expect(page.locator('body')).toHaveAttribute('data-wasm', 'loaded');
  const app = page.locator('#lab-curves');
  await page.click('#curve-play');
  await expect(page).toHaveURL(/play=1/);
  const snippet = await snippetFrom(page, '#curve-embed');
  expect(snippet).toMatch(/<script type="module" src="http:\/\/127\.0\.0\.1:\d+\/lib\/decflow\.js"><\/script>/);
  expect(snippet).toContain('<decflow-curve preset="ellipse" n="64" step="0.4,0.5" steps-per-frame="3" autoplay controls plots>\n');
  await page.click('#curve-play');
  await page.click('#curve-reset');
  const fresh = await freshPage(page, snippet);
  const el = fresh.locator('decflow-curve');
  await ready(el);
  for (const flow of ['positions', 'isometric', 'isometric-closed']) {
    await expect.poll(() => curveStep(el, flow)).toBeGreaterThan(0); // autoplay
    // Invariants of each flow: the isometric flows keep the length, the closed ones the turning number.
    const kept = flow === 'positions' ? ['turning_number'] : flow === 'isometric' ? ['length'] : ['length', 'turning_number'];
    for (const m of kept) expect(await curveMetric(el, flow, m), `${flow} ${m}`).toBeCloseTo(await curveMetric(app, flow, m), 6);
  }
  await expect(el.locator('#curve-preset')).toHaveValue('ellipse');
  await expect(el.locator('#curve-n')).toHaveValue('64');
  await expect(el.locator('#curve-iso-tau-value')).toHaveText('0.40');
  await expect(el.locator('#curve-spf')).toHaveValue('3');
  // Paused and reset, the element shows the app's curve at step 0.
  await el.locator('#curve-play').click();
  await el.locator('#curve-reset').click();
  for (const flow of ['positions', 'isometric-closed']) {
    expect(await curveMetric(el, flow, 'energy')).toBeCloseTo(await curveMetric(app, flow, 'energy'), 9);
  }
  await fresh.close();
});

test('the Embed snippet of the Surfaces lab reproduces the view in a fresh page', async ({ page }) => {
  await page.goto('./#/surfaces?mesh=noisy-torus&ops=cotan,umbrella&t=2&color=mean-curvature');
  await expect(page.locator('#surface-viewport')).toHaveAttribute('data-ready', 'true');
  const snippet = await snippetFrom(page, '#surface-embed');
  expect(snippet).toContain('<decflow-surface example="noisy-torus" operators="cotan,umbrella" step="2" colormap="mean-curvature" controls plots>\n');
  // Playing is part of the URL (and of the snippet) too.
  await page.click('#surface-play');
  await expect(page).toHaveURL(/[?&]play=1/);
  expect(await snippetFrom(page, '#surface-embed')).toContain(' autoplay controls plots>');
  await page.click('#surface-play');
  await expect(page).not.toHaveURL(/play=1/);
  const fresh = await freshPage(page, snippet);
  const el = fresh.locator('decflow-surface');
  await ready(el);
  await expect(el.locator('.flow-panel select.panel-laplacian')).toHaveCount(2);
  await expect(el.locator('.flow-panel select.panel-laplacian').nth(0)).toHaveValue('cotan');
  await expect(el.locator('.flow-panel select.panel-laplacian').nth(1)).toHaveValue('umbrella');
  await expect(el.locator('#surface-t')).toHaveValue('2');
  await expect(el.locator('#surface-color')).toHaveValue('mean-curvature');
  await expect(el.locator('[data-info="betti"]')).toHaveText(await page.locator('#mesh-info [data-info="betti"]').innerText());
  await expect(el.locator('[data-info="counts"]')).toHaveText(await page.locator('#mesh-info [data-info="counts"]').innerText());
  expect(pixelStats(await (await surfaceCanvas(el)).screenshot()).covered).toBeGreaterThan(0.05);
  await fresh.close();
});

test('the example course page shows its figures (the seed\'s Figures 2 and 3 as presets among them); the docs are built with the site', async ({ page }) => {
  await page.goto('/course/notes/decflow/examples/course.html');
  for (const id of ['fig-positions', 'fig-isometric', 'fig-surface']) await ready(page.locator(`#${id}`));
  await expect.poll(() => curveStep(page.locator('#fig-positions'), 'positions')).toBeGreaterThan(10);
  await expect(page.locator('#fig-isometric .curve-plots').first()).toBeVisible();
  await page.locator('#fig-surface').scrollIntoViewIfNeeded();
  expect(pixelStats(await (await surfaceCanvas(page.locator('#fig-surface'))).screenshot()).covered).toBeGreaterThan(0.05);
  // the seed's Figures 2 and 3 as presets: two conformal panels with a checkerboard, and the race
  const fig2 = page.locator('#fig-conformal');
  await fig2.scrollIntoViewIfNeeded();
  await ready(fig2);
  await expect(fig2.locator('.flow-panel')).toHaveCount(2);
  await expect(fig2.locator('.flow-panel').nth(1)).toHaveAttribute('data-variant', 'conformal-no-handles');
  await expect((await surfaceCanvas(fig2))).toHaveAttribute('data-shading', 'checker');
  const fig3 = page.locator('#fig-race');
  await fig3.scrollIntoViewIfNeeded();
  await ready(fig3);
  await expect(fig3.locator('.flow-panel')).toHaveCount(3);
  await surfaceCanvas(fig3);
  await expect(fig3.locator('.race-status').first()).toHaveAttribute('data-race', /running|done|stopped/);
  for (const [doc, heading] of [['index', 'Getting started'], ['embedding', 'Embedding figures'], ['api', 'JS API'], ['flows', 'The flows'], ['conventions', 'decflow conventions']]) {
    await page.goto(`/course/notes/decflow/docs/${doc}.html`);
    await expect(page.locator('h1')).toContainText(heading);
  }
  await expect(page.locator('nav a[href="flows.html"]')).toBeVisible();
  // stable anchors: a docs link to flows-page#id lands on that section of the built page
  await page.goto('/course/notes/decflow/docs/flows.html');
  await page.locator('a[href="mcf.html#mcf-system"]').first().click();
  await expect(page).toHaveURL(/docs\/mcf\.html#mcf-system$/);
  await expect(page.locator('h2#mcf-system')).toBeInViewport();
});

test('the JS API: meshes, operators, Betti numbers and flows as steppers', async ({ page }) => {
  await page.goto('/embed-pages/curve-only.html');
  const r = await page.evaluate(async () => {
    const m = await import(`${location.origin}/lib/decflow.js`);
    await m.ready();
    const torus = m.Mesh.torus(1, 0.4, 24, 12);
    const d0 = torus.operator('d0');
    const out = {
      betti: torus.betti(),
      d0: [d0.nrows, d0.ncols, d0.values.length],
      complex: m.complex([[0, 1], [1, 2], [2, 0]]),
      curve: (() => {
        const f = new m.CurveFlow(m.curvePreset('star', 64), 'isometric-closed');
        const r0 = f.report();
        const r1 = f.run(50, 0.25);
        f.free();
        return { e0: r0.energy, e1: r1.energy, l0: r0.length, l1: r1.length, step: r1.step };
      })(),
      surface: (() => {
        const f = new m.SurfaceFlow(m.Mesh.example('noisy-sphere', 3), { laplacian: 'cotan' });
        const w0 = f.report().willmore;
        const r = f.step(1);
        return { w0, w1: r.willmore, n: f.positions.length };
      })(),
    };
    torus.free();
    return out;
  });
  expect(r.betti).toEqual([1, 2, 1]);
  expect(r.d0).toEqual([24 * 12 * 3, 24 * 12, 2 * 24 * 12 * 3]);
  expect(r.complex).toEqual({ fVector: [3, 3], eulerCharacteristic: 0, betti: [1, 1] });
  expect(r.curve.step).toBe(50);
  expect(r.curve.e1).toBeLessThan(r.curve.e0);
  expect(r.curve.l1).toBeCloseTo(r.curve.l0, 9);
  expect(r.surface.w1).toBeLessThan(r.surface.w0);
  expect(r.surface.n).toBe(3 * 642);
});
