// Shared helpers for the project's scripts: run commands, locate tools and the cargo target dir.
// Only Node built-ins here: these scripts run before `npm install` on a fresh machine.
import { spawn, spawnSync } from 'node:child_process';
import { existsSync } from 'node:fs';
import { homedir } from 'node:os';
import { delimiter, dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

export const ROOT = resolve(dirname(fileURLToPath(import.meta.url)), '..');
export const RUST = join(ROOT, 'rust');

// cargo installs binaries here; make sure children see them even from a bare shell.
const cargoBin = join(process.env.CARGO_HOME ?? join(homedir(), '.cargo'), 'bin');
if (!(process.env.PATH ?? '').split(delimiter).includes(cargoBin)) {
  process.env.PATH = `${cargoBin}${delimiter}${process.env.PATH ?? ''}`;
}

export function log(msg) {
  process.stderr.write(`[decflow] ${msg}\n`);
}

/** Run a command, inheriting stdio; resolves with the exit code (never rejects). */
export function run(cmd, args, opts = {}) {
  return new Promise((resolvePromise) => {
    const child = spawn(cmd, args, { stdio: 'inherit', cwd: ROOT, ...opts });
    child.on('error', (e) => {
      log(`could not start ${cmd}: ${e.message}`);
      resolvePromise(127);
    });
    child.on('exit', (code, signal) => resolvePromise(code ?? (signal ? 128 : 1)));
  });
}

/** Run a command and throw if it fails. */
export async function must(cmd, args, opts = {}) {
  const code = await run(cmd, args, opts);
  if (code !== 0) throw new Error(`${cmd} ${args.join(' ')} exited with ${code}`);
}

/** Capture stdout of a command synchronously; null when it cannot run. */
export function capture(cmd, args, opts = {}) {
  const r = spawnSync(cmd, args, { cwd: ROOT, encoding: 'utf8', ...opts });
  if (r.error || r.status !== 0) return null;
  return r.stdout;
}

let targetDir;
/** The cargo target directory (honours CARGO_TARGET_DIR and config). */
export function cargoTargetDir() {
  if (!targetDir) {
    const out = capture('cargo', ['metadata', '--format-version', '1', '--no-deps'], { cwd: RUST });
    targetDir = out ? JSON.parse(out).target_directory : join(RUST, 'target');
  }
  return targetDir;
}

export const CHROMIUM = process.env.DECFLOW_CHROMIUM ?? '/usr/bin/chromium';
export const hasFile = (p) => existsSync(p);
