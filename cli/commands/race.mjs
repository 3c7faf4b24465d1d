// decflow race mesh.obj --seconds S --flows LIST [--max-steps N] [--json]: the seed's Figure 3
// (docs/flows.md#flows-figure-3): each flow on the same mesh for S seconds of wall time, at its own
// largest stable step (the kernels' RaceFlow: implicit MCF from 1000 h², the conformal flow from
// τ = 1, both halving a refused step and growing it again; explicit MCF at 0.9 of its
// power-iteration limit). The loop and the clock are here (wasm has no clock).
import { parseArgs } from '../args.mjs';
import { choices, names } from '../choices.mjs';
import { loadMesh } from '../io.mjs';
import { CliError, guard, loadKernels } from '../wasm.mjs';

const DEFAULT_FLOWS = 'cotan,conformal,explicit-mcf';

export function help(k) {
  return `usage: decflow race mesh.obj [--seconds S] [--flows LIST] [--max-steps N] [--json]

The seed's Figure 3: every flow of LIST runs on the same mesh for S seconds of wall time (default 10;
its set-up counted), one after another, each at its own largest stable step:
  a Laplacian (${names(k, 'laplacian').join(', ')})  implicit MCF with it (also mcf:NAME), volume
      normalisation; unconditionally stable, so it starts at t = 1000 h² and only its quality guard
      limits it: a refused step is halved (up to 10 times), the step that worked kept, and doubled again
      after 3 clean steps (never above the start);
  conformal      the conformal flow from τ = 1 with the same halving and growing;
  explicit-mcf   forward Euler MCF (also explicit-mcf:NAME; cotan by default) at 0.9 of its stable
      limit 2/λ_max(M⁻¹L), λ_max by power iteration every step.
Default LIST: ${DEFAULT_FLOWS}. A flow takes another step while its clock is under S and the next
step, if as long as the last one, would not end more than 10 % past S (every flow takes at least one step);
--max-steps N stops each flow after N steps. A flow that is refused (a refusal a smaller step cannot
fix, or one left after the halvings) keeps its last good state and says why in "stopped".
JSON: {"seconds": S, "flows": [{"flow", "steps", "step_sizes", "seconds", "willmore", "volume", "area",
"qc_mean", "stopped"?}]}, the values at the end; step_sizes in world units for MCF (t), τ for the
conformal flow; qc_mean the mean quasi-conformal distortion of the faces against the input.
`;
}

/** The canonical race entry for `s` (a Laplacian name or alias, a surface flow, FLOW:LAPLACIAN), or a usage error. */
function entryOf(k, s) {
  const laplacians = choices(k).laplacian.choices;
  const lap = (n) => laplacians.find((c) => c.name === n || (c.aliases ?? []).includes(n))?.name;
  const flows = names(k, 'surface_flow');
  const [flow, l, ...rest] = s.split(':');
  if (rest.length === 0 && l === undefined && lap(flow)) return lap(flow);
  if (rest.length === 0 && l === undefined && flows.includes(flow)) return flow === 'mcf' ? choices(k).laplacian.default : flow;
  if (rest.length === 0 && l !== undefined && ['mcf', 'explicit-mcf'].includes(flow) && flows.includes(flow) && lap(l)) {
    return flow === 'mcf' ? lap(l) : `${flow}:${lap(l)}`;
  }
  const others = flows.filter((f) => f !== 'mcf').join(', ');
  throw new CliError(`unknown flow '${s}' in --flows (use a Laplacian for implicit MCF: ${names(k, 'laplacian').join(', ')}; or ${others})`, 2);
}

/** One flow for `seconds` (module comment); its summary. */
function raceOne(k, mesh, positions, entry, { seconds, maxSteps }) {
  const t0 = performance.now();
  const elapsed = () => (performance.now() - t0) / 1000;
  const flow = guard(k, `setting up ${entry}`, () => new k.RaceFlow(mesh, positions, entry));
  try {
    const start = JSON.parse(flow.summaryJson(0));
    let last = 0;
    let steps = 0;
    while (flow.stopped === undefined && steps < maxSteps && (steps === 0 || (elapsed() < seconds && elapsed() + last <= 1.1 * seconds))) {
      const s = performance.now();
      try {
        guard(k, `${entry} step ${steps + 1}`, () => flow.step());
      } catch (e) {
        if (e instanceof CliError) throw e;
        break; // the kernels keep the last good state and say why in `stopped`
      }
      last = (performance.now() - s) / 1000;
      steps++;
    }
    return { summary: JSON.parse(flow.summaryJson(elapsed())), start };
  } finally {
    flow.free();
  }
}

const fmt = (x) => (typeof x === 'number' ? x.toPrecision(4) : String(x));

function table(path, seconds, rows) {
  const lines = [`race on ${path}, ${seconds} s per flow:`, `${'flow'.padEnd(14)} ${'steps'.padStart(6)} ${'seconds'.padStart(8)}  ${'step (first → last)'.padEnd(22)} ${'W start → end'.padEnd(20)} QC mean`];
  for (const { summary: r, start } of rows) {
    const sizes = r.step_sizes.length ? `${fmt(r.step_sizes[0])} → ${fmt(r.step_sizes[r.step_sizes.length - 1])}` : '–';
    lines.push(`${r.flow.padEnd(14)} ${String(r.steps).padStart(6)} ${r.seconds.toFixed(2).padStart(8)}  ${sizes.padEnd(22)} ${`${fmt(start.willmore)} → ${fmt(r.willmore)}`.padEnd(20)} ${fmt(r.qc_mean)}`);
    if (r.stopped) lines.push(`${''.padEnd(14)} stopped: ${r.stopped}`);
  }
  return lines.join('\n') + '\n';
}

export async function run(argv, { out }) {
  const { flags, positional } = parseArgs(argv, { values: ['seconds', 'flows', 'max-steps'] });
  const k = await loadKernels();
  if (flags.help) return out(help(k)), 0;
  const seconds = Number(flags.seconds ?? 10);
  if (!(seconds > 0 && Number.isFinite(seconds))) throw new CliError('--seconds must be a positive number', 2);
  const maxSteps = flags['max-steps'] === undefined ? Infinity : Number(flags['max-steps']);
  if (!(maxSteps === Infinity || (Number.isInteger(maxSteps) && maxSteps >= 1))) throw new CliError('--max-steps must be a positive integer', 2);
  const list = String(flags.flows ?? DEFAULT_FLOWS).split(',').map((s) => s.trim()).filter(Boolean);
  if (list.length === 0) throw new CliError('--flows needs at least one flow', 2);
  const entries = list.map((s) => entryOf(k, s));
  const mesh = loadMesh(k, positional[0]);
  const rows = [];
  try {
    const positions = mesh.positions;
    for (const e of entries) rows.push(raceOne(k, mesh, positions, e, { seconds, maxSteps }));
  } catch (e) {
    throw e instanceof CliError ? e : new CliError(`${positional[0]}: ${e.message}`);
  } finally {
    mesh.free();
  }
  if (flags.json) out(JSON.stringify({ seconds, flows: rows.map((r) => r.summary) }) + '\n');
  else out(table(positional[0], seconds, rows));
  return 0;
}
