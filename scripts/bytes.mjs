// What the built site weighs (`npm run bench` prints these tables; `node scripts/bytes.mjs` alone
// measures an existing dist/). Two tables:
//  - per file of dist/ (JS and wasm; the docs and the library copy in dist/lib/ left out): raw and
//    gzip -9 bytes;
//  - per lab: what a page actually loads, *measured* by opening the built site in headless Chromium
//    and summing, once per URL, the JS and wasm files the static server was asked for (workers and
//    dynamic imports included, since they are requests too). Gzip figures are gzip -9 of each file.
// Rows: `#/curves` (the app page creates a lab when its tab first opens, so this is the Curves
// lab's path alone), `#/surfaces` (WebGPU under the flags), `#/surfaces` with `?backend=webgl2`,
// `#/surfaces` in a browser whose WebGPU gives no adapter (the automatic WebGL2 fallback), and two
// course pages through the library in dist/lib/: one `<decflow-curve>` and one `<decflow-surface>`.
// Each lab row has its target beside it (issue 16, gzip, kB = 1000 bytes: TARGETS) and a table of
// its files, raw and gzip.
import { readdirSync, readFileSync, statSync } from 'node:fs';
import { createServer } from 'node:http';
import { join, relative, resolve } from 'node:path';
import { pathToFileURL } from 'node:url';
import { gzipSync } from 'node:zlib';
import { CHROMIUM_ARGS } from './chromium-args.mjs';
import { CHROMIUM, ROOT, log } from './lib.mjs';

const DIST = join(ROOT, 'dist');
const CODE = /\.(m?js|wasm)$/;

function walk(dir) {
  return readdirSync(dir).flatMap((n) => (statSync(join(dir, n)).isDirectory() ? walk(join(dir, n)) : [join(dir, n)]));
}

const sizeCache = new Map();
/** Raw and gzip -9 size of one file (cached: each file is compressed once per run). */
function sizes(file) {
  if (!sizeCache.has(file)) {
    const data = readFileSync(file);
    sizeCache.set(file, { raw: data.length, gzip: gzipSync(data, { level: 9 }).length });
  }
  return sizeCache.get(file);
}

/** Every JS and wasm file of the site (dist/lib/ is the library's own copy; docs have no code). */
export function fileSizes(dir = DIST) {
  return walk(dir)
    .filter((f) => CODE.test(f) && !relative(dir, f).startsWith('lib/'))
    .map((f) => ({ file: relative(dir, f), ...sizes(f) }))
    .sort((a, b) => b.raw - a.raw);
}

/** Course pages that load the library (served from memory, not part of dist/). */
const LIB_PAGES = {
  '/__bytes/curve.html': '<decflow-curve preset="star" n="128" autoplay></decflow-curve>',
  '/__bytes/surface.html': '<decflow-surface example="noisy-sphere" operators="cotan" autoplay></decflow-surface>',
};
const libPage = (body) => `<!doctype html><meta charset="utf-8"><link rel="icon" href="data:,">
<script type="module" src="/lib/decflow.js"></script>${body}`;

/** The content type of a served file, from its extension. */
function contentType(file) {
  return file.endsWith('.wasm') ? 'application/wasm' : file.endsWith('.js') ? 'text/javascript'
    : file.endsWith('.css') ? 'text/css' : file.endsWith('.html') ? 'text/html' : 'application/octet-stream';
}

/** Answer one request from `dir` (or a course page of LIB_PAGES), adding each file served to `asked`. */
function serve(dir, asked, req, res) {
  let path = decodeURIComponent(new URL(req.url ?? '/', 'http://x').pathname);
  if (LIB_PAGES[path]) {
    res.writeHead(200, { 'content-type': 'text/html' }).end(libPage(LIB_PAGES[path]));
    return;
  }
  if (path.endsWith('/')) path += 'index.html';
  const file = join(dir, path);
  if (!file.startsWith(dir) || !statSync(file, { throwIfNoEntry: false })?.isFile()) {
    res.writeHead(404).end();
    return;
  }
  asked.add(file);
  res.writeHead(200, { 'content-type': contentType(file), 'cache-control': 'no-store' }).end(readFileSync(file));
}

/** A static server for `dir` that records every path asked for. */
async function recordingServer(dir) {
  const asked = new Set();
  const server = createServer((req, res) => serve(dir, asked, req, res));
  await new Promise((ok) => server.listen(0, '127.0.0.1', ok));
  return { server, asked, url: `http://127.0.0.1:${server.address().port}/` };
}

/** Resolves when no new request has arrived for `quietMs`. */
async function settle(asked, quietMs = 1500) {
  let n = -1;
  while (n !== asked.size) {
    n = asked.size;
    await new Promise((r) => setTimeout(r, quietMs));
  }
}

/** Gzip targets of the app's lab pages (issue 16): every #/surfaces row (either backend) and #/curves. */
export const TARGETS = { '#/curves': 350_000, '#/surfaces': 1_200_000 };

