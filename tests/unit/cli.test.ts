// The CLI as a user runs it: a child process, JSON on stdout, errors on stderr with non-zero exits.
import { spawnSync } from 'node:child_process';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';

const ROOT = join(import.meta.dirname, '..', '..');
const BIN = join(ROOT, 'cli', 'decflow.mjs');
const pkg = JSON.parse(readFileSync(join(ROOT, 'package.json'), 'utf8'));
const cargo = readFileSync(join(ROOT, 'rust', 'Cargo.toml'), 'utf8').match(/\nversion = "([^"]+)"/)![1];

function decflow(...args: string[]) {
  const r = spawnSync(process.execPath, [BIN, ...args], { encoding: 'utf8' });
  return { code: r.status, stdout: r.stdout, stderr: r.stderr };
}

describe('decflow CLI', () => {
  it('version --json prints both versions as JSON', () => {
    const r = decflow('version', '--json');
    expect(r.code).toBe(0);
    const out = JSON.parse(r.stdout);
    expect(out).toEqual({ version: pkg.version, kernels_version: cargo });
  });
  it('--version and --help', () => {
    expect(decflow('--version').stdout.trim()).toBe(pkg.version);
    const help = decflow('--help');
    expect(help.code).toBe(0);
    expect(help.stdout).toContain('usage: decflow <command>');
    expect(help.stdout).toContain('version');
  });
  it('unknown commands and options fail on stderr with a non-zero exit', () => {
    const a = decflow('frobnicate');
    expect(a.code).not.toBe(0);
    expect(a.stdout).toBe('');
    expect(a.stderr).toContain("unknown command 'frobnicate'");
    const b = decflow('version', '--nope');
    expect(b.code).not.toBe(0);
    expect(b.stderr).toContain('unknown option --nope');
  });
});
