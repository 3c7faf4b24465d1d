// Surfaces lab: examples, OBJ files by picker and by drag-and-drop, the info panel, highlighting,
// and bad input that leaves the previous mesh in place.
import { readFileSync } from 'node:fs';
import { expect, test, type Page } from '@playwright/test';
import { dropFile } from './input';
import { sharedMesh } from './shared';
import { pixelDiff, pixelStats } from './pixels';


async function ready(page: Page) {
  const canvas = page.locator('#surface-viewport canvas');
  await expect(page.locator('#surface-viewport')).toHaveAttribute('data-ready', 'true');
  await expect.poll(async () => Number(await canvas.getAttribute('data-frames'))).toBeGreaterThan(0);
  return canvas;
}

async function frameAfter(page: Page, action: () => Promise<unknown>) {
  const canvas = page.locator('#surface-viewport canvas');
  const n = Number(await canvas.getAttribute('data-frames'));
  await action();
  await expect.poll(async () => Number(await canvas.getAttribute('data-frames'))).toBeGreaterThan(n);
}

// A fan of three triangles on the edge 1–2 (non-manifold) plus a clean far-away triangle.
const NON_MANIFOLD = `v 0 0 0\nv 1 0 0\nv 0.5 1 0\nv 0.5 -1 0\nv 0.5 0 1\nv 3 0 0\nv 4 0 0\nv 3.5 1 0
f 1 2 3\nf 2 1 4\nf 1 2 5\nf 6 7 8\n`;

test('the default example is drawn and its topology shown', async ({ page }) => {
  await page.goto('./#/surfaces');
  await ready(page);
  const info = page.locator('#mesh-info');
  await expect(info.locator('[data-info="betti"]')).toHaveText('1 0 1');
  await expect(info.locator('[data-info="euler"]')).toHaveText('2 = 2562 − 7680 + 5120');
  await expect(info.locator('[data-info="genus"]')).toHaveText('0');
  await expect(info.locator('.problems')).toContainText('no problems');
});

test('the torus example has Betti numbers (1, 2, 1) and genus 1', async ({ page }) => {
  await page.goto('./#/surfaces');
  const canvas = await ready(page);
  const before = await canvas.screenshot();
  await frameAfter(page, () => page.selectOption('#surface-example', 'torus'));
  await expect(page.locator('#mesh-info [data-info="betti"]')).toHaveText('1 2 1');
  await expect(page.locator('#mesh-info [data-info="genus"]')).toHaveText('1');
  expect(pixelDiff(before, await canvas.screenshot())).toBeGreaterThan(0.02);
});

test('an OBJ from the file picker: problems are listed and highlighted in the viewer', async ({ page }) => {
  await page.goto('./#/surfaces');
  const canvas = await ready(page);
  await frameAfter(page, () =>
    page.locator('#lab-surfaces input[type=file]').setInputFiles({ name: 'fan.obj', mimeType: 'text/plain', buffer: Buffer.from(NON_MANIFOLD) }),
  );
  await expect(page.locator('#lab-surfaces')).toHaveAttribute('data-mesh', 'fan.obj');
  await expect(page.locator('#mesh-info [data-info="manifold"]')).toHaveText('no');
  await expect(page.locator('#mesh-info [data-info="components"]')).toHaveText('2');
  const problem = page.locator('#mesh-info [data-problem="non_manifold_edges"]');
  await expect(problem).toContainText('1 non-manifold edge');
  const plain = await canvas.screenshot();
  await frameAfter(page, () => problem.locator('button').click());
  const marked = await canvas.screenshot();
  expect(pixelDiff(plain, marked)).toBeGreaterThan(0.002);
});