const PAGES = [
  { lab: '#/curves', query: '', ready: 'body[data-wasm="loaded"]' },
  { lab: '#/surfaces', query: '', ready: '#surface-viewport[data-ready="true"]', backend: 'WebGPU' },
  { lab: '#/surfaces', query: '?backend=webgl2', ready: '#surface-viewport[data-ready="true"]', backend: 'WebGL2' },
  // No adapter: what a browser without (enabled) WebGPU does; wgpu must fall back by itself.
  { lab: '#/surfaces', query: '', ready: '#surface-viewport[data-ready="true"]', backend: 'WebGL2', noAdapter: true },
  { page: '__bytes/curve.html', label: 'lib: one <decflow-curve>', ready: 'decflow-curve[data-ready="true"]' },
  { page: '__bytes/surface.html', label: 'lib: one <decflow-surface>', ready: 'decflow-surface[data-ready="true"]' },
];

/** Open page `p` in a fresh browser context; the row of what it fetched (and its backend). */
async function measurePage(browser, p, dir, asked, url) {
  asked.clear();
  const context = await browser.newContext({ viewport: { width: 1000, height: 700 } });
  const page = await context.newPage();
  if (p.noAdapter) {
    await page.addInitScript(() => {
      if (navigator.gpu) Object.defineProperty(navigator.gpu, 'requestAdapter', { value: async () => null });
    });
  }
  await page.goto(p.page ? `${url}${p.page}` : `${url}${p.query}${p.lab}`);
  await page.waitForSelector(p.ready, { state: 'attached', timeout: 120_000 });
  await settle(asked);
  const backend = p.backend ? await page.locator('#gpu-backend').getAttribute('data-backend') : undefined;
  const files = [...asked].filter((f) => CODE.test(f)).map((f) => ({ file: relative(dir, f), ...sizes(f) }));
  const sum = (k) => files.reduce((s, f) => s + f[k], 0);
  await context.close();
  return {
    page: p.label ?? `${p.query}${p.lab}${p.noAdapter ? ' (WebGPU without adapter)' : ''}`,
    backend: backend ?? '',
    expected: p.backend ?? '',
    target: p.lab ? TARGETS[p.lab] : undefined,
    files: files.map((f) => f.file).sort(),
    sizes: files.sort((a, b) => b.gzip - a.gzip),
    raw: sum('raw'),
    gzip: sum('gzip'),
  };
}

/** Load each page in a fresh browser context and sum what it fetched. */
export async function labSizes(dir = DIST) {
  const { chromium } = await import('@playwright/test');
  const browser = await chromium.launch({ executablePath: CHROMIUM, args: CHROMIUM_ARGS });
  const { server, asked, url } = await recordingServer(dir);
  const rows = [];
  try {
    for (const p of PAGES) rows.push(await measurePage(browser, p, dir, asked, url));
  } finally {
    await browser.close();
    server.close();
  }
  return rows;
}

const kb = (n) => `${(n / 1000).toFixed(1)} kB`;

function table(head, rows) {
  const widths = head.map((h, i) => Math.max(h.length, ...rows.map((r) => String(r[i]).length)));
  const line = (r) => '| ' + r.map((c, i) => String(c).padEnd(widths[i])).join(' | ') + ' |';
  return [line(head), '|' + widths.map((w) => '-'.repeat(w + 2)).join('|') + '|', ...rows.map(line)].join('\n');
}

const short = (f) => f.replace(/^(assets|lib\/assets|lib\/chunks|lib)\//, '');
/** "≤ 350.0 kB: met" / "≤ 350.0 kB: 115.0 kB over", or '' for a page without a target. */
const verdict = (l) => (l.target === undefined ? '' : `≤ ${kb(l.target)}: ${l.gzip <= l.target ? 'met' : `${kb(l.gzip - l.target)} over`}`);

/** One table per lab page: each file it fetched, raw and gzip, largest first. */
function perPage(labs) {
  return labs.flatMap((l) => [`\n${l.page}${l.backend ? ` (${l.backend})` : ''}: ${kb(l.gzip)} gzip, ${kb(l.raw)} raw${l.target ? `; target ${verdict(l)}` : ''}`,
    table(['file', 'raw', 'gzip'], [...l.sizes.map((f) => [short(f.file), kb(f.raw), kb(f.gzip)]), ['total', kb(l.raw), kb(l.gzip)]])]);
}

/** The tables as text (kB = 1000 bytes): dist/ per file, each lab page's total against its target, each page per file. */
export async function bytesReport(dir = DIST) {
  const files = fileSizes(dir);
  const labs = await labSizes(dir);
  const out = ['\nbytes of dist/ (JS and wasm, gzip -9):',
    table(['file', 'raw', 'gzip'], files.map((f) => [f.file, kb(f.raw), kb(f.gzip)])),
    '\nbytes per lab (measured: the JS and wasm the built site fetched in headless Chromium, each URL once; targets gzip, issue 16):',
    table(['page', 'backend', 'raw', 'gzip', 'target (gzip)', 'files'], labs.map((l) => [l.page, l.backend, kb(l.raw), kb(l.gzip), verdict(l),
      l.files.map(short).join(' ')])),
    '\nbytes per lab, per file:', ...perPage(labs)];
  const wrong = labs.filter((l) => l.expected && l.backend !== l.expected);
  if (wrong.length) out.push(`warning: backend differs from the expected one for ${wrong.map((l) => l.page).join(', ')}`);
  return out.join('\n');
}

if (import.meta.url === pathToFileURL(process.argv[1]).href) {
  try {
    console.log(await bytesReport(process.argv[2] ? resolve(process.argv[2]) : DIST));
  } catch (e) {
    log(e.message);
    process.exit(1);
  }
}
