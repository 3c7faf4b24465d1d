// decflow mcf mesh.obj --laplacian L --step T --steps N [...] --out out.obj [--json]: implicit mean
// curvature flow ([Desbrun99]; docs/mcf.md#mcf-system), T in world units as in (M + tL)x = Mx₀.
// The Laplacians, normalisations and solvers are the kernels' named choices.
import { parseArgs } from '../args.mjs';
import { alternatives, defaultOf, describe, pick } from '../choices.mjs';
import { loadMesh, textureOf, writeObj } from '../io.mjs';
import { CliError, guard, loadKernels } from '../wasm.mjs';
import { runSteps } from './surface-run.mjs';

export function help(k) {
  return `usage: decflow mcf mesh.obj --laplacian ${alternatives(k, 'laplacian')} --step T --steps N
                   [--fixed-laplacian] [--normalize ${alternatives(k, 'normalization')}] [--fix-boundary]
                   [--solver ${alternatives(k, 'solver')}] [--adaptive] [--out out.obj] [--json]

Backward-Euler mean curvature flow. T is in world units (what the equation says); the JSON also gives
h2, the mean squared edge length, so T/h2 is the scale-free step. JSON: {laplacian, step, h2, steps:
[{step, volume, area, seconds, solver, slivers, turned_over, quality_warning, ...}]} with step 0 the input; --out writes the final mesh as OBJ
at full precision. Defaults: --laplacian ${defaultOf(k, 'laplacian')} --normalize ${defaultOf(k, 'normalization')} --solver ${defaultOf(k, 'solver')}. A step is refused, the
last good mesh kept (and written), when it breaks the triangulation down: more than 25 % of the faces
turned over, or slivers (a corner below 1°) pushed past 25 %; above 5 % a step carries quality_warning.
--adaptive retries a refused step with the step halved (up to 4 times) when a smaller step is the fix
and goes on at that step; the reports then carry step_used and halvings.

Laplacians:
${describe(k, 'laplacian')}
`;
}

/** The options (also read by cli/auto-native.mjs before the mesh is loaded). */
export const ARGS = { values: ['laplacian', 'step', 'steps', 'normalize', 'solver', 'out'], switches: ['fixed-laplacian', 'fix-boundary', 'adaptive'] };

export async function run(argv, { out }) {
  const { flags, positional } = parseArgs(argv, ARGS);
  const k = await loadKernels();
  if (flags.help) return out(help(k)), 0;
  const t = Number(flags.step);
  const steps = Number(flags.steps ?? 1);
  if (!(t > 0 && Number.isFinite(t))) throw new CliError('--step must be a positive number (world units)', 2);
  if (!(Number.isInteger(steps) && steps >= 1)) throw new CliError('--steps must be a positive integer', 2);
  const options = {
    flow: 'mcf',
    laplacian: pick(k, 'laplacian', 'laplacian', flags.laplacian),
    fixedLaplacian: Boolean(flags['fixed-laplacian']),
    normalize: pick(k, 'normalization', 'normalize', flags.normalize),
    fixBoundary: Boolean(flags['fix-boundary']),
    solver: pick(k, 'solver', 'solver', flags.solver),
  };
  const mesh = loadMesh(k, positional[0]);
  const faces = mesh.faces;
  const texture = textureOf(mesh);
  let flow;
  try {
    flow = guard(k, 'setting up the flow', () => new k.SurfaceFlow(mesh.positions, faces, JSON.stringify(options)));
  } catch (e) {
    throw new CliError(`${positional[0]}: ${e.message}`);
  } finally {
    mesh.free();
  }
  const s0 = JSON.parse(flow.state());
  const first = { step: 0, volume: s0.volume, area: s0.area, willmore: s0.willmore, seconds: 0, solver: null };
  const { reports, failure } = runSteps(k, flow, { first, step: t, steps, adaptive: Boolean(flags.adaptive) });
  if (flags.out) writeObj(k, String(flags.out), flow.positions(), faces, texture);
  const result = { laplacian: options.laplacian, step: t, h2: s0.h2, steps: reports, ...(failure ? { error: failure } : {}) };
  flow.free();
  if (flags.json) out(JSON.stringify(result) + '\n');
  else {
    const last = reports[reports.length - 1];
    out(`${options.laplacian} MCF, t = ${t} (${(t / s0.h2).toPrecision(3)} h²): ${reports.length - 1} steps, volume ${s0.volume.toPrecision(6)} → ${last.volume.toPrecision(6)}, area ${s0.area.toPrecision(6)} → ${last.area.toPrecision(6)}\n`);
    const warned = reports.filter((r) => r.quality_warning);
    if (warned.length) out(`mesh quality: warned at ${warned.length} steps, last at step ${warned[warned.length - 1].step}: ${warned[warned.length - 1].quality_warning}\n`);
    const halved = reports.filter((r) => r.halvings > 0);
    if (halved.length) out(`adaptive: ${halved.length} steps were refused and retried smaller; the run went on at ${reports[reports.length - 1].step_used}\n`);
  }
  if (failure) throw new CliError(failure);
  return 0;
}
