// The typed JS API over the kernels wasm: meshes and their DEC operators, Betti numbers of
// simplicial complexes, and each flow as a stepper object. Call `await ready()` once first.
import { guard, loadKernels, type Kernels, type Mesh as WasmMesh } from '../wasm/kernels';
import type { MeshInfo, MeshProblem } from '../wasm/mesh-info';
import type {
  ConformalConstraintsName,
  CurveFlowName,
  CurvePresetName,
  LaplacianName,
  MeshOperatorName,
  NormalizationName,
  SolverName,
  SurfaceExampleName,
  SurfaceFieldName,
  SurfaceFlowName,
} from '../generated/choices';

export type { MeshInfo, MeshProblem };
export type { KernelError } from '../wasm/kernels';
export type { CurveFlowName, CurvePresetName, LaplacianName, NormalizationName, SolverName, SurfaceExampleName, SurfaceFieldName, SurfaceFlowName };

let K: Kernels | undefined;

/** Load the kernels wasm (once per page, shared with the elements). */
export async function ready(): Promise<void> {
  K = await loadKernels();
}

function k(): Kernels {
  if (!K) throw new Error('decflow: call `await ready()` before using the kernels');
  return K;
}

/** Version of the kernels compiled into the wasm. */
export function kernelsVersion(): string {
  return k().kernelsVersion();
}

/** A sparse matrix as (row, col, value) triplets, row-major order. */
export interface SparseMatrix {
  nrows: number;
  ncols: number;
  rows: Uint32Array;
  cols: Uint32Array;
  values: Float64Array;
}

/** DEC operators of a mesh (docs/conventions.md): d, ⋆ (diagonal) and their inverses, Laplacians;
 *  `laplacian:KIND` is any of the kernels' Laplacians (`laplacian:intrinsic-delaunay`). */
export type OperatorName = MeshOperatorName | `laplacian:${LaplacianName}`;

export type SurfaceExample = SurfaceExampleName;

/** A triangle mesh (connectivity and positions). Free it when done (wasm memory). */
export class Mesh {
  private constructor(private readonly m: WasmMesh) {}

  /** Parse an OBJ file (text or bytes); throws `OBJ line N: …` on malformed input. */
  static fromObj(obj: string | Uint8Array): Mesh {
    const bytes = typeof obj === 'string' ? new TextEncoder().encode(obj) : obj;
    return new Mesh(guard('reading the OBJ', () => k().Mesh.fromObjBytes(bytes)));
  }

  /** From flat xyz positions and triangles (three indices each). */
  static fromArrays(positions: ArrayLike<number>, faces: ArrayLike<number>): Mesh {
    return new Mesh(guard('making the mesh', () => k().Mesh.fromArrays(Float64Array.from(positions), Uint32Array.from(faces))));
  }

  /** A generated example surface at `resolution` (icosphere level for the spheres and blobs; the
   *  example's own resolution when omitted). */
  static example(name: SurfaceExample, resolution?: number): Mesh {
    const data = guard('example', () => k().exampleSurface(name, resolution));
    try {
      return Mesh.fromArrays(data.positions, data.faces);
    } finally {
      data.free();
    }
  }

  /** A torus of revolution (radii R, r; nu × nv quads split in two). */
  static torus(R = 1, r = 0.4, nu = 48, nv = 24): Mesh {
    const data = guard('torus', () => k().torusMesh(R, r, nu, nv));
    try {
      return Mesh.fromArrays(data.positions, data.faces);
    } finally {
      data.free();
    }
  }

  get vertexCount(): number {
    return this.m.vertexCount;
  }
  get edgeCount(): number {
    return this.m.edgeCount;
  }
  get faceCount(): number {
    return this.m.faceCount;
  }
  /** xyz interleaved (a copy). */
  get positions(): Float64Array {
    return this.m.positions;
  }
  /** Triangles, three vertex indices each (a copy). */
  get faces(): Uint32Array {
    return this.m.faces;
  }
  /** Edges `[tail, head]` flattened, in the documented numbering. */
  get edges(): Uint32Array {
    return this.m.edges;
  }

  /** Topology and diagnostics: counts, χ, genus, Betti numbers, components, problems. */
  info(): MeshInfo {
    return JSON.parse(guard('mesh info', () => this.m.infoJson())) as MeshInfo;
  }

  /** Betti numbers (β0, β1, β2). */
  betti(): number[] {
    return this.info().betti;
  }

  /** One DEC operator as a sparse matrix. */
  operator(name: OperatorName): SparseMatrix {
    const t = guard(`operator ${name}`, () => k().meshOperator(this.m, name));
    try {
      return { nrows: t.nrows, ncols: t.ncols, rows: t.rows, cols: t.cols, values: t.values };
    } finally {
      t.free();
    }
  }

  /** OBJ text at full precision. */
  toObj(): string {
    return this.m.toObj();
  }

  free(): void {
    this.m.free();
  }
}

/** Face counts, Euler characteristic and Betti numbers of an abstract simplicial complex. */
export interface ComplexInfo {
  fVector: number[];
  eulerCharacteristic: number;
  betti: number[];
}

/** A simplicial complex (dimension ≤ 3) from its maximal simplices, e.g. `[[0, 1, 2], [2, 3]]`. */
export function complex(simplices: readonly (readonly number[])[]): ComplexInfo {
  const sizes = Uint32Array.from(simplices.map((s) => s.length));
  const vertices = Uint32Array.from(simplices.flat());
  const j = JSON.parse(guard('complex', () => k().complexJson(sizes, vertices))) as { f_vector: number[]; euler_characteristic: number; betti: number[] };
  return { fVector: j.f_vector, eulerCharacteristic: j.euler_characteristic, betti: j.betti };
}

