// A canvas with a wgpu MeshViewer behind it: sizes the drawing buffer to the element (device
// pixels), redraws on demand (one frame per animation frame at most), wires the orbit controls.
import { attachOrbitControls } from './orbit-controls';
import type { MeshViewer, Renderer } from '../wasm/renderer';

export interface MeshViewport {
  viewer: MeshViewer;
  canvas: HTMLCanvasElement;
  setMesh(positions: Float32Array, indices: Uint32Array, colors?: Float32Array, fit?: boolean): void;
  redraw(): void;
  dispose(): void;
  /** Called after the user moved the camera (to synchronise other viewports). */
  onCamera?: () => void;
}

export async function createMeshViewport(
  renderer: Renderer,
  container: HTMLElement,
  backend: string,
): Promise<MeshViewport> {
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
    viewer = await renderer.MeshViewer.create(canvas, backend);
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
  const vp: MeshViewport = {
    viewer,
    canvas,
    setMesh(positions, indices, colors, fit = true) {
      viewer.setMesh(positions, indices, colors ?? new Float32Array(0));
      if (fit) viewer.fit(positions);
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
