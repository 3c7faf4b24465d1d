// The app shell: WASM loads, labs switch by tab and URL, wgpu gets a backend and draws the mesh.
import { expect, test, type Page } from '@playwright/test';
import { pixelDiff, pixelStats } from './pixels';

async function meshCanvas(page: Page) {
  const canvas = page.locator('#surface-viewport canvas');
  await expect(page.locator('#surface-viewport')).toHaveAttribute('data-ready', 'true');
  await expect.poll(async () => Number(await canvas.getAttribute('data-frames'))).toBeGreaterThan(0);
  return canvas;
}

test('the kernels wasm loads and the status line shows its version', async ({ page }) => {
  await page.goto('./#/curves');
  await expect(page.locator('body')).toHaveAttribute('data-wasm', 'loaded');
  await expect(page.locator('#status')).toContainText(/kernels wasm \d+\.\d+\.\d+/);
  await expect(page.locator('#status')).toContainText(/decflow \d+\.\d+\.\d+/);
});

test('tabs and #/ routes switch between the two labs', async ({ page }) => {
  await page.goto('./#/curves');
  await expect(page.locator('#lab-curves')).toBeVisible();
  await expect(page.locator('#lab-surfaces')).toBeHidden();
  await page.click('#tab-surfaces');
  await expect(page).toHaveURL(/#\/surfaces(\?|$)/);
  await expect(page.locator('#lab-surfaces')).toBeVisible();
  await expect(page.locator('#lab-curves')).toBeHidden();
  await expect(page.locator('#tab-surfaces')).toHaveAttribute('aria-selected', 'true');
  await page.goto('./#/curves');
  await expect(page.locator('#lab-curves')).toBeVisible();
});

for (const [label, query, backend] of [
  ['WebGPU under the flags', '', 'WebGPU'],
  ['WebGL2 when forced', '?backend=webgl2', 'WebGL2'],
] as const) {
  test(`${label}: the backend is reported and the canvas shows a shaded mesh`, async ({ page }) => {
    await page.goto(`./${query}#/surfaces`);
    await expect(page.locator('#gpu-backend')).toHaveAttribute('data-backend', backend);
    const canvas = await meshCanvas(page);
    const stats = pixelStats(await canvas.screenshot());
    // A bumpy sphere framed by the camera covers a good part of the view, with smooth shading.
    expect(stats.covered).toBeGreaterThan(0.05);
    expect(stats.covered).toBeLessThan(0.9);
    expect(stats.shades).toBeGreaterThan(20);
  });
}

test('dragging rotates the view and the wheel zooms', async ({ page }) => {
  await page.goto('./#/surfaces');
  const canvas = await meshCanvas(page);
  const before = await canvas.screenshot();
  const box = (await canvas.boundingBox())!;
  const frames = Number(await canvas.getAttribute('data-frames'));
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width * 0.9, box.y + box.height * 0.6, { steps: 8 });
  await page.mouse.up();
  await expect.poll(async () => Number(await canvas.getAttribute('data-frames'))).toBeGreaterThan(frames);
  const rotated = await canvas.screenshot();
  expect(pixelDiff(before, rotated)).toBeGreaterThan(0.01);

  const coveredBefore = pixelStats(rotated).covered;
  const f2 = Number(await canvas.getAttribute('data-frames'));
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.wheel(0, 600); // zoom out
  await expect.poll(async () => Number(await canvas.getAttribute('data-frames'))).toBeGreaterThan(f2);
  expect(pixelStats(await canvas.screenshot()).covered).toBeLessThan(coveredBefore * 0.9);
});

test('with neither WebGPU nor WebGL the page shows a readable message, not a blank canvas', async ({ page }) => {
  await page.addInitScript(() => {
    Object.defineProperty(Navigator.prototype, 'gpu', { get: () => undefined, configurable: true });
    const proto = HTMLCanvasElement.prototype as unknown as { getContext: (kind: string, ...rest: unknown[]) => unknown };
    const orig = proto.getContext;
    proto.getContext = function (this: HTMLCanvasElement, kind: string, ...rest: unknown[]) {
      return /webgl|webgpu/.test(kind) ? null : orig.call(this, kind, ...rest);
    };
  });
  await page.goto('./#/surfaces');
  const msg = page.locator('#gpu-unavailable');
  await expect(msg).toBeVisible();
  await expect(msg).toContainText('3D view unavailable');
  await expect(msg).toContainText(/WebGPU/);
  await expect(page.locator('#gpu-backend')).toHaveAttribute('data-backend', 'none');
  // The rest of the app still works.
  await expect(page.locator('body')).toHaveAttribute('data-wasm', 'loaded');
});

test('the built site works when served from a sub-path', async ({ page }) => {
  await page.goto('/course/notes/decflow/#/surfaces');
  await expect(page.locator('body')).toHaveAttribute('data-wasm', 'loaded');
  const canvas = await meshCanvas(page);
  expect(pixelStats(await canvas.screenshot()).covered).toBeGreaterThan(0.05);
});
