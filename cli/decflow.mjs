#!/usr/bin/env node
// decflow CLI: the kernels' WASM build under Node. JSON on stdout with --json, errors on stderr
// with a non-zero exit code. Each command lives in cli/commands/<name>.mjs; cli/stdio.mjs runs them
// (output delivered whole through pipes, a closed pipe ends quietly).
import { readFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { names } from './choices.mjs';
import { runCli } from './stdio.mjs';
import { CliError, compileEagerly, eagerCompile, loadKernels } from './wasm.mjs';

const here = dirname(fileURLToPath(import.meta.url));
const pkg = JSON.parse(readFileSync(join(here, '..', 'package.json'), 'utf8'));

/** A choice list for a summary: "(a, b, c)" from the kernels, or nothing without the WASM build. */
const list = (k, key) => (k ? ` (${names(k, key).join(', ')})` : '');

/** name → [summary(kernels | undefined), module] */
const COMMANDS = {
  version: [() => 'print the decflow and kernels versions', './commands/version.mjs'],
  curve: [(k) => `run a curve flow${list(k, 'curve_flow')} on a closed polygon`, './commands/curve.mjs'],
  info: [() => 'topology and diagnostics of an OBJ mesh', './commands/info.mjs'],
  ops: [(k) => `DEC operators (d0, d1, hodge stars, a Laplacian${list(k, 'laplacian')}) of an OBJ mesh`, './commands/ops.mjs'],
  mcf: [(k) => `implicit mean curvature flow of an OBJ mesh${list(k, 'laplacian')}`, './commands/mcf.mjs'],
  conformal: [() => 'conformal curvature flow (spin transformations) of a closed OBJ mesh (any genus)', './commands/conformal.mjs'],
  race: [() => "the seed's Figure 3: flows on one mesh for the same wall time, each at its largest stable step", './commands/race.mjs'],
  complex: [(k) => `f-vector, Euler characteristic, Betti numbers (and Hodge stars with --dual${list(k, 'dual_area')}) of a simplicial complex`, './commands/complex.mjs'],
  cycles: [() => 'Betti numbers over ℚ and ℤ₂ and homology generators (H1, H2) of a mesh or complex', './commands/cycles.mjs'],
  hodge: [() => 'Hodge decomposition of a 1-form on a closed surface (exact, coexact, harmonic)', './commands/hodge.mjs'],
  poisson: [() => 'solve the Poisson problem Δφ = ρ − ρ̄ on a surface', './commands/poisson.mjs'],
  preset: [(k) => `the Surfaces lab's named experiments${list(k, 'surface_preset')}: what each expands to, its link and commands`, './commands/preset.mjs'],
};

function usage(k) {
  const lines = [
    `decflow ${pkg.version}: Discrete Exterior Calculus and geometric flows, from the command line.`,
    '',
    'usage: decflow <command> [options]',
    '',
    'commands:',
    ...Object.entries(COMMANDS).map(([n, [s]]) => `  ${n.padEnd(10)} ${s(k)}`),
    '',
    'options: --json (machine-readable output on stdout), --help, --version;',
    '  --native before the command runs the native build (rust/decflow-cli, every command, the same',
    '  options and JSON) instead of WASM; mcf, conformal, hodge and poisson switch to it by themselves',
    '  when their factor would not fit in WASM\'s 4 GB and it is built; --wasm before the command: never',
    'Run `decflow <command> --help` for the options of a command.',
  ];
  return lines.join('\n');
}

async function main(argv, out) {
  // --native with --help shows the same help as WASM (written once, in cli/commands/)
  const help = argv.includes('--help') || argv.includes('-h');
  if (argv[0] === '--native' && !help) return (await import('./native.mjs')).runNative(argv.slice(1));
  if (argv[0] === '--native') argv = argv.slice(1);
  const wasmOnly = argv[0] === '--wasm';
  const [cmd, ...rest] = wasmOnly ? argv.slice(1) : argv;
  const kernels = () => loadKernels().catch(() => undefined); // help works without the WASM build
  if (cmd === undefined || cmd === '--help' || cmd === '-h' || cmd === 'help') {
    out(usage(await kernels()) + '\n');
    return 0;
  }
  if (cmd === '--version' || cmd === '-V') {
    out(`${pkg.version}\n`);
    return 0;
  }
  const entry = COMMANDS[cmd];
  if (!entry) throw new CliError(`unknown command '${cmd}'\n\n${usage(await kernels())}`, 2);
  const mod = await import(entry[1]);
  if (!wasmOnly) {
    const code = await (await import('./auto-native.mjs')).autoNative(cmd, rest, mod);
    if (code !== undefined) return code;
  }
  if (eagerCompile(rest)) compileEagerly();
  return mod.run(rest, { pkg, out });
}

runCli(({ out }) => main(process.argv.slice(2), out));
