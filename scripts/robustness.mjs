// `node scripts/robustness.mjs`: feeds hostile OBJ files to `decflow info` and writes the table
// input → result, peak memory, time to docs/robustness.md. The inputs are generated here (in a temp
// folder, deleted afterwards); GNU time measures each run's peak resident memory.
import { spawnSync } from 'node:child_process';
import { closeSync, mkdtempSync, openSync, rmSync, writeFileSync, writeSync } from 'node:fs';
import { cpus, tmpdir } from 'node:os';
import { join } from 'node:path';
import { ROOT, log } from './lib.mjs';

const dir = mkdtempSync(join(tmpdir(), 'decflow-hostile-'));
const file = (name) => join(dir, name);

/** Write a big file in chunks so the generator itself stays small in memory. */
function stream(name, chunks) {
  const fd = openSync(file(name), 'w');
  for (const c of chunks()) writeSync(fd, c);
  closeSync(fd);
  return file(name);
}
/** An n×n vertex grid with 2(n−1)² triangles (a valid, large OBJ), then `pads` MB of comments. */
function* gridObj(n, pads) {
  let v = '';
  for (let i = 0; i < n; i++) for (let j = 0; j < n; j++) v += `v ${i / n} ${j / n} ${Math.sin(i * j) * 0.01}\n`;
  yield v;
  for (let i = 0; i < n - 1; i++) {
    let f = '';
    for (let j = 0; j < n - 1; j++) {
      const a = i * n + j + 1;
      f += `f ${a} ${a + n} ${a + 1}\nf ${a + 1} ${a + n} ${a + n + 1}\n`;
    }
    yield f;
  }
  const pad = `# ${'x'.repeat(1000)}\n`.repeat(1000);
  for (let i = 0; i < pads; i++) yield pad;
}

const cases = [
  ['empty file (0 bytes)', () => (writeFileSync(file('empty.obj'), ''), file('empty.obj'))],
  ['binary garbage (64 KB random bytes)', () => {
    const b = Buffer.alloc(65536);
    for (let i = 0; i < b.length; i++) b[i] = (i * 2654435761) >>> 24;
    writeFileSync(file('garbage.obj'), b);
    return file('garbage.obj');
  }],
  ['NaN coordinate', () => (writeFileSync(file('nan.obj'), 'v 0 0 0\nv 1 0 NaN\nv 0 1 0\nf 1 2 3\n'), file('nan.obj'))],
  ['Inf coordinate', () => (writeFileSync(file('inf.obj'), 'v 0 0 0\nv 1 0 0\nv inf 1 0\nf 1 2 3\n'), file('inf.obj'))],
  ['huge coordinates (1e300)', () => (writeFileSync(file('huge.obj'), 'v 0 0 0\nv 1e300 0 0\nv 0 1e300 0\nf 1 2 3\n'), file('huge.obj'))],
  ['all-degenerate faces (collinear vertices)', () => {
    let s = '';
    for (let i = 0; i < 1000; i++) s += `v ${i} ${2 * i} ${3 * i}\n`;
    for (let i = 1; i < 999; i++) s += `f ${i} ${i + 1} ${i + 2}\n`;
    writeFileSync(file('degenerate.obj'), s);
    return file('degenerate.obj');
  }],
  ['duplicated faces (each face 5 times)', () => {
    let s = 'v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n';
    for (let r = 0; r < 5; r++) s += 'f 1 3 2\nf 1 2 4\nf 2 3 4\nf 3 1 4\n';
    writeFileSync(file('dup.obj'), s);
    return file('dup.obj');
  }],
  ['non-manifold fan (one edge in 12 faces)', () => {
    let s = 'v 0 0 0\nv 1 0 0\n';
    for (let k = 0; k < 12; k++) s += `v 0.5 ${Math.cos(k / 2)} ${Math.sin(k / 2)}\n`;
    for (let k = 0; k < 12; k++) s += `f 1 2 ${k + 3}\n`;
    writeFileSync(file('fan.obj'), s);
    return file('fan.obj');
  }],
  ['a single 100 MB line', () => stream('longline.obj', function* () {
    yield 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nv 1';
    const chunk = '1'.repeat(1 << 20);
    for (let i = 0; i < 100; i++) yield chunk;
    yield ' 0 0\n';
  })],
  ['10 M faces referencing 3 vertices (80 MB)', () => stream('10m.obj', function* () {
    yield 'v 0 0 0\nv 1 0 0\nv 0 1 0\n';
    const chunk = 'f 1 2 3\n'.repeat(100000);
    for (let i = 0; i < 100; i++) yield chunk;
  })],
  ['valid 2.2 M-face grid (1.1 M vertices, ~70 MB)', () => stream('grid.obj', () => gridObj(1050, 0))],
  ['200 MB file (1.5 M vertices, 3 M faces, padded with comments)', () => stream('200mb.obj', () => gridObj(1225, 48))],
  ['300 MB file (over the limit)', () => stream('300mb.obj', function* () {
    yield 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n';
    const pad = `# ${'x'.repeat(1 << 20)}\n`;
    for (let i = 0; i < 300; i++) yield pad;
  })],
];

