// The CLI in a shell pipeline: every command's --json output arrives whole through a real pipe, however
// slowly the reader reads (a child process whose stdout we read in chunks after a pause, and
// `sh -c '… | cat'`), and is the same as the output redirected to a file. A reader that stops early
// (`| head -c 100`) ends the CLI quietly; errors still reach stderr with the right exit code.
import { spawn, type StdioOptions } from 'node:child_process';
import { closeSync, mkdtempSync, openSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';
import { beforeAll, describe, expect, it } from 'vitest';
import { ROOT } from './helpers';

const BIN = join(ROOT, 'cli', 'decflow.mjs');
const dir = mkdtempSync(join(tmpdir(), 'decflow-pipes-'));
const path = (name: string) => join(dir, name);
/** A Linux pipe buffers 64 KiB; outputs past twice that cannot fit while the reader waits. */
const PIPE_BUFFER = 65536;
/** Keys whose values are measured in time, so two runs differ there and only there. */
const TIMING = new Set(['seconds', 'phases', 'phase_seconds']);

/** A torus as an n × m grid of quads split into triangles (closed, genus 1, every vertex of valence 6). */
function torusObj(n: number, m: number): string {
  const lines: string[] = [];
  for (let i = 0; i < n; i++) {
    for (let j = 0; j < m; j++) {
      const u = (2 * Math.PI * i) / n, v = (2 * Math.PI * j) / m, rho = 1 + 0.4 * Math.cos(v);
      lines.push(`v ${rho * Math.cos(u)} ${rho * Math.sin(u)} ${0.4 * Math.sin(v)}`);
    }
  }
  const id = (i: number, j: number) => (i % n) * m + (j % m) + 1;
  for (let i = 0; i < n; i++) {
    for (let j = 0; j < m; j++) lines.push(`f ${id(i, j)} ${id(i + 1, j)} ${id(i + 1, j + 1)}`, `f ${id(i, j)} ${id(i + 1, j + 1)} ${id(i, j + 1)}`);
  }
  return `${lines.join('\n')}\n`;
}

/** Each command with arguments that make its --json output large where the command can (not version,
 * complex, hodge: their reports are small). */
const CASES: Record<string, { args: () => string[]; big: boolean }> = {
  version: { args: () => ['version'], big: false },
  ops: { args: () => ['ops', path('torus-40x20.obj')], big: true },
  info: { args: () => ['info', path('unreferenced.obj')], big: true },
  mcf: { args: () => ['mcf', path('torus-12x8.obj'), '--step', '1e-4', '--steps', '400'], big: true },
  conformal: { args: () => ['conformal', path('torus-12x8.obj'), '--step', '0.05', '--steps', '200'], big: true },
  preset: { args: () => ['preset', 'figure-3'], big: false },
  // the steps capped, so two runs take the same steps whatever the machine's speed
  race: { args: () => ['race', path('torus-12x8.obj'), '--seconds', '60', '--max-steps', '3'], big: false },
  curve: { args: () => ['curve', path('curve.json'), '--flow', 'isometric-closed', '--step', '0.1', '--steps', '3'], big: true },
  complex: { args: () => ['complex', path('complex.json')], big: false },
  cycles: { args: () => ['cycles', path('torus-100x60.obj')], big: true },
  hodge: { args: () => ['hodge', path('torus-12x8.obj'), '--form', path('form.json')], big: false },
  poisson: { args: () => ['poisson', path('torus-100x60.obj'), '--rho', path('rho.json')], big: true },
};

beforeAll(() => {
  writeFileSync(path('torus-40x20.obj'), torusObj(40, 20));
  writeFileSync(path('torus-12x8.obj'), torusObj(12, 8));
  // 40 000 vertices no face uses: info lists each of them under unreferenced_vertices.
  writeFileSync(path('unreferenced.obj'), torusObj(12, 8) + Array.from({ length: 40000 }, (_, i) => `v 0 0 ${i}\n`).join(''));
  const n = 6000;
  const points = Array.from({ length: n }, (_, i) => {
    const a = (2 * Math.PI * i) / n;
    return [Math.cos(a) * (1 + 0.1 * Math.cos(3 * a)), Math.sin(a)];
  });
  writeFileSync(path('curve.json'), JSON.stringify({ points }));
  writeFileSync(path('complex.json'), JSON.stringify({ simplices: [[0, 1, 2], [2, 3], [3, 4, 5, 6]] }));
  // cycles and poisson print per-edge / per-vertex lists: 18 000 edges, 6 000 vertices
  writeFileSync(path('torus-100x60.obj'), torusObj(100, 60));
  writeFileSync(path('rho.json'), JSON.stringify({ rho: Array.from({ length: 6000 }, (_, i) => Math.sin(0.01 * i)) }));
  // a 1-form on the 12 × 8 torus's 288 edges
  writeFileSync(path('form.json'), JSON.stringify({ values: Array.from({ length: 288 }, (_, i) => Math.cos(0.7 * i)) }));
});

interface Run { code: number | null; stdout: Buffer; stderr: string; chunks: number }

/** Spawn and collect; stdout is read only after `pauseMs`, so the child meets a full pipe first. */
function spawnRun(cmd: string, args: string[], { pauseMs = 0, stdio = ['ignore', 'pipe', 'pipe'] as StdioOptions } = {}): Promise<Run> {
  const child = spawn(cmd, args, { cwd: ROOT, stdio });
  const out: Buffer[] = [];
  let err = '';
  child.stderr?.on('data', (d) => (err += d));
  const stdout = new Promise<void>((done) => {
    if (!child.stdout) return done();
    child.stdout.on('data', (d: Buffer) => out.push(d)).on('end', done).pause();
    setTimeout(() => child.stdout!.resume(), pauseMs);
  });
  const exit = new Promise<number | null>((done, fail) => child.on('error', fail).on('close', done));
  return Promise.all([exit, stdout]).then(([code]) => ({ code, stdout: Buffer.concat(out), stderr: err, chunks: out.length }));
}

const cli = (args: string[], pauseMs = 0) => spawnRun(process.execPath, [BIN, ...args], { pauseMs });
const sh = (script: string, pauseMs = 0) => spawnRun('sh', ['-c', script], { pauseMs });
const quote = (args: string[]) => args.map((a) => `'${a}'`).join(' ');

/** The output redirected to a file (no pipe on stdout), the reference the pipes must match. */
async function toFile(args: string[], name: string): Promise<Buffer> {
  const file = path(`${name}.out`);
  const fd = openSync(file, 'w');
  try {
    const r = await spawnRun(process.execPath, [BIN, ...args], { stdio: ['ignore', fd, 'pipe'] });
    expect(r.stderr).toBe('');
    expect(r.code).toBe(0);
  } finally {
    closeSync(fd);
  }
  return readFileSync(file);
}

/** Parse the whole output (a cut-off one fails here) and zero what is measured in time. */
function normalised(out: Buffer): string {
  const text = out.toString('utf8');
  expect(text.endsWith('}\n')).toBe(true);
  return JSON.stringify(JSON.parse(text), (k, v) => (TIMING.has(k) ? 0 : v));
}

describe('decflow --json through pipes', () => {
  it('the cases cover every command that `decflow --help` lists', async () => {
    const help = (await cli(['--help'])).stdout.toString('utf8');
    const listed = [...help.split('commands:')[1].split('\noptions:')[0].matchAll(/^ {2}(\S+)/gm)].map((m) => m[1]);
    expect(listed.length).toBeGreaterThan(5);
    expect(listed.sort()).toEqual(Object.keys(CASES).sort());
  });

  for (const [name, { args, big }] of Object.entries(CASES)) {
    it(`${name}: a slow reader and \`| cat\` get the same JSON as a file`, async () => {
      const argv = [...args(), '--json'];
      const file = await toFile(argv, name);
      if (big) expect(file.length).toBeGreaterThan(2 * PIPE_BUFFER);
      const want = normalised(file);

      const piped = await cli(argv, 300);
      expect(piped.stderr).toBe('');
      expect(piped.code).toBe(0);
      if (big) expect(piped.chunks).toBeGreaterThan(1);
      expect(normalised(piped.stdout)).toBe(want);
      // Without timing keys the runs are identical byte for byte.
      if (!/"(seconds|phases|phase_seconds)"/.test(file.toString())) expect(piped.stdout.length).toBe(file.length);

      const cat = await sh(`'${process.execPath}' '${BIN}' ${quote(argv)} | cat`, 300);
      expect(cat.stderr).toBe('');
      expect(cat.code).toBe(0);
      expect(normalised(cat.stdout)).toBe(want);
    });
  }

  for (const name of Object.keys(CASES).filter((n) => CASES[n].big)) {
    it(`${name}: \`| head -c 100\` ends the CLI quietly with exit code 0`, async () => {
      const err = path(`${name}.head.err`);
      const head = path(`${name}.head.out`);
      // bash, for PIPESTATUS: the CLI's own exit status, not head's.
      const script = `'${process.execPath}' '${BIN}' ${quote([...CASES[name].args(), '--json'])} 2>'${err}' | head -c 100 >'${head}'; echo "\${PIPESTATUS[0]}"`;
      const r = await spawnRun('bash', ['-c', script]);
      expect(r.stdout.toString('utf8')).toBe('0\n');
      expect(readFileSync(err, 'utf8')).toBe('');
      const text = readFileSync(head, 'utf8');
      expect(text.length).toBe(100);
      expect(text.startsWith('{"')).toBe(true);
    });
  }
});

describe('decflow errors through pipes', () => {
  it('an unreadable input: message on stderr, exit code 1, nothing on stdout', async () => {
    const r = await cli(['ops', path('missing.obj'), '--json'], 100);
    expect(r.code).toBe(1);
    expect(r.stdout.length).toBe(0);
    expect(r.stderr).toBe(`decflow: ${path('missing.obj')}: cannot read (ENOENT)\n`);
  });
  it('a usage error exits with code 2', async () => {
    const r = await cli(['frobnicate'], 100);
    expect(r.code).toBe(2);
    expect(r.stderr).toContain("unknown command 'frobnicate'");
    expect(r.stdout.length).toBe(0);
  });
  it('a command that fails after printing a lot delivers all of it, then its message and code', async () => {
    // What mcf and conformal do when a step is refused mid-run: the JSON so far, then the error.
    const stdio = pathToFileURL(join(ROOT, 'cli', 'stdio.mjs')).href;
    const script = `import { runCli } from '${stdio}';
      runCli(async ({ out }) => { out('x'.repeat(${4 * PIPE_BUFFER}) + '\\n'); throw Object.assign(new Error('late failure'), { code: 3 }); });`;
    const r = await spawnRun(process.execPath, ['--input-type=module', '-e', script], { pauseMs: 300 });
    expect(r.code).toBe(3);
    expect(r.stdout.length).toBe(4 * PIPE_BUFFER + 1);
    expect(r.stderr).toBe('decflow: late failure\n');
  });
});
