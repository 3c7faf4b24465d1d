// Shared test helpers: run the CLI as a child process; locate ../shared when present.
import { spawnSync } from 'node:child_process';
import { existsSync } from 'node:fs';
import { join } from 'node:path';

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

/** ../shared (or $DECFLOW_SHARED) if present, else undefined (tests skip with a message). */
export const SHARED = [process.env.DECFLOW_SHARED, join(ROOT, '..', 'shared')].find((p) => p && existsSync(p));
