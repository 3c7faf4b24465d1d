// The input mesh's own texture coordinates as the views draw them (docs/conventions.md#conv-texture-seams):
// an opened OBJ's `vt` per corner (one render vertex per distinct (vertex, vt) pair), or an
// example's chart (the kernels' per-vertex (u, v), unwrapped per triangle across its periodic
// seams); neither: undefined, and the texture patterns are a solid checker of the input positions.
// Made once per mesh: the coordinates belong to the input and never change under a flow.
import { SURFACE_EXAMPLE } from '../../generated/choices';
import type { Mesh } from '../../wasm/surface-kernels';
import { splitChart, splitCorners, type SeamSplit, type UvChart } from '../../widgets/seams';

/** An example's texture coordinates: (u, v) per vertex and how they wrap. */
export interface ChartUv {
  uvs: Float64Array;
  chart: UvChart;
}

/** How example `name`'s (u, v) wrap (the kernels' `uv_chart`), or undefined when it has none. */
export function exampleChart(name: string): UvChart | undefined {
  const c = SURFACE_EXAMPLE.choices.find((e) => e.name === name);
  return (c?.uv_chart ?? undefined) as UvChart | undefined;
}

/** The render split of the mesh `positions`, `faces`: from `chart` when given, else from the
 *  OBJ's texture coordinates in `mesh` (the kernels' Mesh) when it kept them, else undefined. */
export function meshTexture(positions: Float64Array, faces: Uint32Array, mesh: Mesh, chart?: ChartUv): SeamSplit | undefined {
  if (chart) return splitChart(positions, faces, chart.uvs, chart.chart);
  if (!mesh.hasUvs) return undefined;
  return splitCorners(faces, mesh.cornerUvs!, mesh.texcoordCorners!);
}
