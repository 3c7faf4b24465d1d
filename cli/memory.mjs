// Will a command's sparse factorisation fit in WASM's memory? An estimate from the mesh's size alone,
// made before anything is built (docs/huge-meshes.md#huge-estimate), and the choice it leads to:
// run in WASM, run the native build instead (rust/decflow-cli), or say how to build it. Pure
// functions of sizes; cli/auto-native.mjs measures the sizes and acts on the choice.

/** wasm32's linear memory: 4 GiB at most. */
export const WASM_LIMIT_BYTES = 4 * 2 ** 30;

/**
 * Fill of the AMD-ordered Cholesky factor of a vertex-sized cotan system (faer; the pattern of the
 * mesh's edges): stored values nnz(L) ≈ n · (FILL_SLOPE · log₂ n + FILL_OFFSET), the n log n growth
 * of a planar-like graph, fitted to the noisy icospheres of 10k, 41k and 164k vertices (63, 76 and
 * 93 values a vertex). Tori of revolution fill less (47 → 81 a vertex from 8k to 2.1M vertices), so
 * the estimate errs high there (docs/huge-meshes.md#huge-estimate).
 */
export const FILL_SLOPE = 7.5;
export const FILL_OFFSET = -37;

/** WASM bytes per stored factor value: the f64, its u32 row index and faer's workspace (measured:
 * 1731 MB more WASM memory for the 169M values of the 2.1M-vertex torus's factor). */
export const BYTES_PER_FACTOR_VALUE = 10.8;

/**
 * WASM bytes per vertex besides the factors, per command: the OBJ text while it is read (linear
 * memory never shrinks), the mesh, its operators and the solvers' vectors. Measured for MCF (1371 MB
 * with PCG on the 2.1M-vertex torus, plus ~110 bytes of OBJ a vertex) and the conformal flow (3096 MB
 * on the 655k-vertex icosphere, less its two factors); for the DEC solves an estimate from their
 * operators (d0, d1, the Whitney mass of the 3|V| edges for hodge), not a measurement.
 */
export const BYTES_PER_VERTEX = { mcf: 800, conformal: 2700, hodge: 1400, poisson: 600 };

/**
 * Factors of the conformal flow, in scalar factors of the vertex system: the preconditioner's and
 * the Poisson solve's (the preconditioned eigensolver); `--eigen krylov` factors the quaternionic
 * 4|V| system instead of the preconditioner, 4 × 4 blocks: 16 scalar factors.
 */
export const CONFORMAL_FACTORS = { preconditioned: 2, krylov: 17 };

/** The default largest t/(time unit) for which MCF's `auto` solver picks PCG (decflow-solve's DEFAULT_CG_MAX_RATIO). */
export const CG_MAX_RATIO = 30;

/** Stored values of the Cholesky factor of a vertex-sized cotan system on `n` vertices (at least the diagonal). */
export const factorValues = (n) => (n > 0 ? n * Math.max(1, FILL_SLOPE * Math.log2(n) + FILL_OFFSET) : 0);

/**
 * Does this run factor a matrix? The DEC solves (hodge, poisson) and the conformal flow always do;
 * MCF does with `--solver direct`, and under `auto` when the step is large (t ≥ CG_MAX_RATIO time
 * units: the kernels' `choose_solver`), never with `cg`.
 * @param {{command: string, solver?: string, stepRatio?: number}} o
 */
export function factors({ command, solver = 'auto', stepRatio = 0 }) {
  if (command !== 'mcf') return true;
  return solver === 'direct' || (solver === 'auto' && !(stepRatio < CG_MAX_RATIO));
}

/**
 * Estimated peak WASM memory (bytes) of `command` on a mesh of `vertices` vertices.
 * @param {{command: string, vertices: number, solver?: string, stepRatio?: number, eigen?: string}} o
 */
export function wasmBytes(o) {
  const base = (BYTES_PER_VERTEX[o.command] ?? 0) * o.vertices;
  if (!factors(o)) return base;
  const count = o.command === 'conformal' ? (o.eigen === 'krylov' ? CONFORMAL_FACTORS.krylov : CONFORMAL_FACTORS.preconditioned) : 1;
  return base + count * BYTES_PER_FACTOR_VALUE * factorValues(o.vertices);
}

/**
 * What to do: `wasm` when the estimate fits, else `native` when the native build is there, else
 * `advise` (say how to build it, then try WASM: MCF's `auto` falls back to PCG when a factor does
 * not fit, the other commands are refused with the kernels' message).
 * @param {{bytes: number, nativeBuilt: boolean, limit?: number}} o
 * @returns {'wasm' | 'native' | 'advise'}
 */
export function choose({ bytes, nativeBuilt, limit = WASM_LIMIT_BYTES }) {
  if (!(bytes > limit)) return 'wasm';
  return nativeBuilt ? 'native' : 'advise';
}

/** `~N GB` (GiB, as WASM's "4 GB") for a message, one decimal below 10 GB. */
export const gigabytes = (bytes) => `~${(bytes / 2 ** 30).toFixed(bytes < 10 * 2 ** 30 ? 1 : 0)} GB`;

/**
 * The smallest vertex count whose estimate passes the limit for `o` (bisection; the estimate grows
 * with n): files too small to hold that many vertices are never counted.
 * @param {{command: string, solver?: string, stepRatio?: number}} o
 */
export function smallestTooLarge(o, limit = WASM_LIMIT_BYTES) {
  let lo = 0, hi = 2 ** 31;
  if (!(wasmBytes({ ...o, vertices: hi }) > limit)) return Infinity;
  while (hi - lo > 1) {
    const mid = Math.floor((lo + hi) / 2);
    if (wasmBytes({ ...o, vertices: mid }) > limit) hi = mid;
    else lo = mid;
  }
  return hi;
}

/** Fewest bytes an OBJ with `n` vertices can have: `v 0 0 0\n` per vertex. */
export const minObjBytes = (n) => 8 * n;