/** A preset closed curve with n points (x, y interleaved). */
export function curvePreset(name: CurvePresetName, n = 128): Float64Array {
  return guard('preset', () => k().curvePreset(name, n));
}

/** One of the kernels' curve flows: `positions` (explicit flow of ∫κ² ds on the vertices),
 *  `isometric` (curvature space, the curve may open), `isometric-closed` (constrained to stay
 *  closed), `isometric-first-order`, `isometric-poisson`. */
export type CurveFlowKind = CurveFlowName;

export interface CurveReport {
  step: number;
  energy: number;
  length: number;
  closureError: number;
  turningNumber: number;
  maxEdgeLengthChange: number;
}

/** One curve flow as a stepper: `step(τ)` advances it, `points` is the current curve. */
export class CurveFlow {
  private readonly f: InstanceType<Kernels['CurveFlow']>;

  constructor(points: ArrayLike<number>, readonly kind: CurveFlowKind) {
    this.f = guard('starting the flow', () => new (k().CurveFlow)(Float64Array.from(points), JSON.stringify({ flow: kind })));
  }

  /** One step of raw size τ (world units for `positions`; in (0, 1) for the isometric flows). */
  step(tau: number): CurveReport {
    return toCurveReport(guard('a flow step', () => this.f.step(tau)));
  }

  /** `count` steps; for `positions`, τ is a fraction of the estimated maximum stable step. */
  run(count: number, tau: number): CurveReport {
    let r = this.report();
    for (let i = 0; i < count; i++) r = this.step(this.kind === 'positions' ? tau * this.tauMax() : tau);
    return r;
  }

  /** Estimated maximum stable step (1 for the isometric flows). */
  tauMax(): number {
    return guard('estimating the stable step', () => this.f.tauMax());
  }

  report(): CurveReport {
    return toCurveReport(this.f.report());
  }

  /** Current points, x, y interleaved. */
  get points(): Float64Array {
    return this.f.points();
  }

  free(): void {
    this.f.free();
  }
}

function toCurveReport(json: string): CurveReport {
  const r = JSON.parse(json) as { step: number; energy: number; length: number; closure_error: number; turning_number: number; max_edge_length_change: number };
  return { step: r.step, energy: r.energy, length: r.length, closureError: r.closure_error, turningNumber: r.turning_number, maxEdgeLengthChange: r.max_edge_length_change };
}

export interface SurfaceFlowOptions {
  /** The flow: implicit mean curvature flow (default) or the conformal flow (closed surfaces). */
  flow: SurfaceFlowName;
  /** MCF: the Laplacian. */
  laplacian: LaplacianName;
  /** MCF: keep the Laplacian of the input mesh (linear flow) instead of rebuilding it every step. */
  fixedLaplacian: boolean;
  /** MCF: what is restored after each step. */
  normalize: NormalizationName;
  /** MCF: hold the boundary vertices. */
  fixBoundary: boolean;
  /** MCF: the linear solver. */
  solver: SolverName;
  /** Conformal: what the flow direction is projected off (docs/conformal.md#conformal-constraint-sets). */
  constraints: ConformalConstraintsName;
}

export interface SurfaceReport {
  step: number;
  volume: number;
  area: number;
  willmore: number;
  [key: string]: unknown;
}

/** What the API changes from the kernels' defaults: MCF restores the volume. */
const SURFACE_DEFAULTS: Partial<SurfaceFlowOptions> = { normalize: 'volume' };

/** A surface flow as a stepper: implicit mean curvature flow (backward Euler) of a triangle mesh
 *  with any of the kernels' Laplacians, or the conformal flow (`{flow: 'conformal'}`). */
export class SurfaceFlow {
  private readonly f: InstanceType<Kernels['SurfaceFlow']>;
  readonly options: Partial<SurfaceFlowOptions>;

  constructor(mesh: Mesh | { positions: ArrayLike<number>; faces: ArrayLike<number> }, options: Partial<SurfaceFlowOptions> = {}) {
    const o = (this.options =
      options.flow === 'conformal'
        ? { flow: 'conformal', ...(options.constraints ? { constraints: options.constraints } : {}) }
        : { ...SURFACE_DEFAULTS, ...options });
    const pos = Float64Array.from(mesh.positions), faces = Uint32Array.from(mesh.faces);
    this.f = guard('starting the flow', () => new (k().SurfaceFlow)(pos, faces, JSON.stringify(o)));
  }

  /** One step of the scale-free size t: in units of h² (the mean squared edge length) for MCF with a
   *  length² Laplacian, of 1 for the umbrella; τ itself for the conformal flow. */
  step(t = 1): SurfaceReport {
    return this.stepWorld(t * this.f.timeUnit());
  }

  /** One step of size t in world units (τ for the conformal flow). */
  stepWorld(t: number): SurfaceReport {
    return JSON.parse(guard('a flow step', () => this.f.step(t))) as SurfaceReport;
  }

  report(): SurfaceReport {
    return JSON.parse(this.f.state()) as SurfaceReport;
  }

  get positions(): Float64Array {
    return this.f.positions();
  }

  /** Signed mean curvature per vertex (a sphere has H = 1/r > 0). */
  meanCurvature(): Float64Array {
    return this.f.field('mean-curvature')!;
  }

  /** Distance of each vertex from its input position. */
  displacement(): Float64Array {
    return this.f.field('displacement')!;
  }

  /** A per-vertex field by name, or undefined when the flow has none (distortion: conformal only). */
  field(name: SurfaceFieldName): Float64Array | undefined {
    return guard('a field', () => this.f.field(name));
  }

  reset(): void {
    this.f.reset();
  }

  free(): void {
    this.f.free();
  }
}
