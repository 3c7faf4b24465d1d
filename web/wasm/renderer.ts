// Loads the wgpu renderer on demand (docs/building.md#build-renderer). rust/decflow-render is built
// twice: a small WebGPU-only module and a WebGL2 module (wgpu-core and naga, several times the
// bytes). The backend is chosen first (./backend-choice), then only its module is fetched, so a
// WebGPU browser never downloads the WebGL2 one. Nothing here imports a renderer module statically:
// a page that never calls loadRenderer() (the Curves lab) loads none of it.
import webgpuWasm from '../pkg/render-webgpu/decflow_render_webgpu_bg.wasm?url';
import webgl2Wasm from '../pkg/render-webgl2/decflow_render_webgl2_bg.wasm?url';
import { chooseBackend, parsePreference, type BackendChoice, type BackendName, type BackendProbe } from './backend-choice';
import { importError, initWasm } from './load';

/** How the surface is coloured (the renderer's `shadingModes()`, src/shading.rs). */
export type ShadingMode = 'plain' | 'colors' | 'checker' | 'grid';

/** One viewer on one canvas (the renderer's MeshViewer; both builds have the same API). */
export interface MeshViewer {
  /** 'WebGPU' or 'WebGL2'. */
  readonly backend: string;
  /** Why this backend was chosen. */
  readonly reason: string;
  /** The adapter's description where wgpu has one (WebGL2), else ''. */
  readonly adapter: string;
  /** 'uv' (the mesh's own) or 'solid' (a 3D checker of reference positions). */
  readonly textureCoordinates: string;
  /** xyz per vertex, triangles, rgb per vertex or empty, (u, v) per vertex or empty, and where a
   *  texture seam split vertices into copies, the mesh vertex of each (copies share a normal). */
  setMesh(positions: Float32Array, indices: Uint32Array, colors: Float32Array, uvs: Float32Array, weld?: Uint32Array): void;
  /** New positions (same vertex count), and colours unless empty; texture coordinates kept. */
  update(positions: Float32Array, colors: Float32Array): void;
  setUvs(uvs: Float32Array): void;
  /** xyz per vertex: the positions the solid checker is attached to (e.g. a flow's input). */
  setSolidReference(positions: Float32Array): void;
  setShading(mode: ShadingMode): void;
  /** Checker cells per unit of (u, v), or per bounding-box diagonal for the solid checker; > 0. */
  setCheckerScale(scale: number): void;
  setWireframe(on: boolean): void;
  fit(positions: Float32Array): void;
  orbit(dx: number, dy: number): void;
  zoom(factor: number): void;
  /** [target x, y, z, distance, yaw, pitch] */
  getCamera(): Float32Array;
  setCamera(camera: Float32Array): void;
  resize(width: number, height: number): void;
  render(): void;
  free(): void;
}

/** What a renderer module exports (the wasm-bindgen glue of either build). */
interface RendererModule {
  default: (o: { module_or_path: Response }) => Promise<unknown>;
  MeshViewer: { create(canvas: HTMLCanvasElement, backend: string, reason: string): Promise<MeshViewer> };
  rendererVersion(): string;
  rendererBackends(): string[];
  shadingModes(): string[];
}

/** The loaded renderer for the chosen backend. */
export interface Renderer extends BackendChoice {
  version: string;
  /** The shading modes this build knows (same in both builds). */
  shadingModes: string[];
  /** A viewer on `canvas`; rejects with a readable message when the backend cannot draw there. */
  createViewer(canvas: HTMLCanvasElement): Promise<MeshViewer>;
}

const MODULES: Record<BackendName, { glue: () => Promise<unknown>; wasm: string; what: string }> = {
  webgpu: {
    glue: () => import('../pkg/render-webgpu/decflow_render_webgpu.js'),
    wasm: webgpuWasm,
    what: 'the WebGPU renderer wasm',
  },
  webgl2: {
    glue: () => import('../pkg/render-webgl2/decflow_render_webgl2.js'),
    wasm: webgl2Wasm,
    what: 'the WebGL2 renderer wasm',
  },
};

async function loadModule(backend: BackendName): Promise<RendererModule> {
  const m = MODULES[backend];
  let mod: RendererModule;
  try {
    mod = (await m.glue()) as RendererModule;
  } catch (e) {
    throw importError(`${m.what}'s script`, e);
  }
  await initWasm(mod.default, m.wasm, m.what);
  return mod;
}

const loading = new Map<string, Promise<Renderer>>();

/**
 * Choose the backend for `preference` (`auto`, `webgpu`, `webgl2`; default from the page URL)
 * and load its renderer, once per preference.
 * @throws Error when no backend is available (the message says why) or LoadError when a file did not load.
 */
export function loadRenderer(preference: string = backendPreference(), probe?: BackendProbe): Promise<Renderer> {
  let p = loading.get(preference);
  if (!p) {
    p = (async () => {
      const choice = await chooseBackend(parsePreference(preference), probe);
      const mod = await loadModule(choice.backend);
      return {
        ...choice,
        version: mod.rendererVersion(),
        shadingModes: mod.shadingModes(),
        createViewer: (canvas: HTMLCanvasElement) => mod.MeshViewer.create(canvas, choice.backend, choice.reason),
      };
    })();
    p.catch(() => loading.delete(preference));
    loading.set(preference, p);
  }
  return p;
}

/** `?backend=webgpu|webgl2|auto` on the page URL picks the backend (tests force WebGL2 this way). */
export function backendPreference(search: string = location.search): string {
  return new URLSearchParams(search).get('backend') ?? 'auto';
}
