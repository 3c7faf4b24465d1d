// Issue 15: the seed's Figures 2 and 3 as one-click experiments. `#/surfaces?preset=figure-2` opens
// the bumpy torus under conformal flow, constrained beside no handle constraints, with a
// checkerboard; as it plays the two checkerboards part. `preset=figure-3` is the race: every panel
// gets the same budget and shows its final W at the end. The address bar spells the expansion out.
import { expect, test, type Locator, type Page } from '@playwright/test';
import { pixelDiff, pixelStats } from './pixels';

const panel = (page: Page | Locator, i: number) => page.locator(`.flow-panel[data-panel="${i}"]`);

/** Screenshots of the canvases, each clipped to the size they share (panels can differ by a pixel). */
async function shots(page: Page, canvases: Locator[]): Promise<Buffer[]> {
  const boxes = await Promise.all(canvases.map(async (c) => (await c.boundingBox())!));
  const width = Math.floor(Math.min(...boxes.map((b) => b.width)));
  const height = Math.floor(Math.min(...boxes.map((b) => b.height)));
  return Promise.all(boxes.map((b) => page.screenshot({ clip: { x: Math.ceil(b.x), y: Math.ceil(b.y), width: width - 1, height: height - 1 } })));
}

async function drawn(canvas: Locator) {
  await expect.poll(async () => Number(await canvas.getAttribute('data-frames')), { timeout: 30_000 }).toBeGreaterThan(0);
}

test('figure-2: the preset opens the constrained / no-handles comparison and the checkerboards part as it plays', async ({ page }) => {
  await page.goto('./#/surfaces?preset=figure-2');
  await expect(panel(page, 1)).toBeVisible();
  await expect(page.locator('.flow-panel')).toHaveCount(2);
  // the link now spells the preset out, so a copy reproduces it
  await expect(page).toHaveURL(/mesh=bumpy-torus/);
  await expect(page).toHaveURL(/ops=conformal:conformal-constrained,conformal:conformal-no-handles/);
  await expect(page).toHaveURL(/color=checker/);
  expect(page.url()).not.toMatch(/preset=/);
  await expect(panel(page, 0)).toHaveAttribute('data-variant', 'conformal-constrained');
  await expect(panel(page, 1)).toHaveAttribute('data-variant', 'conformal-no-handles');
  await expect(panel(page, 1).locator('select.panel-constraints')).toHaveValue('conformal-no-handles');
  await expect(panel(page, 1)).toHaveAttribute('title', /no handle constraints/);
  const canvases = [0, 1].map((i) => panel(page, i).locator('.viewport canvas'));
  for (const c of canvases) {
    await drawn(c);
    await expect(c).toHaveAttribute('data-shading', 'checker');
  }
  const before = await shots(page, canvases);
  // the same input in both: the two views start alike (up to the checker's edges at sub-pixel offsets)
  const start = pixelDiff(before[0], before[1]);
  expect(start).toBeLessThan(0.1);
  await page.click('#surface-play');
  await expect.poll(async () => Number(await panel(page, 1).getAttribute('data-steps')), { timeout: 40_000 }).toBeGreaterThanOrEqual(3);
  await page.waitForTimeout(3000);
  await page.click('#surface-play');
  const after = await shots(page, canvases);
  for (const shot of after) expect(pixelStats(shot).covered).toBeGreaterThan(0.05);
  // both moved, and the unconstrained checkerboard no longer matches the constrained one
  expect(pixelDiff(before[0], after[0])).toBeGreaterThan(0.01);
  const end = pixelDiff(after[0], after[1]);
  console.log(`figure-2 pixel difference between the panels: ${start.toFixed(3)} at the start, ${end.toFixed(3)} after playing`);
  expect(end).toBeGreaterThan(Math.max(2 * start, start + 0.05));
  const qc = await Promise.all([0, 1].map(async (i) => Number(await panel(page, i).locator('[data-metric="qc_mean"]').getAttribute('data-value'))));
  expect(qc[1]).toBeGreaterThan(qc[0]);
});

test('figure-3: the race gives every panel the same budget and ends with a finite W in each', async ({ page }) => {
  await page.goto('./#/surfaces?preset=figure-3&race=3');
  await expect(page.locator('.flow-panel')).toHaveCount(3);
  await expect(page).toHaveURL(/race=3/);
  await expect(page.locator('#surface-play')).toHaveText('Race');
  await expect(page.locator('#surface-race')).toHaveValue('3');
  for (let i = 0; i < 3; i++) await drawn(panel(page, i).locator('.viewport canvas'));
  await page.click('#surface-play');
  await expect(page.locator('#surface-play')).toHaveText('Stop');
  await expect(panel(page, 0).locator('.race-status')).toHaveAttribute('data-race', 'running');
  await expect(panel(page, 0).locator('.race-status')).toContainText(/s of 3 s left/);
  for (let i = 0; i < 3; i++) await expect(panel(page, i).locator('.race-status')).toHaveAttribute('data-race', /done|stopped/, { timeout: 40_000 });
  await expect(page.locator('#surface-play')).toHaveText('Race');
  for (let i = 0; i < 3; i++) {
    const s = panel(page, i).locator('.race-status');
    const w = Number(await s.getAttribute('data-willmore'));
    const steps = Number(await s.getAttribute('data-steps'));
    const seconds = Number(await s.getAttribute('data-seconds'));
    expect(Number.isFinite(w), `panel ${i} W`).toBe(true);
    expect(steps).toBeGreaterThanOrEqual(1);
    // a step is not started when it would end more than 10 % past the budget (one slow first step aside)
    if (steps > 1) expect(seconds).toBeLessThanOrEqual(3.3 + 1e-6);
    await expect(s).toContainText(/race over/);
  }
  // Replay: the race starts again from the input; Stop ends it, and says so
  await page.click('#surface-play');
  await expect(panel(page, 0).locator('.race-status')).toHaveAttribute('data-race', 'running');
  await page.click('#surface-play');
  await expect(panel(page, 0).locator('.race-status')).toHaveAttribute('data-race', /cancelled|done|stopped/);
  await expect(page.locator('#surface-play')).toHaveText('Race');
});

test('phone (390 px): both presets fit the width and draw', async ({ page }) => {
  await page.setViewportSize({ width: 390, height: 844 });
  for (const q of ['preset=figure-2', 'preset=figure-3&race=2']) {
    await page.goto(`./#/surfaces?${q}`);
    const first = panel(page, 0).locator('.viewport canvas');
    await drawn(first);
    expect(await page.evaluate(() => document.documentElement.scrollWidth), q).toBeLessThanOrEqual(390);
    for (const p of await page.locator('.flow-panel').all()) {
      const box = (await p.boundingBox())!;
      expect(box.x).toBeGreaterThanOrEqual(0);
      expect(box.x + box.width).toBeLessThanOrEqual(390.5);
    }
    await first.scrollIntoViewIfNeeded();
    expect(pixelStats(await first.screenshot()).covered, q).toBeGreaterThan(0.05);
  }
});
