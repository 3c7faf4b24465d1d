// `decflow --native <command> …`: the native CLI (rust/decflow-cli, binary `decflow-native`) with
// the same commands and JSON from the same kernels, without wasm32's 4 GB memory limit. Built with
// cargo on first use (and re-checked by cargo on each use: a no-op when up to date), then run with
// this process's stdio. The automatic choice (cli/auto-native.mjs) runs it only when it is built.
import { spawnSync } from 'node:child_process';
import { existsSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { CliError } from './wasm.mjs';

const RUST = join(dirname(fileURLToPath(import.meta.url)), '..', 'rust');

/** The cargo target folder (as scripts/lib.mjs finds it). */
function targetDir() {
  const r = spawnSync('cargo', ['metadata', '--format-version', '1', '--no-deps'], { cwd: RUST, encoding: 'utf8', maxBuffer: 1 << 26 });
  return r.status === 0 ? JSON.parse(r.stdout).target_directory : join(RUST, 'target');
}

/** Builds decflow-native if needed; its path. */
export function nativeBinary() {
  if (!existsSync(join(RUST, 'decflow-cli'))) throw new CliError('--native needs the repository (rust/decflow-cli) and cargo', 2);
  const r = spawnSync('cargo', ['build', '--quiet', '--release', '-p', 'decflow-cli'], { cwd: RUST, stdio: ['ignore', 'inherit', 'inherit'] });
  if (r.error) throw new CliError(`--native: cannot run cargo (${r.error.code ?? r.error.message})`);
  if (r.status !== 0) throw new CliError('--native: building decflow-native failed (see above)');
  return join(targetDir(), 'release', 'decflow-native');
}

/** The path of decflow-native when it is built (no cargo build), else undefined. */
export function builtBinary() {
  if (!existsSync(join(RUST, 'decflow-cli'))) return undefined;
  const bin = join(targetDir(), 'release', 'decflow-native');
  return existsSync(bin) ? bin : undefined;
}

/** Runs `bin argv…` with inherited stdio; its exit code. */
export function runBinary(bin, argv) {
  const r = spawnSync(bin, argv, { stdio: 'inherit' });
  if (r.error) throw new CliError(`--native: cannot run decflow-native (${r.error.code ?? r.error.message})`);
  return r.status ?? 1;
}

/** Builds (when needed) and runs `decflow-native argv…` with inherited stdio; its exit code. */
export function runNative(argv) {
  return runBinary(nativeBinary(), argv);
}
