// The Surfaces lab's 3D views: the renderer wasm (loaded once), one viewport per panel, one camera
// shared by all of them (a drag in one moves every view), the camera fitted to the mesh (on a new
// mesh, when the normalisation changes, on demand, and when the mesh outgrows the view), highlighted problems drawn in every view, and
// the message that replaces a view when there is no GPU.
import { loadRenderer, type Renderer } from '../../wasm/renderer';
import { problemVertices, type MeshProblem } from '../../wasm/mesh-info';
import type { GpuReport } from '../../app/lab';
import { createMeshViewport } from '../../widgets/mesh-viewport';
import type { FlowPanel } from './flow-panel';
import type { LoadedMesh, PanelMesh } from './state';
import { isTexture, type Coloring } from './settings';

const BASE = [0.8, 0.62, 0.38];
const MARK = [0.9, 0.12, 0.1];

function unavailable(container: HTMLElement, why: string, first: boolean): void {
  const box = document.createElement('div');
  box.className = 'message';
  if (first) box.id = 'gpu-unavailable';
  box.setAttribute('role', 'alert');
  const h = document.createElement('h3');
  h.textContent = '3D view unavailable';
  const p = document.createElement('p');
  p.textContent = `This browser gave decflow neither WebGPU nor WebGL2, so meshes cannot be drawn here. ${why}`;
  const p2 = document.createElement('p');
  p2.textContent = 'Flows still run (numbers and plots below); the Curves lab and the command-line tool work too.';
  box.append(h, p, p2);
  container.replaceChildren(box);
}

/** Per-vertex colours marking a problem's vertices, or undefined for the plain mesh. */
export function highlightColors(mesh: PanelMesh, problem: MeshProblem | null): Float32Array | undefined {
  if (!problem) return undefined;
  const n = mesh.positions.length / 3;
  const c = new Float32Array(3 * n);
  for (let i = 0; i < n; i++) c.set(BASE, 3 * i);
  for (const v of problemVertices(problem, mesh.faces)) if (v < n) c.set(MARK, 3 * v);
  return c;
}

/** The bounding sphere the renderer frames (box centre, largest distance from it). */
export function boundingSphere(positions: Float64Array): { c: [number, number, number]; r: number } {
  const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i + 2 < positions.length; i += 3)
    for (let k = 0; k < 3; k++) {
      const v = positions[i + k];
      if (v < lo[k]) lo[k] = v;
      if (v > hi[k]) hi[k] = v;
    }
  const c: [number, number, number] = [0, 1, 2].map((k) => 0.5 * (lo[k] + hi[k])) as [number, number, number];
  let r2 = 0;
  for (let i = 0; i + 2 < positions.length; i += 3) r2 = Math.max(r2, (positions[i] - c[0]) ** 2 + (positions[i + 1] - c[1]) ** 2 + (positions[i + 2] - c[2]) ** 2);
  return { c, r: Math.sqrt(r2) };
}

type Sphere = { c: [number, number, number]; r: number };

/** A sphere holding every one of `spheres` (centre: the middle of their boxes). */
export function enclosing(spheres: readonly Sphere[]): Sphere {
  const lo = [0, 1, 2].map((k) => Math.min(...spheres.map((s) => s.c[k] - s.r)));
  const hi = [0, 1, 2].map((k) => Math.max(...spheres.map((s) => s.c[k] + s.r)));
  const c = [0, 1, 2].map((k) => 0.5 * (lo[k] + hi[k])) as [number, number, number];
  const r = Math.max(...spheres.map((s) => Math.hypot(s.c[0] - c[0], s.c[1] - c[1], s.c[2] - c[2]) + s.r));
  return { c, r };
}

/** Six points whose bounding sphere (as the renderer's fit computes it) is `s`. */
function spherePoints(s: Sphere): Float32Array {
  const out = new Float32Array(18);
  for (let k = 0; k < 3; k++)
    for (const [j, sign] of [[0, 1], [1, -1]] as const) {
      const i = 3 * (2 * k + j);
      out.set(s.c, i);
      out[i + k] += sign * s.r;
    }
  return out;
}

/** The camera follows the mesh: a refit once its bounding sphere has grown past this factor of
 *  the framed one, shrunk below its inverse squared, or its centre moved by this share of the radius. */
export const FOLLOW_GROW = 1.2;
export const FOLLOW_MOVE = 0.25;

export function needsRefit(framed: { c: number[]; r: number }, now: { c: number[]; r: number }): boolean {
  if (!(now.r > 0) || !Number.isFinite(now.r)) return false;
  const moved = Math.hypot(now.c[0] - framed.c[0], now.c[1] - framed.c[1], now.c[2] - framed.c[2]);
  return now.r > FOLLOW_GROW * framed.r || now.r < framed.r / FOLLOW_GROW ** 2 || moved > FOLLOW_MOVE * framed.r;
}

/** A drawable mesh: float32 positions, triangles, optional per-vertex colours. */
export interface Drawn {
  positions: Float32Array;
  faces: Uint32Array;
  colors?: Float32Array;
}

/** `mesh` as drawn with `problem` highlighted: its vertices coloured, and each marked vertex that
 *  lies in no face (an unreferenced vertex, invisible on the surface) drawn as a small octahedron
 *  in the mark colour, its size 3 % of the mesh's bounding radius. */
