// decflow ops mesh.obj [--dual barycentric|circumcentric] [--json]: the DEC operators of a mesh.
import { parseArgs } from '../args.mjs';
import { loadMesh } from '../io.mjs';
import { CliError, guard, loadKernels } from '../wasm.mjs';

export const HELP = `usage: decflow ops mesh.obj [--dual barycentric|circumcentric] [--json]

DEC operators in the documented orderings (docs/conventions.md): edges ([tail, head]), hodge0,
hodge1, hodge2 (diagonals), d0, d1 and laplacian (the PSD cotan Laplacian d0ᵀ⋆1d0), the sparse
ones as triplets [row, col, value].
`;

export async function run(argv, { out }) {
  const { flags, positional } = parseArgs(argv, { values: ['dual'] });
  if (flags.help) return out(HELP), 0;
  const k = await loadKernels();
  const mesh = loadMesh(k, positional[0]);
  let text;
  try {
    text = guard(k, 'operators', () => mesh.operatorsJson(String(flags.dual ?? 'barycentric')));
  } catch (e) {
    throw new CliError(`${positional[0]}: ${e.message}`);
  } finally {
    mesh.free();
  }
  if (flags.json) {
    out(text + '\n');
    return 0;
  }
  const ops = JSON.parse(text);
  out(`edges ${ops.edges.length}; d0 ${ops.d0.length} nonzeros; d1 ${ops.d1.length} nonzeros; ` +
    `laplacian ${ops.laplacian.length} nonzeros (use --json for the values)\n`);
  return 0;
}
