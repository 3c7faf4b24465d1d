// decflow poisson mesh.obj --rho rho.json [--json]: Δφ = ρ − ρ̄ on a surface (docs/dec.md#dec-poisson).
import { parseArgs } from '../args.mjs';
import { call, loadDecInput, readValues } from '../dec-input.mjs';
import { CliError, loadKernels } from '../wasm.mjs';

export const HELP = `usage: decflow poisson mesh.obj|cx.json --rho rho.json [--json]

rho.json: {"rho": [one per vertex]} in the file's vertex order. Solves Δφ = ρ − ρ̄ with the
Laplace–Beltrami operator Δ = −⋆0⁻¹ d0ᵀ ⋆1 d0 (barycentric ⋆0, cotan ⋆1), ρ̄ the ⋆0-weighted mean of ρ on
each connected component, φ of zero ⋆0-weighted mean — the convention of the DDG course's Poisson
exercise (docs/dec.md#dec-poisson). JSON: phi (per vertex), rho_mean (per vertex), residual
(max |Δφ − (ρ − ρ̄)| / max |ρ − ρ̄|).
`;

/** The options (also read by cli/auto-native.mjs before the mesh is loaded). */
export const ARGS = { values: ['rho'] };

export async function run(argv, { out }) {
  const { flags, positional } = parseArgs(argv, ARGS);
  if (flags.help) return out(HELP), 0;
  const path = positional[0];
  if (!flags.rho) throw new CliError('missing --rho rho.json ({"rho": [one per vertex]})', 2);
  const k = await loadKernels();
  const input = loadDecInput(k, path);
  const rho = readValues(String(flags.rho), 'rho', 'density JSON');
  const r = JSON.parse(call(k, path, 'poisson', () => input.poissonJson(rho)));
  input.free();
  out(flags.json ? JSON.stringify(r) + '\n'
    : `φ on ${r.phi.length} vertices, min ${Math.min(...r.phi).toPrecision(6)}, max ${Math.max(...r.phi).toPrecision(6)}; residual ${r.residual.toExponential(2)}\n`);
  return 0;
}