export function highlighted(mesh: PanelMesh, problem: MeshProblem | null): Drawn {
  const colors = highlightColors(mesh, problem);
  const base: Drawn = { positions: new Float32Array(mesh.positions), faces: mesh.faces, colors };
  if (!problem) return base;
  const n = mesh.positions.length / 3;
  const inFace = new Uint8Array(n);
  for (const v of mesh.faces) inFace[v] = 1;
  const lone = problemVertices(problem, mesh.faces).filter((v) => v < n && !inFace[v]);
  if (!lone.length) return base;
  const s = 0.03 * (boundingSphere(mesh.positions).r || 1);
  const dirs = [[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]];
  const tris = [[0, 2, 4], [2, 1, 4], [1, 3, 4], [3, 0, 4], [2, 0, 5], [1, 2, 5], [3, 1, 5], [0, 3, 5]];
  const positions = new Float32Array(3 * (n + 6 * lone.length));
  positions.set(base.positions);
  const faces = new Uint32Array(mesh.faces.length + 24 * lone.length);
  faces.set(mesh.faces);
  const cols = new Float32Array(positions.length);
  cols.set(colors!);
  lone.forEach((v, k) => {
    const o = n + 6 * k;
    dirs.forEach((d, j) => {
      for (let c = 0; c < 3; c++) positions[3 * (o + j) + c] = mesh.positions[3 * v + c] + s * d[c];
      cols.set(MARK, 3 * (o + j));
    });
    tris.forEach((t, j) => faces.set(t.map((x) => o + x), mesh.faces.length + 24 * k + 3 * j));
  });
  return { positions, faces, colors: cols };
}

export class Views {
  private renderer?: Renderer;
  /** The bounding sphere the views were last framed on. */
  private framed?: { c: [number, number, number]; r: number };
  private error?: string;
  readonly loaded: Promise<void>;

  constructor(private readonly panels: () => readonly FlowPanel[]) {
    this.loaded = loadRenderer().then(
      (r) => void (this.renderer = r),
      (e) => void (this.error = e instanceof Error ? e.message : String(e)),
    );
  }

  /** Give `p` a viewport (or the no-GPU message), with the other views' camera. */
  async attach(p: FlowPanel): Promise<void> {
    await this.loaded;
    if (!this.renderer) return unavailable(p.viewHost, this.error ?? 'no renderer', p.index === 0);
    try {
      p.viewport = await createMeshViewport(this.renderer, p.viewHost);
      p.viewport.onCamera = () => this.syncFrom(p);
      const other = this.panels().find((q) => q !== p && q.viewport);
      if (other) p.viewport.viewer.setCamera(other.viewport!.viewer.getCamera());
    } catch (e) {
      this.error = e instanceof Error ? e.message : String(e);
      unavailable(p.viewHost, this.error, p.index === 0);
    }
  }

  /** Draw `mesh` (the panel's current state, or the input) in `p`; `fit` frames it. */
  show(p: FlowPanel, mesh: PanelMesh & Pick<LoadedMesh, 'texture'>, highlight: MeshProblem | null, wireframe: boolean, fit: boolean, coloring: Coloring = 'none'): void {
    if (!p.viewport) return;
    const m = p.flow.current ?? mesh;
    const d = highlighted(m, highlight);
    // the texture belongs to the input mesh: its own (u, v) split at the seams, else a solid
    // checker of its positions; highlight colours are gathered through the split like the positions
    const texture = d.positions.length === mesh.positions.length ? { split: mesh.texture, reference: new Float32Array(mesh.positions) } : undefined;
    p.viewport.setMesh(d.positions, d.faces, d.colors, fit, texture);
    p.viewport.setShading(isTexture(coloring) && !highlight && texture ? coloring : 'colors');
    if (fit && p === this.panels().find((q) => q.viewport)) this.framed = boundingSphere(m.positions);
    p.viewport.viewer.setWireframe(wireframe);
    p.viewHost.dataset.ready = 'true';
  }

  /** Frame every view on its panel's current mesh, with one camera: the first panel's fit. */
  fit(): void {
    const ps = this.panels().filter((p) => p.viewport && p.flow.current);
    if (!ps.length) return;
    const all = enclosing(ps.map((p) => boundingSphere(p.flow.current!.positions)));
    this.framed = all;
    const first = ps[0];
    first.viewport!.viewer.fit(spherePoints(all));
    first.viewport!.redraw();
    this.syncFrom(first);
  }

  /** After a step: refit when the panels' meshes together have outgrown (or left) the framed
   *  sphere, as volume normalisation does to a thinning torus. One camera frames every panel. */
  follow(): void {
    const ps = this.panels().filter((p) => p.viewport && p.flow.current);
    if (!ps.length || !this.framed) return;
    if (needsRefit(this.framed, enclosing(ps.map((p) => boundingSphere(p.flow.current!.positions))))) this.fit();
  }

  private syncFrom(from: FlowPanel): void {
    const cam = from.viewport!.viewer.getCamera();
    for (const p of this.panels()) if (p !== from && p.viewport) (p.viewport.viewer.setCamera(cam), p.viewport.redraw());
  }

  /** What the views got, for the status line. */
  report(): GpuReport {
    const v = this.panels().find((p) => p.viewport)?.viewport?.viewer;
    return v ? { backend: v.backend, reason: v.reason, adapter: v.adapter } : { error: this.error ?? 'no viewport' };
  }
}
