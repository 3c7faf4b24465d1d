// A big input makes the CLI compile the kernels optimised up front (cli/wasm.mjs eagerCompile,
// docs/building.md#build-obj-speed): the choice depends on the file's size only, and the results
// are the same as with V8's usual baseline-first compilation.
import { spawnSync } from 'node:child_process';
import { closeSync, mkdtempSync, openSync, writeFileSync, writeSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { EAGER_COMPILE_BYTES, eagerCompile } from '../../cli/wasm.mjs';

const ROOT = join(import.meta.dirname, '..', '..');
const BIN = join(ROOT, 'cli', 'decflow.mjs');
const dir = mkdtempSync(join(tmpdir(), 'decflow-eager-'));

/** A wavy n × n grid written as OBJ to `path`, padded with comment lines to at least `bytes`. */
function gridFile(path: string, n: number, bytes: number): void {
  const fd = openSync(path, 'w');
  let size = 0;
  const put = (s: string) => (size += writeSync(fd, s));
  for (let i = 0; i < n; i++) {
    const row: string[] = [];
    for (let j = 0; j < n; j++) row.push(`v ${(i / n).toFixed(6)} ${(j / n).toFixed(6)} ${(0.05 * Math.sin(i) * Math.cos(j)).toFixed(6)}\n`);
    put(row.join(''));
  }
  for (let i = 0; i + 1 < n; i++) {
    const row: string[] = [];
    for (let j = 0; j + 1 < n; j++) {
      const a = i * n + j + 1, b = a + 1, c = a + n, d = c + 1;
      row.push(`f ${a} ${b} ${d}\nf ${a} ${d} ${c}\n`);
    }
    put(row.join(''));
  }
  const pad = `# ${'x'.repeat(1000)}\n`;
  while (size < bytes) put(pad.repeat(1000));
  closeSync(fd);
}

describe('eager compilation for big inputs', () => {
  it('is chosen by the size of a file argument only (flags, small and missing files do not count)', () => {
    const small = join(dir, 'small.obj');
    writeFileSync(small, 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n');
    const big = join(dir, 'sparse.obj');
    const fd = openSync(big, 'w');
    writeSync(fd, 'x', EAGER_COMPILE_BYTES - 1); // a sparse file of exactly the threshold
    closeSync(fd);
    expect(eagerCompile([small, '--json'])).toBe(false);
    expect(eagerCompile(['--steps', '3', join(dir, 'missing.obj')])).toBe(false);
    expect(eagerCompile([small, big])).toBe(true);
    expect(eagerCompile([`-${big}`])).toBe(false);
  });

  it('a 33 MB OBJ gives the same info JSON compiled up front as below the threshold', () => {
    const big = join(dir, 'grid-big.obj');
    gridFile(big, 300, EAGER_COMPILE_BYTES + 1_000_000);
    const run = (path: string) => spawnSync(process.execPath, [BIN, 'info', path, '--json'], { encoding: 'utf8', maxBuffer: 1 << 26 });
    const eager = run(big);
    expect(eager.status).toBe(0);
    // the same mesh without the padding: under the threshold, baseline-first compilation
    const plain = join(dir, 'grid.obj');
    gridFile(plain, 300, 0);
    const lazy = run(plain);
    expect(lazy.status).toBe(0);
    const info = JSON.parse(eager.stdout);
    expect(info.vertices).toBe(90_000);
    expect(info.faces).toBe(2 * 299 * 299);
    expect(eager.stdout).toBe(lazy.stdout);
  }, 60_000);
});
