// Shared test helpers: run the CLI as a child process; locate ../shared when present.
import { spawnSync } from 'node:child_process';
import { existsSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { it } from 'vitest';

export const ROOT = join(import.meta.dirname, '..', '..');
const BIN = join(ROOT, 'cli', 'decflow.mjs');

export function decflow(...args: string[]) {
  const r = spawnSync(process.execPath, [BIN, ...args], { encoding: 'utf8', maxBuffer: 1 << 28 });
  return { code: r.status, stdout: r.stdout, stderr: r.stderr };
}

export function decflowJson(...args: string[]) {
  const r = decflow(...args, '--json');
  if (r.code !== 0) throw new Error(`decflow ${args.join(' ')} failed: ${r.stderr}`);
  return JSON.parse(r.stdout);
}

/** `$DECFLOW_SHARED` when set (an absent path there hides ../shared), else the folder beside the clone. */
const SHARED_DIR = process.env.DECFLOW_SHARED || join(ROOT, '..', 'shared');
/** The shared folder if its meshes are there, else undefined. */
export const SHARED = existsSync(join(SHARED_DIR, 'meshes')) ? SHARED_DIR : undefined;
/** `DECFLOW_REQUIRE_SHARED=1` (.ci/run where ../shared exists): tests that need it must run. */
export const REQUIRE_SHARED = process.env.DECFLOW_REQUIRE_SHARED === '1';
/** `it` for a test that needs ../shared: skipped (and counted so) without it, unless it is required. */
export const itWithShared = it.skipIf(!SHARED && !REQUIRE_SHARED);
/** A path inside the shared folder; throws (fails the test) when the folder is missing. */
export function sharedPath(...parts: string[]): string {
  if (!SHARED) throw new Error(`needs ../shared: ${join(SHARED_DIR, 'meshes')} not found`);
  return join(SHARED, ...parts);
}

/** A wasm-bindgen module of web/pkg/`dir` (its glue `name`.js and `name`_bg.wasm), instantiated
 *  synchronously under Node: the per-lab modules (curves, surfaces) beside the full kernels. */
export async function loadPkg<T extends { initSync(o: { module: Buffer }): unknown }>(dir: string, name: string): Promise<T> {
  const pkg = join(ROOT, 'web', 'pkg', dir);
  const m = (await import(join(pkg, `${name}.js`))) as T;
  m.initSync({ module: readFileSync(join(pkg, `${name}_bg.wasm`)) });
  return m;
}