test('a malformed OBJ names the line and keeps the previous mesh', async ({ page }) => {
  await page.goto('./#/surfaces');
  const canvas = await ready(page);
  const before = await canvas.screenshot();
  await dropFile(page, 'broken.obj', 'v 0 0 0\nv 1 0 0\nv 0 1 zero\nf 1 2 3\n');
  await expect(page.locator('#surface-message')).toContainText('line 3');
  await expect(page.locator('#surface-message')).toContainText('broken.obj');
  await expect(page.locator('#mesh-info [data-info="betti"]')).toHaveText('1 0 1');
  expect(pixelStats(await canvas.screenshot()).covered).toBeGreaterThan(0.05);
  expect(pixelDiff(before, await canvas.screenshot())).toBeLessThan(0.01);
});

test('a shared mesh dropped onto the page (skips without ../shared)', async ({ page }) => {
  const file = sharedMesh('suzanne.obj');
  await page.goto('./#/surfaces');
  await ready(page);
  await frameAfter(page, () => dropFile(page, 'suzanne.obj', readFileSync(file, 'utf8')));
  await expect(page.locator('#lab-surfaces')).toHaveAttribute('data-mesh', 'suzanne.obj');
  await expect(page.locator('#mesh-info [data-info="components"]')).toHaveText('3');
  await expect(page.locator('#mesh-info [data-info="boundary_loops"]')).toHaveText('4');
  await expect(page.locator('#mesh-info [data-problem="duplicate_faces"]')).toContainText('1 duplicate');
  expect(pixelStats(await page.locator('#surface-viewport canvas').screenshot()).covered).toBeGreaterThan(0.03);
});

// Issue 13 item 8: before, V / E / F counted every vertex beside a χ of the referenced ones, the
// genus read a bare "—", and highlighting unreferenced vertices changed no pixel (they lie in no face).
test('counts add up with an unreferenced vertex, which a highlight draws; an undefined genus says why', async ({ page }) => {
  await page.goto('./#/surfaces');
  const canvas = await ready(page);
  const TET_PLUS = 'v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nv 1.2 1.2 1.2\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 1 4 3\n';
  await frameAfter(page, () => page.locator('#lab-surfaces input[type=file]').setInputFiles({ name: 'tet.obj', mimeType: 'text/plain', buffer: Buffer.from(TET_PLUS) }));
  const info = page.locator('#mesh-info');
  await expect(info.locator('[data-info="counts"]')).toHaveText('4 / 6 / 4');
  await expect(info.locator('[data-info="all_vertices"]')).toHaveText('5 (1 in no face)');
  await expect(info.locator('[data-info="euler"]')).toHaveText('2 = 4 − 6 + 4');
  await page.waitForTimeout(300);
  const plain = await canvas.screenshot();
  await frameAfter(page, () => info.locator('[data-problem="unreferenced_vertices"] button').click());
  await page.waitForTimeout(300);
  expect(pixelDiff(plain, await canvas.screenshot()), 'the unreferenced vertex is drawn').toBeGreaterThan(0.0005);
  await frameAfter(page, () => page.locator('#lab-surfaces input[type=file]').setInputFiles({ name: 'tri.obj', mimeType: 'text/plain', buffer: Buffer.from('v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n') }));
  await expect(info.locator('[data-info="genus"]')).toHaveText('— (1 boundary loop)');
});

// The renderer makes the wireframe's edge list on first use (docs/building.md#build-obj-worker):
// turning it on must draw the edges, off again the same picture as before, on each backend.
for (const backend of ['webgpu', 'webgl2']) {
  test(`${backend}: the wireframe draws the edges when turned on and nothing when off again`, async ({ page }) => {
    await page.goto(`./?backend=${backend}#/surfaces?ops=cotan&mesh=noisy-torus`);
    const canvas = await ready(page);
    await page.waitForTimeout(300);
    const plain = await canvas.screenshot();
    await frameAfter(page, () => page.check('#surface-wire'));
    await page.waitForTimeout(300);
    const wired = await canvas.screenshot();
    expect(pixelDiff(plain, wired), 'the edges are drawn').toBeGreaterThan(0.02);
    await frameAfter(page, () => page.uncheck('#surface-wire'));
    await page.waitForTimeout(300);
    expect(pixelDiff(plain, await canvas.screenshot()), 'off again: as before').toBeLessThan(0.002);
  });
}
