// Nothing leaves the browser: every request the app makes goes to the page's own origin, and the
// built site carries a Content-Security-Policy that blocks the rest.
import { expect, test } from '@playwright/test';

test('no request leaves localhost while both labs run', async ({ page, baseURL }) => {
  const origin = new URL(baseURL!).origin;
  const foreign: string[] = [];
  page.on('request', (r) => {
    const u = new URL(r.url());
    if (!['data:', 'blob:'].includes(u.protocol) && u.origin !== origin) foreign.push(r.url());
  });
  await page.goto('./#/curves?preset=noisy-circle&n=64');
  await expect(page.locator('body')).toHaveAttribute('data-wasm', 'loaded');
  await page.getByRole('button', { name: 'Step', exact: true }).first().click();
  await page.goto('./#/surfaces?mesh=noisy-sphere&ops=cotan&t=1');
  await expect(page.locator('#surface-viewport')).toHaveAttribute('data-ready', 'true');
  await page.click('#surface-step');
  await expect(page.locator('.flow-panel[data-panel="0"]')).toHaveAttribute('data-steps', '1');
  expect(foreign).toEqual([]);
});

test('the built page has a Content-Security-Policy that blocks outside connections', async ({ page }) => {
  await page.goto('./#/curves');
  const csp = await page.locator('meta[http-equiv="Content-Security-Policy"]').getAttribute('content');
  expect(csp).toContain("default-src 'self'");
  expect(csp).toContain("connect-src 'self'");
  const blocked = await page.evaluate(async () => {
    const violation = new Promise<string>((ok) => document.addEventListener('securitypolicyviolation', (e) => ok(e.violatedDirective), { once: true }));
    try {
      await fetch('http://example.invalid/x');
    } catch {
      /* expected: refused by the policy */
    }
    return violation;
  });
  expect(blocked).toContain('connect-src');
});
