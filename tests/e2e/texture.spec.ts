// Texture patterns of the renderer on both backends: a generated flat sheet with known (u, v)
// drawn as a checkerboard shows two colours alternating along a scanline, cell by cell; moving the
// positions moves the pattern with the mesh (the texture coordinates stay on the GPU); the solid
// checker sticks to its reference positions the same way; and the Surfaces lab's "texture:
// checker" colour choice draws it on a flowing mesh — with the mesh's own (u, v), split at the
// seams (a built-in torus, an OBJ's vt), or the solid checker where the mesh has none.
import { mkdirSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { expect, test, type Page } from '@playwright/test';
import { PNG } from 'pngjs';
import { dropFile } from './input';
import { pixelDiff } from './pixels';

const PAGES = join(import.meta.dirname, '..', '..', 'test-results', 'test-pages');
const CELLS = 4;

// A flat n × n sheet in the xy-plane over [0, 1]², facing +z, with uv = (x, y); the camera looks at
// it head on (yaw 0, pitch 0: the eye on +z). window.sheet(dx, sx) maps its positions x → sx·x + dx.
const PAGE = `<!doctype html><meta charset="utf-8"><title>texture</title>
<style>body{margin:0;background:#fff} #view{width:480px;height:320px}</style>
<div id="view"></div>
<script type="module">
import { loadRenderer, createMeshViewport } from '/lib/decflow.js';
const q = new URLSearchParams(location.search);
try {
  const r = await loadRenderer(q.get('backend') ?? 'auto');
  const vp = await createMeshViewport(r, document.getElementById('view'));
  const n = 16, pos = [], uv = [], tri = [];
  for (let j = 0; j <= n; j++) for (let i = 0; i <= n; i++) { pos.push(i / n, j / n, 0); uv.push(i / n, j / n); }
  for (let j = 0; j < n; j++) for (let i = 0; i < n; i++) {
    const a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
    tri.push(a, b, d, a, d, c);
  }
  const base = new Float32Array(pos);
  const moved = (dx, sx) => base.map((v, k) => (k % 3 === 0 ? sx * v + dx : v));
  const texture = q.get('texture') === 'solid' ? { reference: base } : { uvs: new Float32Array(uv) };
  vp.setMesh(base, new Uint32Array(tri), undefined, false, texture);
  // The middle scanline crosses the sheet at y = 0.625, the middle of the third row of cells.
  vp.viewer.setCamera(new Float32Array([0.5, 0.625, 0, 1.9, 0, 0]));
  vp.setShading(q.get('mode') ?? 'checker', ${CELLS});
  window.sheet = (dx, sx = 1) => { vp.viewer.update(moved(dx, sx), new Float32Array(0)); vp.redraw(); };
  document.body.dataset.backend = vp.viewer.backend;
  document.body.dataset.texture = vp.viewer.textureCoordinates;
} catch (e) {
  document.body.dataset.error = e instanceof Error ? e.message : String(e);
}
</script>`;

/** Luminance along the middle row of a screenshot. */
function scanline(png: Buffer): number[] {
  const img = PNG.sync.read(png);
  const y = img.height >> 1;
  return Array.from({ length: img.width }, (_, x) => {
    const i = 4 * (y * img.width + x);
    return 0.2126 * img.data[i] + 0.7152 * img.data[i + 1] + 0.0722 * img.data[i + 2];
  });
}

/** The part of a scanline on the mesh: brighter than the dark clear colour (sRGB ≈ 0.08 grey). */
function onMesh(line: number[]): { first: number; sheet: number[]; mid: number } {
  const on = line.map((l) => l > 50);
  const first = on.indexOf(true), last = on.lastIndexOf(true);
  const sheet = line.slice(first, last + 1);
  return { first, sheet, mid: (Math.min(...sheet) + Math.max(...sheet)) / 2 };
}

/** Runs of light / dark pixels on the mesh, short runs (edges) dropped. */
function runs(line: number[]): { dark: boolean; start: number; length: number; mean: number }[] {
  const { first, sheet, mid } = onMesh(line);
  const out: { dark: boolean; start: number; length: number; sum: number }[] = [];
  sheet.forEach((l, i) => {
    const dark = l < mid;
    const r = out[out.length - 1];
    if (r && r.dark === dark) (r.length++, (r.sum += l));
    else out.push({ dark, start: first + i, length: 1, sum: l });
  });
  const merged: typeof out = [];
  for (const r of out.filter((r) => r.length >= 3)) {
    const m = merged[merged.length - 1];
    if (m && m.dark === r.dark) (m.length += r.length, (m.sum += r.sum));
    else merged.push({ ...r });
  }
  return merged.map((r) => ({ dark: r.dark, start: r.start, length: r.length, mean: r.sum / r.length }));
}

async function open(page: Page, query: string) {
  mkdirSync(PAGES, { recursive: true });
  writeFileSync(join(PAGES, 'texture.html'), PAGE);
  await page.goto(`/test-pages/texture.html?${query}`);
  await expect(page.locator('body')).toHaveAttribute('data-backend', /WebGPU|WebGL2/);
  await expect(page.locator('body')).not.toHaveAttribute('data-error', /./);
  const canvas = page.locator('#view canvas');
  await expect.poll(async () => Number(await canvas.getAttribute('data-frames'))).toBeGreaterThan(0);
  return canvas;
}

for (const backend of ['webgpu', 'webgl2'] as const) {
  test(`${backend}: a sheet with known uv is drawn as a checkerboard, and the pattern moves with the positions`, async ({ page }) => {
    const canvas = await open(page, `backend=${backend}`);
    await expect(page.locator('body')).toHaveAttribute('data-backend', backend === 'webgpu' ? 'WebGPU' : 'WebGL2');
    await expect(page.locator('body')).toHaveAttribute('data-texture', 'uv');
    const r = runs(scanline(await canvas.screenshot()));
    // CELLS cells across, alternating, starting light (cell (0, 0) is even) ...
    expect(r.map((x) => x.dark)).toEqual(Array.from({ length: CELLS }, (_, i) => i % 2 === 1));
    // ... of equal width, in two clearly different colours.
    const w = r.reduce((s, x) => s + x.length, 0) / CELLS;
    for (const x of r) expect(Math.abs(x.length - w)).toBeLessThan(0.15 * w);
    const light = Math.min(...r.filter((x) => !x.dark).map((x) => x.mean));
    const dark = Math.max(...r.filter((x) => x.dark).map((x) => x.mean));
    expect(light - dark).toBeGreaterThan(60);

    // Positions move by 1/8 of the sheet: every cell boundary moves with them.
    const frames = Number(await canvas.getAttribute('data-frames'));
    await page.evaluate(() => (window as unknown as { sheet: (dx: number) => void }).sheet(0.125));
    await expect.poll(async () => Number(await canvas.getAttribute('data-frames'))).toBeGreaterThan(frames);
    const s = runs(scanline(await canvas.screenshot()));
    expect(s.map((x) => x.dark)).toEqual(r.map((x) => x.dark));
    const shift = s[0].start - r[0].start;
    expect(shift).toBeGreaterThan(0.3 * w);
    for (let i = 1; i < CELLS; i++) expect(Math.abs(s[i].start - r[i].start - shift)).toBeLessThanOrEqual(3);
  });

  test(`${backend}: the solid checker sticks to its reference positions, and the grid draws thin lines`, async ({ page }) => {
    const canvas = await open(page, `backend=${backend}&texture=solid`);
    await expect(page.locator('body')).toHaveAttribute('data-texture', 'solid');
    const r = runs(scanline(await canvas.screenshot()));
    // The solid cells are 1/4 of the box diagonal (√2): three boundaries cross the sheet.
    expect(r.map((x) => x.dark)).toEqual([false, true, false, true]);
    // Stretch the sheet 1.5 times along x: the cells stretch with it (a pattern recomputed from the
    // new positions would be scaled by the new diagonal instead, 1.27 times).
    const frames = Number(await canvas.getAttribute('data-frames'));
    await page.evaluate(() => (window as unknown as { sheet: (dx: number, sx: number) => void }).sheet(0, 1.5));
    await expect.poll(async () => Number(await canvas.getAttribute('data-frames'))).toBeGreaterThan(frames);
    const s = runs(scanline(await canvas.screenshot()));
    expect(s.map((x) => x.dark)).toEqual(r.map((x) => x.dark));
    for (const i of [1, 2]) expect((s[i + 1].start - s[i].start) / (r[i + 1].start - r[i].start)).toBeCloseTo(1.5, 1);

    const grid = await open(page, `backend=${backend}&mode=grid`);
    const { sheet, mid } = onMesh(scanline(await grid.screenshot()));
    // Lines at u = 1/4, 1/2, 3/4 cross the scanline inside the sheet: narrow dark segments.
    const segments: number[] = [];
    sheet.forEach((l, i) => {
      if (l >= mid) return;
      if (i > 0 && sheet[i - 1] < mid) segments[segments.length - 1]++;
      else segments.push(1);
    });
    const interior = segments.slice(sheet[0] < mid ? 1 : 0, sheet[sheet.length - 1] < mid ? -1 : undefined);
    expect(interior.length).toBe(CELLS - 1);
    for (const d of interior) expect(d).toBeLessThan(8);
    // Mostly the base colour: lines are a small part of the sheet.
    expect(sheet.filter((l) => l < mid).length / sheet.length).toBeLessThan(0.15);
  });
}

test('the Surfaces lab draws the texture choice on the flowing mesh', async ({ page }) => {
  await page.goto('./#/surfaces?mesh=noisy-sphere&ops=cotan&t=1');
  const canvas = page.locator('#surface-viewport canvas');
  await expect(page.locator('#surface-viewport')).toHaveAttribute('data-ready', 'true');
  await expect.poll(async () => Number(await canvas.getAttribute('data-frames'))).toBeGreaterThan(0);
  const plain = await canvas.screenshot();
  await page.selectOption('#surface-color', 'checker');
  await expect(canvas).toHaveAttribute('data-shading', 'checker');
  // the noisy sphere's own chart: spherical angles (the genus-2 plate, below, has none)
  await expect(canvas).toHaveAttribute('data-texture', 'uv');
  await expect(page).toHaveURL(/color=checker/);
  await page.waitForTimeout(300);
  const checked = await canvas.screenshot();
  expect(pixelDiff(plain, checked)).toBeGreaterThan(0.05);
  await page.click('#surface-step');
  await expect(page.locator('.flow-panel[data-panel="0"]')).toHaveAttribute('data-steps', '1');
  await expect(canvas).toHaveAttribute('data-shading', 'checker');
  // The checker adds light/dark alternations across the sphere that plain shading does not have.
  const after = runs(scanline(await canvas.screenshot())).length;
  expect(after).toBeGreaterThanOrEqual(runs(scanline(plain)).length + 3);
});

// ---- The mesh's own texture coordinates in the lab, split at their seams (docs/conventions.md#conv-texture-seams)

/** Pixels of a screenshot classified for the checker: 0 off the mesh (the clear colour), 1 a light
 *  cell, 2 a dark (blue) cell, told apart by hue (blue over red), which the lighting does not change. */
function cells(png: Buffer): { width: number; height: number; c: Uint8Array } {
  const img = PNG.sync.read(png);
  const { width, height, data } = img;
  const bg = [data[0], data[1], data[2]]; // a corner: the views leave their corners clear
  const c = new Uint8Array(width * height);
  for (let i = 0; i < width * height; i++) {
    const [r, g, b] = [data[4 * i], data[4 * i + 1], data[4 * i + 2]];
    if (Math.abs(r - bg[0]) + Math.abs(g - bg[1]) + Math.abs(b - bg[2]) <= 24) continue;
    c[i] = b > 1.35 * r + 4 ? 2 : 1;
  }
  return { width, height, c };
}

/** Seam smear: over 8 × 8 px blocks of the mesh's interior (pixels at least 4 px from the clear
 *  colour, so the grazing rim, where cells crowd legitimately, stays out), the largest share of
 *  neighbouring pixel pairs (across and down) whose cell colour differs. Cells s px wide change
 *  colour at about 1 pair in s; a triangle strip that interpolates (u, v) through a whole period
 *  packs its cells into a pixel or two each. */
function smear(png: Buffer): number {
  const { width, height, c } = cells(png);
  const E = 4, B = 8;
  const inside = new Uint8Array(width * height);
  for (let y = E; y < height - E; y++)
    for (let x = E; x < width - E; x++) {
      let ok = 1;
      for (let dy = -E; dy <= E && ok; dy++) for (let dx = -E; dx <= E && ok; dx++) if (!c[(y + dy) * width + x + dx]) ok = 0;
      inside[y * width + x] = ok;
    }
  let worst = 0;
  for (let by = 0; by + B < height; by += B / 2)
    for (let bx = 0; bx + B < width; bx += B / 2) {
      let pairs = 0, changed = 0;
      for (let y = by; y < by + B; y++)
        for (let x = bx; x < bx + B; x++) {
          if (!inside[y * width + x]) continue;
          for (const j of [y * width + x + 1, (y + 1) * width + x]) {
            if (!inside[j]) continue;
            pairs++;
            if (c[j] !== c[y * width + x]) changed++;
          }
        }
      if (pairs >= 1.5 * B * B) worst = Math.max(worst, changed / pairs);
    }
  return worst;
}

/** Below this `smear` no block has cells under about 2.5 px: no seam strip (the lab's views: 0.26–0.27). */
const SMEARED = 0.4;

/** Light/dark alternations along the middle row (runs of ≥ 3 px of one cell colour). */
function alternations(png: Buffer): number {
  const { width, height, c } = cells(png);
  const row = Array.from(c.subarray((height >> 1) * width, ((height >> 1) + 1) * width));
  const runs: { k: number; n: number }[] = [];
  for (const k of row) {
    const r = runs[runs.length - 1];
    if (r && r.k === k) r.n++;
    else runs.push({ k, n: 1 });
  }
  const long = runs.filter((r) => r.k && r.n >= 3);
  return long.filter((r, i) => i > 0 && r.k !== long[i - 1].k).length;
}

// A torus of revolution (R = 1, r = 0.5, 64 × 32, the bumpy torus without its bumps) drawn with the
// chart's (u, v) per vertex as they are ('raw': the seam triangles interpolate through the whole
// period) or split at the seams ('split', the lab's way), framed as the lab frames a mesh.
const SEAM_PAGE = `<!doctype html><meta charset="utf-8"><title>seams</title>
<style>body{margin:0;background:#fff} #view{width:360px;height:270px}</style>
<div id="view"></div>
<script type="module">
import { loadRenderer, createMeshViewport, splitChart } from '/lib/decflow.js';
const q = new URLSearchParams(location.search);
try {
  const r = await loadRenderer('auto');
  const vp = await createMeshViewport(r, document.getElementById('view'));
  const nu = 64, nv = 32, pos = [], uv = [], tri = [];
  for (let i = 0; i < nu; i++) for (let j = 0; j < nv; j++) {
    const a = 2 * Math.PI * i / nu, b = 2 * Math.PI * j / nv, rr = 1 + 0.5 * Math.cos(b);
    pos.push(rr * Math.cos(a), rr * Math.sin(a), 0.5 * Math.sin(b));
    uv.push(i / nu, j / nv);
    const id = (x, y) => (x % nu) * nv + (y % nv);
    tri.push(id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j), id(i + 1, j + 1), id(i, j + 1));
  }
  const p = new Float32Array(pos), f = new Uint32Array(tri);
  const texture = q.get('uv') === 'split' ? { split: splitChart(p, f, uv, 'torus') } : { uvs: new Float32Array(uv.map((x, k) => (k % 2 ? x : 2 * x))) };
  vp.setMesh(p, f, undefined, true, texture);
  vp.setShading('checker');
  document.body.dataset.texture = vp.viewer.textureCoordinates;
} catch (e) {
  document.body.dataset.error = e instanceof Error ? e.message : String(e);
}
</script>`;

async function seamPage(page: Page, uv: 'raw' | 'split'): Promise<Buffer> {
  mkdirSync(PAGES, { recursive: true });
  writeFileSync(join(PAGES, 'seams.html'), SEAM_PAGE);
  await page.goto(`/test-pages/seams.html?uv=${uv}`);
  await expect(page.locator('body')).toHaveAttribute('data-texture', 'uv');
  const canvas = page.locator('#view canvas');
  await expect.poll(async () => Number(await canvas.getAttribute('data-frames'))).toBeGreaterThan(0);
  return canvas.screenshot();
}

/** The lab's first view once it has drawn the mesh with the checker. */
async function labChecker(page: Page) {
  const canvas = page.locator('#surface-viewport canvas');
  await expect(page.locator('#surface-viewport')).toHaveAttribute('data-ready', 'true');
  await expect(canvas).toHaveAttribute('data-shading', 'checker');
  await expect.poll(async () => Number(await canvas.getAttribute('data-frames'))).toBeGreaterThan(0);
  await page.waitForTimeout(300);
  return canvas;
}

test('the smear measure tells a seam drawn through the whole period from one split at the seam', async ({ page }) => {
  const raw = smear(await seamPage(page, 'raw'));
  const split = smear(await seamPage(page, 'split'));
  // measured on this 360 × 270 view (the lab's at 1000 × 700 with two panels): raw 0.67, split 0.20
  expect(raw).toBeGreaterThan(0.55);
  expect(split).toBeLessThan(SMEARED);
});

test('the built-in bumpy torus is drawn with its own (u, v), split at both seams, and keeps them while it flows', async ({ page }) => {
  await page.goto('./#/surfaces?mesh=bumpy-torus&color=checker&ops=cotan,conformal');
  const canvas = await labChecker(page);
  await expect(canvas).toHaveAttribute('data-texture', 'uv');
  // 64 × 32 vertices, 65 × 33 render vertices: each seam row and column drawn twice
  await expect(canvas).toHaveAttribute('data-render-vertices', String(65 * 33));
  const before = await canvas.screenshot();
  expect(alternations(before)).toBeGreaterThanOrEqual(8);
  expect(smear(before)).toBeLessThan(SMEARED);
  for (let i = 0; i < 3; i++) await page.click('#surface-step');
  await expect(page.locator('.flow-panel[data-panel="0"]')).toHaveAttribute('data-steps', '3');
  await expect(canvas).toHaveAttribute('data-texture', 'uv');
  await page.waitForTimeout(300);
  const after = await canvas.screenshot();
  expect(pixelDiff(before, after)).toBeGreaterThan(0.005);
  expect(alternations(after)).toBeGreaterThanOrEqual(8);
  expect(smear(after)).toBeLessThan(SMEARED);
  // Reset: the input again, still with its checker
  await page.click('#surface-reset');
  await expect(page.locator('.flow-panel[data-panel="0"]')).not.toHaveAttribute('data-steps', '3');
  await expect(canvas).toHaveAttribute('data-shading', 'checker');
  await expect(canvas).toHaveAttribute('data-texture', 'uv');
});

/** A torus OBJ (R = 1, r = 0.5, nu × nv) whose vt form the (nu + 1) × (nv + 1) grid of the unwrapped
 *  chart, u scaled by 2: the seam corners use the vt at u = 2 and v = 1. */
function texturedTorusObj(nu: number, nv: number, withVt = true): string {
  let s = '';
  for (let i = 0; i < nu; i++)
    for (let j = 0; j < nv; j++) {
      const [a, b] = [(2 * Math.PI * i) / nu, (2 * Math.PI * j) / nv], rr = 1 + 0.5 * Math.cos(b);
      s += `v ${rr * Math.cos(a)} ${rr * Math.sin(a)} ${0.5 * Math.sin(b)}\n`;
    }
  if (withVt) for (let i = 0; i <= nu; i++) for (let j = 0; j <= nv; j++) s += `vt ${(2 * i) / nu} ${j / nv}\n`;
  const v = (i: number, j: number) => (i % nu) * nv + (j % nv) + 1;
  const t = (i: number, j: number) => i * (nv + 1) + j + 1;
  const c = (i: number, j: number) => (withVt ? `${v(i, j)}/${t(i, j)}` : `${v(i, j)}`);
  for (let i = 0; i < nu; i++)
    for (let j = 0; j < nv; j++) s += `f ${c(i, j)} ${c(i + 1, j)} ${c(i + 1, j + 1)}\nf ${c(i, j)} ${c(i + 1, j + 1)} ${c(i, j + 1)}\n`;
  return s;
}

test('an OBJ with vt is drawn with them (one render vertex per (vertex, vt) pair); one without gets the solid checker', async ({ page }) => {
  await page.goto('./#/surfaces?mesh=noisy-sphere&color=checker&ops=cotan');
  await labChecker(page);
  const canvas = page.locator('#surface-viewport canvas');
  await expect(canvas).toHaveAttribute('data-texture', 'uv');
  await dropFile(page, 'textured-torus.obj', texturedTorusObj(48, 24));
  await expect(page.locator('#lab-surfaces')).toHaveAttribute('data-mesh', 'textured-torus.obj');
  await expect(canvas).toHaveAttribute('data-render-vertices', String(49 * 25));
  await expect(canvas).toHaveAttribute('data-texture', 'uv');
  await page.waitForTimeout(300);
  const shot = await canvas.screenshot();
  expect(alternations(shot)).toBeGreaterThanOrEqual(8);
  expect(smear(shot)).toBeLessThan(SMEARED);
  await dropFile(page, 'plain-torus.obj', texturedTorusObj(48, 24, false));
  await expect(page.locator('#lab-surfaces')).toHaveAttribute('data-mesh', 'plain-torus.obj');
  await expect(canvas).toHaveAttribute('data-texture', 'solid');
  await expect(canvas).toHaveAttribute('data-render-vertices', String(48 * 24));
  // the genus-2 plate has no chart: solid too
  await page.goto('./#/surfaces?mesh=bumpy-genus-2&color=checker&ops=cotan');
  await expect(await labChecker(page)).toHaveAttribute('data-texture', 'solid');
});
