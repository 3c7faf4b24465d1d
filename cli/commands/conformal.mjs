// decflow conformal mesh.obj --step TAU --steps N [--out out.obj] [--json]: conformal curvature
// flow ([Crane13]; docs/conformal.md#conformal-step) of a closed surface of any genus. The
// eigensolvers are the kernels' named choices; the adaptive step is on by default (the kernels'
// surface_flow choice says so).
import { parseArgs } from '../args.mjs';
import { alternatives, describe, meta, pick } from '../choices.mjs';
import { loadMesh, textureOf, writeObj } from '../io.mjs';
import { CliError, guard, loadKernels } from '../wasm.mjs';
import { runSteps } from './surface-run.mjs';

export function help(k) {
  return `usage: decflow conformal mesh.obj --step TAU --steps N [--eigen ${alternatives(k, 'eigen_method')}]
       [--constraints ${alternatives(k, 'conformal_constraints')} | --no-handle-constraints | --no-projection]
       [--no-adaptive] [--out out.obj] [--json]

Conformal Willmore flow by spin transformations: ρ = −2τH projected off {1, N}, the closest integrable
spin transformation as the smallest eigenvector of E(ρ) (docs/conformal.md), positions by a cotan Poisson solve, centroid
and area kept. TAU is the step in curvature space (stable below 1; default ${meta(k, 'surface_flow', 'conformal', 'default_step')}). A step refused because
it was too large (flipped triangles, a Willmore increase, …) is retried with τ halved, up to 4 times,
and the run goes on at the τ that worked (reports: step_used, halvings); --no-adaptive turns that off.
JSON: {step, constraints, handle_cycles, steps: [{step, willmore, eigen_residual, eigen_method, poisson_misfit,
qc_mean, qc_max, seconds, phases, step_used, halvings}], phase_seconds} with step 0 the input. Closed, connected, oriented manifolds of
any genus: on genus g ≥ 1 the 2g handle cycles' periods are kept closed too (linearised period
conditions; JSON handle_cycles = 2g); other surfaces are refused with the reason.

Constraint sets (--constraints, for comparisons; docs/conformal.md#conformal-constraint-sets):
${describe(k, 'conformal_constraints')}
--no-handle-constraints is --constraints conformal-no-handles, --no-projection is --constraints
conformal-no-projection (on a surface with handles the period conditions stay on).

Eigensolvers (--eigen, also 'direct' for krylov):
${describe(k, 'eigen_method')}
`;
}

/** The constraint set named by --constraints or one of its two shorthands (at most one of them). */
function constraintSet(k, flags) {
  const given = [
    flags.constraints !== undefined && pick(k, 'conformal_constraints', 'constraints', flags.constraints),
    flags['no-handle-constraints'] && 'conformal-no-handles',
    flags['no-projection'] && 'conformal-no-projection',
  ].filter(Boolean);
  if (new Set(given).size > 1) throw new CliError('choose one of --constraints, --no-handle-constraints and --no-projection', 2);
  return given[0] ?? pick(k, 'conformal_constraints', 'constraints', undefined);
}

/** The options (also read by cli/auto-native.mjs before the mesh is loaded). */
export const ARGS = { values: ['step', 'steps', 'out', 'eigen', 'constraints'], switches: ['no-adaptive', 'adaptive', 'no-handle-constraints', 'no-projection'] };

export async function run(argv, { out }) {
  const { flags, positional } = parseArgs(argv, ARGS);
  const k = await loadKernels();
  if (flags.help) return out(help(k)), 0;
  const tau = Number(flags.step ?? meta(k, 'surface_flow', 'conformal', 'default_step'));
  const steps = Number(flags.steps ?? 1);
  if (!(tau > 0 && Number.isFinite(tau))) throw new CliError('--step must be a positive number (τ in curvature space)', 2);
  if (!(Number.isInteger(steps) && steps >= 1)) throw new CliError('--steps must be a positive integer', 2);
  const method = pick(k, 'eigen_method', 'eigen', flags.eigen);
  const constraints = constraintSet(k, flags);
  const adaptive = flags['no-adaptive'] ? false : Boolean(flags.adaptive || meta(k, 'surface_flow', 'conformal', 'adaptive_default'));
  const mesh = loadMesh(k, positional[0]);
  const faces = mesh.faces;
  const texture = textureOf(mesh);
  let flow;
  try {
    const options = JSON.stringify({ flow: 'conformal', eigen: { method }, constraints });
    flow = guard(k, 'setting up the conformal flow', () => new k.SurfaceFlow(mesh.positions, faces, options));
  } catch (e) {
    throw new CliError(`${positional[0]}: ${e.message}`);
  } finally {
    mesh.free();
  }
  const s0 = JSON.parse(flow.state());
  const first = { step: 0, willmore: s0.willmore, eigen_residual: 0, qc_mean: 1, qc_max: 1, seconds: 0 };
  const { reports, failure } = runSteps(k, flow, { first, step: tau, steps, adaptive });
  const phaseTotals = {};
  for (const r of reports.slice(1)) for (const [p, s] of Object.entries(r.phases)) phaseTotals[p] = (phaseTotals[p] ?? 0) + s;
  if (flags.out) writeObj(k, String(flags.out), flow.positions(), faces, texture);
  flow.free();
  const result = { step: tau, constraints, handle_cycles: s0.handle_cycles, steps: reports, phase_seconds: phaseTotals, ...(failure ? { error: failure } : {}) };
  if (flags.json) out(JSON.stringify(result) + '\n');
  else {
    const last = reports[reports.length - 1];
    out(`conformal flow (${constraints}), τ = ${tau}: ${reports.length - 1} steps, W ${s0.willmore.toPrecision(6)} → ${last.willmore.toPrecision(6)} (4π = ${(4 * Math.PI).toPrecision(6)}), QC mean ${last.qc_mean.toPrecision(4)}, max ${last.qc_max.toPrecision(4)}\n`);
    const halved = reports.filter((r) => r.halvings > 0);
    if (halved.length) out(`adaptive: ${halved.length} steps were refused and retried with τ halved; the run went on at τ = ${last.step_used}\n`);
  }
  if (failure) throw new CliError(failure);
  return 0;
}
