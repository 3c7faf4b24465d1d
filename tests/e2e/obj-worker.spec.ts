// Opening a large OBJ (issue 16 item 1; docs/building.md#build-obj-worker): the file is read in
// chunks with its progress on the bar, parsed in a worker (not on the page's thread), the mesh drawn
// as soon as it is parsed and the mesh report filled in after; errors still name the line.
import { expect, test, type Page } from '@playwright/test';
import { dropFile } from './input';

/** A wavy n × n grid as OBJ text: n² vertices, 2(n − 1)² triangles. */
function gridObj(n: number): string {
  const lines: string[] = [];
  for (let i = 0; i < n; i++) for (let j = 0; j < n; j++) lines.push(`v ${(i / n).toFixed(6)} ${(j / n).toFixed(6)} ${(0.05 * Math.sin((9 * i) / n) * Math.cos((7 * j) / n)).toFixed(6)}`);
  for (let i = 0; i + 1 < n; i++)
    for (let j = 0; j + 1 < n; j++) {
      const a = i * n + j + 1, b = a + 1, c = a + n, d = c + 1;
      lines.push(`f ${a} ${b} ${d}`, `f ${a} ${d} ${c}`);
    }
  return lines.join('\n') + '\n';
}

/** Records every text the progress bar shows, the order in which the lab's mesh attributes are
 *  set, and the scripts of the workers the page starts. */
async function watch(page: Page): Promise<void> {
  await page.evaluate(() => {
    const w = window as unknown as { seen: string[]; order: string[]; workers: string[] };
    w.seen = [];
    w.order = [];
    w.workers = [];
    const bar = document.querySelector('#lab-surfaces .load-progress') as HTMLElement;
    new MutationObserver(() => {
      if (!bar.hidden) w.seen.push(bar.textContent ?? '');
    }).observe(bar, { attributes: true, childList: true, subtree: true, characterData: true });
    const lab = document.getElementById('lab-surfaces')!;
    new MutationObserver((ms) => {
      for (const m of ms) w.order.push(`${m.attributeName}=${lab.getAttribute(m.attributeName!) ?? ''}`);
    }).observe(lab, { attributes: true, attributeFilter: ['data-mesh', 'data-mesh-info'] });
    const Real = window.Worker;
    window.Worker = class extends Real {
      constructor(url: string | URL, opts?: WorkerOptions) {
        super(url, opts);
        w.workers.push(String(url));
      }
    } as typeof Worker;
  });
}

test('a 12 MB OBJ: read with a percentage, parsed in a worker, drawn before its report, report right', async ({ page }) => {
  test.setTimeout(120_000);
  await page.goto('./#/surfaces?ops=cotan');
  await expect(page.locator('#surface-viewport')).toHaveAttribute('data-ready', 'true');
  await watch(page);
  const n = 400;
  const text = gridObj(n);
  expect(text.length).toBeGreaterThan(10_000_000);
  await page.locator('#lab-surfaces input[type=file]').setInputFiles({ name: 'grid.obj', mimeType: 'text/plain', buffer: Buffer.from(text) });
  await expect(page.locator('#lab-surfaces')).toHaveAttribute('data-mesh', 'grid.obj', { timeout: 60_000 });
  await expect(page.locator('#lab-surfaces')).toHaveAttribute('data-mesh-info', 'ready', { timeout: 60_000 });
  const info = page.locator('#mesh-info');
  const f = 2 * (n - 1) ** 2;
  await expect(info.locator('[data-info="counts"]')).toHaveText(`${n * n} / ${(3 * f + 4 * (n - 1)) / 2} / ${f}`);
  await expect(info.locator('[data-info="boundary_loops"]')).toHaveText('1');
  await expect(page.locator('#lab-surfaces .load-progress')).toBeHidden({ timeout: 60_000 });
  const w = await page.evaluate(() => {
    const { seen, order, workers } = window as unknown as { seen: string[]; order: string[]; workers: string[] };
    return { seen, order, workers };
  });
  const seen = w.seen.join(' | ');
  expect(seen).toMatch(/Reading grid\.obj \(\d+\.\d MB\)… \d+ %/);
  expect(seen).toContain('Parsing grid.obj');
  expect(w.workers.filter((u) => u.includes('obj-read'))).toHaveLength(1);
  // the mesh is in the lab (drawn, its flows set up) before its report comes
  const meshAt = w.order.indexOf('data-mesh=grid.obj');
  expect(meshAt).toBeGreaterThanOrEqual(0);
  expect(w.order.indexOf('data-mesh-info=ready', meshAt)).toBeGreaterThan(meshAt);
  await page.click('#surface-step');
  await expect(page.locator('.flow-panel[data-panel="0"]')).toHaveAttribute('data-steps', '1', { timeout: 60_000 });
});

test('through the worker a malformed OBJ still names its line and the previous mesh stays with its report', async ({ page }) => {
  await page.goto('./#/surfaces?ops=cotan');
  await expect(page.locator('#surface-viewport')).toHaveAttribute('data-ready', 'true');
  const before = await page.locator('#mesh-info [data-info="counts"]').textContent();
  await dropFile(page, 'bad.obj', 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 9\n');
  await expect(page.locator('#surface-message')).toContainText('bad.obj');
  await expect(page.locator('#surface-message')).toContainText('line 5');
  await expect(page.locator('#lab-surfaces')).not.toHaveAttribute('data-mesh', 'bad.obj');
  await expect(page.locator('#mesh-info [data-info="counts"]')).toHaveText(before!);
  await expect(page.locator('#lab-surfaces')).toHaveAttribute('data-mesh-info', 'ready');
});

test('the last choice wins: an example picked while a big file is read or parsed stays', async ({ page }) => {
  test.setTimeout(120_000);
  await page.goto('./#/surfaces?ops=cotan');
  await expect(page.locator('#surface-viewport')).toHaveAttribute('data-ready', 'true');
  await page.locator('#lab-surfaces input[type=file]').setInputFiles({ name: 'grid.obj', mimeType: 'text/plain', buffer: Buffer.from(gridObj(400)) });
  await page.selectOption('#surface-example', 'noisy-torus'); // while the file is read or parsed
  await expect(page.locator('#lab-surfaces')).toHaveAttribute('data-mesh', /torus/);
  await expect(page.locator('#lab-surfaces .load-progress')).toBeHidden({ timeout: 60_000 });
  await page.waitForTimeout(1500); // the file's worker has long finished: its mesh must not come in now
  await expect(page.locator('#lab-surfaces')).toHaveAttribute('data-mesh', /torus/);
  await expect(page.locator('#mesh-info [data-info="genus"]')).toHaveText('1');
});
