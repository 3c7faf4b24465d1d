// decflow complex file.json [--json]: f-vector, Euler characteristic and Betti numbers of an
// abstract simplicial complex given by its maximal simplices.
import { parseArgs } from '../args.mjs';
import { readJson } from '../io.mjs';
import { CliError, guard, loadKernels } from '../wasm.mjs';

export const HELP = `usage: decflow complex file.json [--json]

Input: {"simplices": [[0,1,2], [2,3], ...]} — maximal simplices of dimension ≤ 3 as lists of
vertex indices (the vertex set is the union of their vertices). Output: f_vector, euler_characteristic,
betti (over the rationals), dimension.
`;

export async function run(argv, { out }) {
  const { flags, positional } = parseArgs(argv, {});
  if (flags.help) return out(HELP), 0;
  const input = readJson(positional[0], 'complex JSON');
  const s = input?.simplices;
  if (!Array.isArray(s) || s.length === 0) throw new CliError(`${positional[0]}: expected {"simplices": [[...], ...]} with at least one simplex`);
  const sizes = [];
  const verts = [];
  s.forEach((simplex, i) => {
    if (!Array.isArray(simplex) || simplex.some((v) => !Number.isInteger(v) || v < 0 || v > 0xffffffff)) {
      throw new CliError(`${positional[0]}: simplex ${i} must be a list of non-negative integer vertex indices`);
    }
    sizes.push(simplex.length);
    verts.push(...simplex);
  });
  // The vertex set is the union of the simplices' vertices: relabel them 0..n−1 in sorted order.
  const labels = [...new Set(verts)].sort((a, b) => a - b);
  const index = new Map(labels.map((v, i) => [v, i]));
  const compact = verts.map((v) => index.get(v));
  const k = await loadKernels();
  let result;
  try {
    result = JSON.parse(guard(k, 'complex', () => k.complexJson(new Uint32Array(sizes), new Uint32Array(compact))));
  } catch (e) {
    throw new CliError(`${positional[0]}: ${e.message}`);
  }
  out(flags.json ? JSON.stringify(result) + '\n'
    : `f-vector (${result.f_vector.join(', ')}), χ = ${result.euler_characteristic}, Betti (${result.betti.join(', ')})\n`);
  return 0;
}
