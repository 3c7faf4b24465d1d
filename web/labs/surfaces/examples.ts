// Generated example meshes (the project's own, made by the kernels): the menu is the kernels'
// surface_example list, each label with the vertex count the kernels computed, and each example's
// lab defaults (./example-defaults.json, the one place they are set; what a link that names only
// the mesh gets). The defaults are chosen so that every panel shows its flow for at least 30 s or
// stops at convergence or, on a torus under MCF, at the tube's pinch (measured with
// `node scripts/example-run.mjs`, which reads the same file).
import { SURFACE_EXAMPLE, type SurfaceExampleName } from '../../generated/choices';
import { guard, type Mesh, type SurfaceKernels } from '../../wasm/surface-kernels';
import DEFAULTS from './example-defaults.json';
import type { ParamValues } from './flows';
import { exampleChart, type ChartUv } from './texture';
import type { ExampleDefaults } from './url';

export const EXAMPLES: Record<string, { label: string; name: SurfaceExampleName }> = Object.fromEntries(
  SURFACE_EXAMPLE.choices.map((c) => [c.name, { label: `${c.label} (${c.size})`, name: c.name }]),
);

const TABLE = DEFAULTS as Record<string, { params?: ParamValues; res?: number }>;

/** An example's defaults (none for a file or an unknown name). */
export const exampleDefaults: ExampleDefaults = (mesh) => TABLE[mesh] ?? {};

/** The title of a loaded example: its label and the vertex count of the mesh actually loaded. */
export function exampleTitle(id: string, vertices: number): string {
  const c = SURFACE_EXAMPLE.choices.find((x) => x.name === id);
  return `${c?.label ?? id} (${vertices} V)`;
}

/** Example `id` as the kernels' Mesh, with its texture coordinates where its shape has a chart. */
export function loadExample(k: SurfaceKernels, id: string, resolution?: number): { mesh: Mesh; chart?: ChartUv } {
  const ex = EXAMPLES[id];
  if (!ex) throw new Error(`unknown example '${id}'`);
  return guard(`example ${ex.label}`, () => {
    const data = k.exampleSurface(ex.name, resolution);
    const mesh = k.Mesh.fromArrays(data.positions, data.faces);
    const [uvs, chart] = [data.uvs, exampleChart(ex.name)];
    data.free();
    return { mesh, chart: uvs && chart ? { uvs, chart } : undefined };
  });
}

/** About how many vertices example `id` has at `resolution` (the kernels' count at its default
 *  resolution; each level of refinement splits every triangle in four, about 4× the vertices). */
export function exampleVertices(id: string, resolution?: number): number {
  const c = SURFACE_EXAMPLE.choices.find((e) => e.name === EXAMPLES[id]?.name);
  if (!c) return 0;
  return c.vertices * 4 ** ((resolution ?? c.default_resolution) - c.default_resolution);
}
