// decflow info mesh.obj [--json]: counts, Euler characteristic, Betti numbers, boundary loops,
// manifold checks and the problems found, each with the indices of the offending simplices.
import { parseArgs } from '../args.mjs';
import { loadMesh } from '../io.mjs';
import { loadKernels } from '../wasm.mjs';

export const HELP = `usage: decflow info mesh.obj [--json]

Topology and diagnostics of an OBJ mesh. JSON keys: vertices, edges, faces, euler_characteristic,
components, boundary_loops (count), betti (list), manifold (bool), problems (list of
{kind, count, vertices/edges/faces/pairs}), plus closed, consistently_oriented, genus, warnings.
`;

export async function run(argv, { out }) {
  const { flags, positional } = parseArgs(argv, {});
  if (flags.help) return out(HELP), 0;
  const k = await loadKernels();
  const mesh = loadMesh(k, positional[0]);
  const info = JSON.parse(mesh.infoJson());
  mesh.free();
  if (flags.json) {
    out(JSON.stringify(info) + '\n');
    return 0;
  }
  const lines = [
    `${positional[0]}: ${info.vertices} vertices, ${info.edges} edges, ${info.faces} faces`,
    `Euler characteristic ${info.euler_characteristic}, Betti numbers (${info.betti.join(', ')})` +
      (info.genus !== null ? `, genus ${info.genus}` : ''),
    `${info.components} component(s), ${info.boundary_loops} boundary loop(s), ` +
      `${info.manifold ? 'manifold' : 'NOT manifold'}, ${info.consistently_oriented ? 'consistently oriented' : 'inconsistently oriented'}`,
    ...info.problems.map((p) => `problem: ${p.kind.replace(/_/g, ' ')} × ${p.count}`),
  ];
  out(lines.join('\n') + '\n');
  return 0;
}