const rows = [];
for (const [label, make] of cases) {
  const path = make();
  const r = spawnSync('/usr/bin/time', ['-f', '%M %e', process.execPath, join(ROOT, 'cli', 'decflow.mjs'), 'info', path, '--json'],
    { encoding: 'utf8', maxBuffer: 1 << 26, timeout: 600_000 });
  const timing = (r.stderr.trim().split('\n').pop() ?? '').split(' ');
  const [kb, secs] = [Number(timing[0]), Number(timing[1])];
  let result;
  if (r.status === 0) {
    const info = JSON.parse(r.stdout);
    const kinds = info.problems.map((p) => `${p.count} ${p.kind.replace(/_/g, ' ')}`).join(', ');
    result = `ok: V ${info.vertices}, F ${info.faces}, χ ${info.euler_characteristic}, manifold ${info.manifold}${kinds ? `; ${kinds}` : ''}`;
  } else {
    const msg = r.stderr.trim().split('\n')
      .filter((l) => !/^\d+ [\d.]+$/.test(l) && !l.startsWith('Command exited'))
      .join(' ').replace(path, '<file>');
    result = `refused (exit ${r.status}): ${msg || r.error?.message}`;
  }
  rows.push([label, result.replace(/\|/g, '\\|'), `${(kb / 1024).toFixed(0)} MB`, `${secs.toFixed(2)} s`]);
  log(`${label}: ${result.slice(0, 120)}`);
  rmSync(path, { force: true });
}
rmSync(dir, { recursive: true, force: true });

const md = `# Robustness: hostile input

Produced by \`node scripts/robustness.mjs\` (rerun it to refresh this page): each input is generated,
fed to \`decflow info file.obj --json\` (the kernels' WASM under Node, the same code the page runs), and
measured with GNU time (peak resident memory of the whole Node process, wall time).
Machine: ${cpus()[0]?.model ?? 'unknown'} × ${cpus().length}, node ${process.version}.

Limits (refused with a message that names them): files over 256 MB, more than 4,000,000 vertices,
more than 8,000,000 triangles (\`decflow_dec::obj::{MAX_BYTES, MAX_VERTICES, MAX_TRIANGLES}\`; the page
checks the file size before reading). Coordinates must be finite and at most 1e75 in magnitude for
the metric operators (\`GeometryError::BadCoordinate\`); NaN and infinity are refused by the reader.

Huge meshes through the flows (2.1M and 4M vertices in WASM, flow or clean refusal): [huge-meshes.md](huge-meshes.md),
produced by \`node scripts/huge-flow.mjs\`.

| input | result | peak memory | time |
|---|---|---|---|
${rows.map((r) => `| ${r.join(' | ')} |`).join('\n')}
`;
writeFileSync(join(ROOT, 'docs', 'robustness.md'), md);
log('wrote docs/robustness.md');
