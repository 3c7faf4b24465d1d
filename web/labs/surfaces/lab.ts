// Surfaces lab: pick a generated example or open / drop an OBJ file, see it drawn by wgpu, read
// its topology and problems in the info panel, highlight offending simplices.
import { guard, type Kernels, type Mesh } from '../../wasm/kernels';
import { backendPreference, loadRenderer } from '../../wasm/renderer';
import { attachFileDrop } from '../../widgets/file-drop';
import { createMeshViewport, type MeshViewport } from '../../widgets/mesh-viewport';
import { renderInfoPanel } from './info-panel';
import { problemVertices, type MeshInfo, type MeshProblem } from './mesh-info';
import { EXAMPLES, loadExample } from './examples';

export interface GpuReport {
  backend?: string;
  reason?: string;
  adapter?: string;
  error?: string;
}

export interface SurfacesLab {
  show(): void;
  gpu: Promise<GpuReport>;
}

/** The lab's state, in one place. */
interface SurfaceState {
  name: string;
  positions: Float64Array;
  faces: Uint32Array;
  info: MeshInfo;
  highlight: MeshProblem | null;
}

const BASE = [0.8, 0.62, 0.38];
const MARK = [0.9, 0.12, 0.1];

function unavailable(container: HTMLElement, why: string): void {
  const box = document.createElement('div');
  box.className = 'message';
  box.id = 'gpu-unavailable';
  box.setAttribute('role', 'alert');
  const h = document.createElement('h3');
  h.textContent = '3D view unavailable';
  const p = document.createElement('p');
  p.textContent = `This browser gave decflow neither WebGPU nor WebGL2, so meshes cannot be drawn here. ${why}`;
  const p2 = document.createElement('p');
  p2.textContent =
    'Try a current Chrome, Edge or Firefox with hardware acceleration enabled. Mesh information below, the Curves lab and the command-line tool still work.';
  box.append(h, p, p2);
  container.replaceChildren(box);
}

export function createSurfacesLab(root: HTMLElement, kernels: Kernels): SurfacesLab {
  const bar = document.createElement('div');
  bar.className = 'toolbar';
  const title = document.createElement('h2');
  title.textContent = 'Surfaces';
  const select = document.createElement('select');
  select.id = 'surface-example';
  select.setAttribute('aria-label', 'example mesh');
  for (const [id, ex] of Object.entries(EXAMPLES)) select.append(new Option(ex.label, id));
  const message = document.createElement('span');
  message.className = 'lab-message';
  message.id = 'surface-message';
  message.setAttribute('role', 'status');
  const body = document.createElement('div');
  body.className = 'lab-body';
  const view = document.createElement('div');
  view.className = 'viewport';
  view.id = 'surface-viewport';
  const aside = document.createElement('aside');
  aside.className = 'info-panel';
  aside.id = 'mesh-info';
  body.append(view, aside);
  const picker = attachFileDrop(root, {
    accept: '.obj,text/plain',
    label: 'Open OBJ…',
    onFile: (name, bytes) => loadObj(name, bytes),
  });
  const hint = document.createElement('span');
  hint.className = 'hint';
  hint.textContent = 'or drop an .obj file here · drag to rotate, wheel to zoom';
  bar.append(title, select, picker, hint, message);
  root.append(bar, body);

  let state: SurfaceState | undefined;
  let viewport: MeshViewport | undefined;

  const colors = (s: SurfaceState): Float32Array | undefined => {
    if (!s.highlight) return undefined;
    const n = s.positions.length / 3;
    const c = new Float32Array(3 * n);
    for (let i = 0; i < n; i++) c.set(BASE, 3 * i);
    for (const v of problemVertices(s.highlight, s.faces)) if (v < n) c.set(MARK, 3 * v);
    return c;
  };
  const draw = (fit: boolean) => {
    if (!state || !viewport) return;
    viewport.setMesh(new Float32Array(state.positions), state.faces, colors(state), fit);
    view.dataset.ready = 'true';
  };
  const setMesh = (name: string, mesh: Mesh) => {
    const info = JSON.parse(mesh.infoJson()) as MeshInfo;
    state = { name, positions: mesh.positions, faces: mesh.faces, info, highlight: null };
    mesh.free();
    root.dataset.mesh = name;
    renderInfoPanel(aside, name, info, (p) => {
      if (!state) return;
      state.highlight = p;
      draw(false);
    });
    draw(true);
  };
  const report = (text: string, isError = false) => {
    message.textContent = text;
    message.classList.toggle('err', isError);
  };
  function loadObj(name: string, bytes: Uint8Array) {
    try {
      setMesh(name, guard('reading the OBJ file', () => kernels.Mesh.fromObjBytes(bytes)));
      report(`loaded ${name}`);
      select.value = '';
    } catch (e) {
      // Bad input loses nothing: the previous mesh stays on screen.
      report(`${name}: ${e instanceof Error ? e.message : String(e)}`, true);
    }
  }
  const showExample = (id: string) => {
    try {
      setMesh(EXAMPLES[id].label, loadExample(kernels, id));
      report('');
    } catch (e) {
      report(e instanceof Error ? e.message : String(e), true);
    }
  };
  select.addEventListener('change', () => select.value && showExample(select.value));
  showExample(select.value);

  const gpu: Promise<GpuReport> = (async () => {
    try {
      const renderer = await loadRenderer();
      viewport = await createMeshViewport(renderer, view, backendPreference());
      draw(true);
      return { backend: viewport.viewer.backend, reason: viewport.viewer.reason, adapter: viewport.viewer.adapter };
    } catch (e) {
      const why = e instanceof Error ? e.message : String(e);
      unavailable(view, why);
      return { error: why };
    }
  })();

  return {
    show() {
      viewport?.redraw();
    },
    gpu,
  };
}
