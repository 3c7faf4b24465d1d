// Regenerates docs/screenshot-*.png from the built site (run `npm run build` first):
// `node scripts/screenshot.mjs [#/route ...]`. Uses Debian's Chromium with the WebGPU flags.
import { join } from 'node:path';
import { chromium } from 'playwright-core';
import { CHROMIUM_ARGS } from './chromium-args.mjs';
import { CHROMIUM, ROOT } from './lib.mjs';
import { startStaticServer } from './serve-static.mjs';

const routes = process.argv.slice(2).length ? process.argv.slice(2) : ['#/surfaces'];
const server = await startStaticServer({ port: 4199 });
const browser = await chromium.launch({ executablePath: CHROMIUM, args: CHROMIUM_ARGS });
try {
  const page = await browser.newPage({ viewport: { width: 1100, height: 700 } });
  for (const route of routes) {
    await page.goto(`http://127.0.0.1:4199/${route}`);
    await page.waitForFunction(() => document.querySelector('#gpu-backend') !== null, null, { timeout: 30000 });
    await page.waitForTimeout(1500);
    const name = route.replace(/[^a-z0-9]+/gi, '-').replace(/^-|-$/g, '') || 'home';
    const file = join(ROOT, 'docs', `screenshot-${name}.png`);
    await page.screenshot({ path: file });
    process.stderr.write(`[decflow] wrote ${file}\n`);
  }
} finally {
  await browser.close();
  server.close();
}
