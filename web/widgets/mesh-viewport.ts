// A canvas with a wgpu MeshViewer behind it: sizes the drawing buffer to the element (device
// pixels), redraws on demand (one frame per animation frame at most), wires the orbit controls.
// A mesh with texture seams is drawn with render vertices (./seams): what comes per mesh vertex
// (positions, colours) is gathered through the split's vertex map, into buffers kept between frames.
import { attachOrbitControls } from './orbit-controls';
import { gather, type SeamSplit } from './seams';
import type { MeshViewer, Renderer, ShadingMode } from '../wasm/renderer';

/** Texture coordinates of a mesh for the checker and grid patterns. */
export interface MeshTexture {
  /** (u, v) per vertex: the mesh's own coordinates. */
  uvs?: Float32Array;
  /** Without uvs: xyz per vertex the solid checker is attached to (a flow's input; default the positions). */
  reference?: Float32Array;
  /** (u, v) with seams (docs/conventions.md#conv-texture-seams): the mesh is drawn with the split's
   *  render vertices and uvs (`uvs` and `reference` unused); positions and colours stay per mesh vertex. */
  split?: SeamSplit;
}

export interface MeshViewport {
  viewer: MeshViewer;
  canvas: HTMLCanvasElement;
  /** Upload a mesh: xyz per vertex, triangles, rgb per vertex (default the base colour). */
  setMesh(positions: Float32Array, indices: Uint32Array, colors?: Float32Array, fit?: boolean, texture?: MeshTexture): void;
  /** New positions (xyz per mesh vertex, any numeric array) and colours (rgb per mesh vertex; empty
   *  or absent: keep them) of the current mesh, through its seam split when it has one. */
  update(positions: ArrayLike<number>, colors?: Float32Array): void;
  /** Colour by `mode`; `checkerScale` = checker cells per unit of (u, v) (per bounding-box diagonal for the solid checker). */
  setShading(mode: ShadingMode, checkerScale?: number): void;
  redraw(): void;
  dispose(): void;
  /** Called after the user moved the camera (to synchronise other viewports). */
  onCamera?: () => void;
}

/** A viewport in `container` drawn by `renderer` (web/wasm/renderer.ts loadRenderer). Rejects with the renderer's message. */
export async function createMeshViewport(renderer: Renderer, container: HTMLElement): Promise<MeshViewport> {
  const canvas = document.createElement('canvas');
  canvas.setAttribute('aria-label', 'mesh viewer: drag to rotate, wheel or pinch to zoom');
  container.append(canvas);
  const size = () => {
    const dpr = Math.min(window.devicePixelRatio || 1, 2);
    const w = Math.max(1, Math.round((container.clientWidth || 640) * dpr));
    const h = Math.max(1, Math.round((container.clientHeight || 480) * dpr));
    return [w, h] as const;
  };
  [canvas.width, canvas.height] = size();
  let viewer: MeshViewer;
  try {
    viewer = await renderer.createViewer(canvas);
  } catch (e) {
    canvas.remove();
    throw e;
  }
  let pending = 0;
  const redraw = () => {
    if (pending) return;
    pending = requestAnimationFrame(() => {
      pending = 0;
      viewer.render();
      canvas.dataset.frames = String(Number(canvas.dataset.frames ?? 0) + 1);
    });
  };
  const ro = new ResizeObserver(() => {
    const [w, h] = size();
    if (w !== canvas.width || h !== canvas.height) {
      canvas.width = w;
      canvas.height = h;
      viewer.resize(w, h);
      redraw();
    }
  });
  ro.observe(container);
  const detach = attachOrbitControls(canvas, {
    orbit: (dx, dy) => viewer.orbit(dx, dy),
    zoom: (f) => viewer.zoom(f),
    changed: () => {
      redraw();
      vp.onCamera?.();
    },
  });
  const none = new Float32Array(0);
  // the current mesh's seam split and the gathered arrays, reused frame after frame
  let split: SeamSplit | undefined;
  let pos32: Float32Array | undefined;
  let col32: Float32Array | undefined;
  const vp: MeshViewport = {
    viewer,
    canvas,
    setMesh(positions, indices, colors, fit = true, texture) {
      split = texture?.split;
      if (split) {
        pos32 = gather(positions, split.vertexOf, 3, pos32);
        col32 = colors?.length ? gather(colors, split.vertexOf, 3, col32) : undefined;
        viewer.setMesh(pos32, split.faces, col32 ?? none, split.uvs, split.vertexOf);
      } else {
        viewer.setMesh(positions, indices, colors ?? none, texture?.uvs ?? none);
        if (!texture?.uvs && texture?.reference) viewer.setSolidReference(texture.reference);
      }
      canvas.dataset.texture = viewer.textureCoordinates;
      canvas.dataset.renderVertices = String(split ? split.vertexOf.length : positions.length / 3);
      if (fit) viewer.fit(positions);
      redraw();
    },
    update(positions, colors) {
      if (split) {
        pos32 = gather(positions, split.vertexOf, 3, pos32);
        col32 = colors?.length ? gather(colors, split.vertexOf, 3, col32) : undefined;
        viewer.update(pos32, col32 ?? none);
      } else viewer.update(positions instanceof Float32Array ? positions : Float32Array.from(positions), colors ?? none);
    },
    setShading(mode, checkerScale) {
      viewer.setShading(mode);
      if (checkerScale !== undefined) viewer.setCheckerScale(checkerScale);
      canvas.dataset.shading = mode;
      redraw();
    },
    redraw,
    dispose() {
      ro.disconnect();
      detach();
      viewer.free();
      canvas.remove();
    },
  };
  return vp;
}
