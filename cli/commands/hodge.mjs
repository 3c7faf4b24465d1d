// decflow hodge mesh.obj --form form.json [--inner-product …] [--out parts.json] [--json]: Hodge
// decomposition ω = dα + δβ + h of a 1-form on a closed surface (docs/dec.md#dec-hodge).
import { writeFileSync } from 'node:fs';
import { parseArgs } from '../args.mjs';
import { alternatives, describe, pick } from '../choices.mjs';
import { call, loadDecInput, readValues } from '../dec-input.mjs';
import { CliError, loadKernels } from '../wasm.mjs';

export function help(k) {
  return `usage: decflow hodge mesh.obj|cx.json --form form.json [--inner-product ${alternatives(k, 'inner_product')}]
                     [--out parts.json] [--json]

form.json: {"values": [one per edge]} — ω on each edge, in the edge order and orientation of
\`decflow cycles\` / \`decflow ops\` for the same file: for an OBJ, edges numbered by first appearance walking
the faces (i→j, j→k, k→i) and oriented as first met (docs/conventions.md#conv-numbering); for a JSON
complex, sorted edges oriented by increasing vertex. The surface must be closed (every edge on two faces).
JSON: harmonic_dimension (β1 = 2g), norms {exact, coexact, harmonic, total}, inner_product (diagonal-cotan
when every cotan weight is positive, otherwise whitney-galerkin, the Galerkin mass of Whitney 1-forms),
reconstruction_error, orthogonality_error, harmonic_closed_error (dh), harmonic_coclosed_error (δh),
coexact_residual. --out writes {exact, coexact, harmonic (per edge), alpha (per vertex, exact = d0 α),
beta (per face, coexact = M1⁻¹ d1ᵀ ⋆2 β), harmonic_coefficients}.

Inner products (--inner-product):
${describe(k, 'inner_product')}
`;
}

/** The options (also read by cli/auto-native.mjs before the mesh is loaded). */
export const ARGS = { values: ['form', 'out', 'inner-product'] };

export async function run(argv, { out }) {
  const { flags, positional } = parseArgs(argv, ARGS);
  const k = await loadKernels();
  if (flags.help) return out(help(k)), 0;
  const path = positional[0];
  if (!flags.form) throw new CliError('missing --form form.json ({"values": [one per edge]})', 2);
  const inner = pick(k, 'inner_product', 'inner-product', flags['inner-product']);
  const input = loadDecInput(k, path);
  const values = readValues(String(flags.form), 'values', '1-form JSON');
  const r = JSON.parse(call(k, path, 'hodge', () => input.hodgeJson(values, inner)));
  input.free();
  if (flags.out) {
    try {
      writeFileSync(String(flags.out), JSON.stringify(r.parts) + '\n');
    } catch (e) {
      throw new CliError(`${flags.out}: cannot write (${e.code ?? e.message})`);
    }
  }
  const rep = r.report;
  out(flags.json ? JSON.stringify(rep) + '\n'
    : `harmonic dimension ${rep.harmonic_dimension} (${rep.inner_product}); norms exact ${rep.norms.exact.toPrecision(6)}, ` +
      `coexact ${rep.norms.coexact.toPrecision(6)}, harmonic ${rep.norms.harmonic.toPrecision(6)}, total ${rep.norms.total.toPrecision(6)}; ` +
      `reconstruction error ${rep.reconstruction_error.toExponential(2)}, orthogonality error ${rep.orthogonality_error.toExponential(2)}\n`);
  return 0;
}
