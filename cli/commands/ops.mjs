// decflow ops mesh.obj [--dual D] [--laplacian L] [--json]: the DEC operators of a mesh. The duals and
// Laplacians are the kernels' named choices.
import { parseArgs } from '../args.mjs';
import { alternatives, defaultOf, describe, pick } from '../choices.mjs';
import { loadMesh } from '../io.mjs';
import { CliError, guard, loadKernels } from '../wasm.mjs';

export function help(k) {
  return `usage: decflow ops mesh.obj [--dual ${alternatives(k, 'dual_area')}] [--laplacian ${alternatives(k, 'laplacian')}] [--json]

DEC operators in the documented orderings (docs/conventions.md): edges ([tail, head]), hodge0,
hodge1, hodge2 (diagonals), d0, d1 and laplacian (the PSD Laplacian of --laplacian, default
${defaultOf(k, 'laplacian')}: d0ᵀ⋆1d0), the sparse ones as triplets [row, col, value].

Laplacians:
${describe(k, 'laplacian')}
`;
}

export async function run(argv, { out }) {
  const { flags, positional } = parseArgs(argv, { values: ['dual', 'laplacian'] });
  const k = await loadKernels();
  if (flags.help) return out(help(k)), 0;
  const dual = pick(k, 'dual_area', 'dual', flags.dual);
  const laplacian = pick(k, 'laplacian', 'laplacian', flags.laplacian);
  const mesh = loadMesh(k, positional[0]);
  let text;
  try {
    text = guard(k, 'operators', () => k.meshOperatorsJson(mesh, dual, laplacian));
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
    `${laplacian} laplacian ${ops.laplacian.length} nonzeros (use --json for the values)\n`);
  return 0;
}
