// The library's mesh viewer (docs/api.md#mesh-viewer), loaded on first use: a page with only
// curve elements never downloads its script, and the renderer's wasm comes only with loadRenderer().
import type { Renderer } from '../wasm/renderer';
import type { MeshViewport } from '../widgets/mesh-viewport';

export type { MeshViewer, Renderer, ShadingMode } from '../wasm/renderer';
export type { MeshTexture, MeshViewport } from '../widgets/mesh-viewport';
// texture seams (docs/conventions.md#conv-texture-seams): small and pure, so not loaded lazily
export { gather, splitChart, splitCorners } from '../widgets/seams';
export type { SeamSplit, UvChart } from '../widgets/seams';

/** Choose the backend (`auto`, `webgpu`, `webgl2`; default from `?backend=` on the page URL) and load its renderer. */
export async function loadRenderer(preference?: string): Promise<Renderer> {
  return (await import('../wasm/renderer')).loadRenderer(preference);
}

/** A canvas in `container` with a viewer of `renderer`, orbit and zoom by pointer. */
export async function createMeshViewport(renderer: Renderer, container: HTMLElement): Promise<MeshViewport> {
  return (await import('../widgets/mesh-viewport')).createMeshViewport(renderer, container);
}
