// What each tab downloads (issue 13 item 9, issue 16 "Bytes"): the Curves tab needs neither the
// renderer, the Surfaces lab's flow workers nor the full kernels (it runs on the curves-only wasm,
// docs/building.md#build-curves); the Surfaces tab runs on its own module without the DEC lab
// (docs/building.md#build-surfaces), fetched (and compiled) once per page, and each flow worker gets
// the page's compiled module instead of fetching its own copy; the DEC tab loads the full kernels.
import { expect, test, type BrowserContext, type Page } from '@playwright/test';

/** Every URL the page (and its workers) asked for, in order. */
function recordRequests(context: BrowserContext): string[] {
  const urls: string[] = [];
  context.on('request', (r) => urls.push(r.url()));
  return urls;
}

/** Wait until no new request has come for `quietMs`. */
async function settle(urls: string[], quietMs = 1500) {
  let n = -1;
  while (n !== urls.length) {
    n = urls.length;
    await new Promise((r) => setTimeout(r, quietMs));
  }
}

const RENDERER = /decflow_render/;
const KERNELS_WASM = /decflow_wasm_bg[^/]*\.wasm(\?|$)/;
const CURVES_WASM = /decflow_curves_bg[^/]*\.wasm(\?|$)/;
const SURFACES_WASM = /decflow_surfaces_bg[^/]*\.wasm(\?|$)/;
const WORKER = /worker/i;

test('#/curves downloads the curves wasm alone: not the full kernels, the renderer or a flow worker, and starts no worker', async ({ page, context }) => {
  const urls = recordRequests(context);
  const workers: string[] = [];
  page.on('worker', (w) => workers.push(w.url()));
  await page.goto('./#/curves');
  await expect(page.locator('body')).toHaveAttribute('data-wasm', 'loaded');
  await expect(page.locator('#lab-curves [data-panel]').first()).toBeVisible();
  await settle(urls);
  expect(urls.filter((u) => RENDERER.test(u)), 'renderer modules requested on #/curves').toEqual([]);
  expect(urls.filter((u) => WORKER.test(u)), 'worker scripts requested on #/curves').toEqual([]);
  expect(workers, 'workers started on #/curves').toEqual([]);
  expect(urls.filter((u) => KERNELS_WASM.test(u)), 'full kernels wasm requested on #/curves').toEqual([]);
  expect(urls.filter((u) => CURVES_WASM.test(u))).toHaveLength(1);
});

async function surfacesReady(page: Page, panels: number) {
  await expect(page.locator('#surface-viewport')).toHaveAttribute('data-ready', 'true');
  for (let i = 0; i < panels; i++)
    await expect(page.locator(`.flow-panel[data-panel="${i}"] [data-metric="willmore"]`)).toHaveAttribute('data-value', /\d/);
}

test('#/surfaces fetches the Surfaces wasm once for the page and its three flow workers, and not the full kernels', async ({ page, context }) => {
  const urls = recordRequests(context);
  const workers: string[] = [];
  page.on('worker', (w) => workers.push(w.url()));
  await page.goto('./#/surfaces?mesh=noisy-sphere&ops=umbrella,scale-umbrella,cotan');
  await surfacesReady(page, 3);
  // a step in every panel: each worker has its kernels running
  await page.click('#surface-step');
  for (let i = 0; i < 3; i++) await expect(page.locator(`.flow-panel[data-panel="${i}"]`)).toHaveAttribute('data-steps', '1');
  await settle(urls);
  expect(workers.length).toBeGreaterThanOrEqual(3);
  expect(urls.filter((u) => SURFACES_WASM.test(u)), 'surfaces wasm requests').toHaveLength(1);
  expect(urls.filter((u) => KERNELS_WASM.test(u)), 'full kernels wasm requests').toEqual([]);
  expect(urls.filter((u) => RENDERER.test(u)).length).toBeGreaterThan(0);
});

test('switching from Curves to Surfaces loads the Surfaces lab then, and it flows', async ({ page, context }) => {
  const urls = recordRequests(context);
  await page.goto('./#/curves');
  await expect(page.locator('body')).toHaveAttribute('data-wasm', 'loaded');
  await settle(urls);
  expect(urls.filter((u) => RENDERER.test(u))).toEqual([]);
  expect(urls.filter((u) => KERNELS_WASM.test(u) || SURFACES_WASM.test(u))).toEqual([]);
  await page.click('#tab-surfaces');
  await surfacesReady(page, 3);
  await page.click('#surface-step');
  await expect(page.locator('.flow-panel[data-panel="0"]')).toHaveAttribute('data-steps', '1');
  expect(urls.filter((u) => SURFACES_WASM.test(u))).toHaveLength(1);
  // the Curves lab kept its state across the switch
  await page.click('#tab-curves');
  await expect(page.locator('#lab-curves')).toBeVisible();
});

test('#/dec loads the full kernels (the DEC lab) and not the Surfaces module', async ({ page, context }) => {
  const urls = recordRequests(context);
  await page.goto('./#/dec');
  await expect(page.locator('body')).toHaveAttribute('data-wasm', 'loaded');
  await expect(page.locator('#lab-dec [data-role="complex-info"]')).toBeVisible();
  await settle(urls);
  expect(urls.filter((u) => KERNELS_WASM.test(u))).toHaveLength(1);
  expect(urls.filter((u) => SURFACES_WASM.test(u))).toEqual([]);
});
