// Texture seams for the renderer (docs/conventions.md#conv-texture-seams): a mesh whose texture
// coordinates are given per triangle corner (an OBJ's `vt`, or a periodic chart unwrapped per
// triangle) is drawn with *render vertices*, one per distinct (vertex, corner (u, v)) pair, so no
// triangle interpolates across a seam. Everything given per mesh vertex (positions of every flow
// step, colour fields, highlights) reaches the render vertices through `vertexOf`. Pure: typed
// arrays in and out, no DOM, no GPU.

/** A mesh's render vertices: each a copy of one mesh vertex with its own (u, v). */
export interface SeamSplit {
  /** The mesh vertex of each render vertex (the renderer sums normals over copies of one vertex). */
  vertexOf: Uint32Array;
  /** The mesh's triangles, in the same order, over render vertices. */
  faces: Uint32Array;
  /** (u, v) per render vertex. */
  uvs: Float32Array;
}

/** How a chart's (u, v) wrap (the kernels' `uv_chart` of an example): `torus` — u and v periodic
 *  with period 1; `sphere` — u (longitude) periodic, v (colatitude) in [0, 1] with the poles at
 *  v = 0 and 1, where u is undefined. */
export type UvChart = 'torus' | 'sphere';

/** A vertex whose v lies this close to 0 or 1 is a pole of a sphere chart. */
export const POLE_EPS = 1e-9;

/** A periodic coordinate of one triangle's three corners, unwrapped in place: a corner more than ½
 *  below the largest gets 1 added (the triangle crosses the seam). */
function unwrap3(x: Float64Array): void {
  const m = Math.max(x[0], x[1], x[2]);
  for (let k = 0; k < 3; k++) if (m - x[k] > 0.5) x[k] += 1;
}

/**
 * Corner (u, v) of per-vertex chart coordinates, unwrapped per triangle (docs/conventions.md#conv-texture-seams):
 * every periodic coordinate by `unwrap3`; on a `sphere` chart a pole corner (v within POLE_EPS of
 * 0 or 1) takes the mean u of the triangle's other corners (its own u is arbitrary). Returns 6
 * numbers a triangle. Throws when `uvs` does not have 2 numbers per vertex of `faces`.
 */
export function unwrapCorners(faces: Uint32Array, uvs: ArrayLike<number>, chart: UvChart): Float32Array {
  const nv = uvs.length / 2;
  if (!Number.isInteger(nv)) throw new Error(`uvs must have 2 numbers per vertex, got ${uvs.length}`);
  const out = new Float32Array(2 * faces.length);
  const u = new Float64Array(3), v = new Float64Array(3);
  const pole = [false, false, false];
  for (let t = 0; t + 2 < faces.length; t += 3) {
    for (let k = 0; k < 3; k++) {
      const i = faces[t + k];
      if (i >= nv) throw new Error(`face ${t / 3} refers to vertex ${i}, but uvs has ${nv} vertices`);
      u[k] = uvs[2 * i];
      v[k] = uvs[2 * i + 1];
      pole[k] = chart === 'sphere' && (v[k] <= POLE_EPS || v[k] >= 1 - POLE_EPS);
    }
    const poles = +pole[0] + +pole[1] + +pole[2];
    const others = poles === 1 || poles === 2 ? [0, 1, 2].filter((k) => !pole[k]) : [];
    if (others.length) {
      // unwrap the regular corners among themselves, then give each pole their mean
      const w = new Float64Array(others.map((k) => u[k]));
      const m = Math.max(...w);
      const mean = Array.from(w, (x) => (m - x > 0.5 ? x + 1 : x)).reduce((s, x) => s + x, 0) / w.length;
      for (let k = 0; k < 3; k++) u[k] = pole[k] ? mean : u[k];
    }
    unwrap3(u);
    if (chart === 'torus') unwrap3(v);
    for (let k = 0; k < 3; k++) {
      out[2 * (t + k)] = u[k];
      out[2 * (t + k) + 1] = v[k];
    }
  }
  return out;
}

/**
 * Render vertices of per-corner texture coordinates: one per distinct (vertex, key) pair, where a
 * corner's key is `keys[c]` when given (an OBJ's vt index) and its (u, v) bit pattern (as float32)
 * otherwise. `cornerUvs` has 6 numbers a triangle of `faces`. Render vertices come in the order of
 * their first corner. Throws on mismatched lengths.
 */
export function splitCorners(faces: Uint32Array, cornerUvs: ArrayLike<number>, keys?: ArrayLike<number>): SeamSplit {
  if (cornerUvs.length !== 2 * faces.length) throw new Error(`cornerUvs must have 2 numbers per corner (${2 * faces.length}), got ${cornerUvs.length}`);
  if (keys && keys.length !== faces.length) throw new Error(`keys must have one number per corner (${faces.length}), got ${keys.length}`);
  let nv = 0;
  for (const i of faces) nv = Math.max(nv, i + 1);
  const uv32 = Float32Array.from(cornerUvs);
  const bits = new Uint32Array(uv32.buffer);
  // per mesh vertex, a linked list of its render vertices (head, next), compared by key
  const head = new Int32Array(nv).fill(-1);
  const next = new Int32Array(faces.length);
  const vertexOf = new Uint32Array(faces.length);
  const first = new Uint32Array(faces.length); // the corner that made each render vertex
  const out = new Uint32Array(faces.length);
  let n = 0;
  const same = (c: number, d: number) => (keys ? keys[c] === keys[d] : bits[2 * c] === bits[2 * d] && bits[2 * c + 1] === bits[2 * d + 1]);
  for (let c = 0; c < faces.length; c++) {
    const v = faces[c];
    let r = head[v];
    while (r >= 0 && !same(first[r], c)) r = next[r];
    if (r < 0) {
      r = n++;
      vertexOf[r] = v;
      first[r] = c;
      next[r] = head[v];
      head[v] = r;
    }
    out[c] = r;
  }
  const uvs = new Float32Array(2 * n);
  for (let r = 0; r < n; r++) (uvs[2 * r] = uv32[2 * first[r]]), (uvs[2 * r + 1] = uv32[2 * first[r] + 1]);
  return { vertexOf: vertexOf.slice(0, n), faces: out, uvs };
}

/**
 * Whole-number scales (k_u, k_v) of a chart's coordinates that make its checker cells about square
 * (docs/conventions.md#conv-texture-seams): per triangle the derivatives ∂p/∂u and ∂p/∂v of the
 * linear map from its corner (u, v) to its corners' positions, their lengths averaged with the
 * triangles' areas as weights (the chart's singular points, small triangles, weigh little), then
 * the longer unit scaled by the whole number nearest their ratio. Whole numbers keep a periodic
 * chart periodic. (1, 1) when no triangle has a proper (u, v) triangle.
 */
export function squareCellScale(positions: ArrayLike<number>, faces: Uint32Array, cornerUvs: ArrayLike<number>): [number, number] {
  let lu = 0, lv = 0;
  const e1 = [0, 0, 0], e2 = [0, 0, 0];
  for (let t = 0; t + 2 < faces.length; t += 3) {
    const [a, b, c] = [faces[t], faces[t + 1], faces[t + 2]];
    const a1u = cornerUvs[2 * t + 2] - cornerUvs[2 * t], a1v = cornerUvs[2 * t + 3] - cornerUvs[2 * t + 1];
    const a2u = cornerUvs[2 * t + 4] - cornerUvs[2 * t], a2v = cornerUvs[2 * t + 5] - cornerUvs[2 * t + 1];
    const det = a1u * a2v - a2u * a1v;
    if (!(Math.abs(det) > 0)) continue;
    for (let x = 0; x < 3; x++) (e1[x] = positions[3 * b + x] - positions[3 * a + x]), (e2[x] = positions[3 * c + x] - positions[3 * a + x]);
    const area = 0.5 * Math.hypot(e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]);
    const du = (x: number) => (e1[x] * a2v - e2[x] * a1v) / det;
    const dv = (x: number) => (e2[x] * a1u - e1[x] * a2u) / det;
    const pu = Math.sqrt(du(0) ** 2 + du(1) ** 2 + du(2) ** 2);
    const pv = Math.sqrt(dv(0) ** 2 + dv(1) ** 2 + dv(2) ** 2);
    if (!Number.isFinite(area * pu * pv)) continue;
    lu += area * pu;
    lv += area * pv;
  }
  if (!(lu > 0 && lv > 0)) return [1, 1];
  const ratio = lu / lv;
  return ratio >= 1 ? [Math.max(1, Math.round(ratio)), 1] : [1, Math.max(1, Math.round(1 / ratio))];
}

/** A chart's per-vertex (u, v) as drawn: unwrapped per triangle, scaled to about square cells, split at the seams. */
export function splitChart(positions: ArrayLike<number>, faces: Uint32Array, uvs: ArrayLike<number>, chart: UvChart): SeamSplit {
  const corners = unwrapCorners(faces, uvs, chart);
  const [ku, kv] = squareCellScale(positions, faces, corners);
  for (let c = 0; c < corners.length; c += 2) (corners[c] *= ku), (corners[c + 1] *= kv);
  return splitCorners(faces, corners);
}

/**
 * `per` numbers per mesh vertex of `values`, gathered per render vertex into `out` (allocated
 * when absent or of the wrong length; pass the last result back to avoid allocating per frame).
 */
export function gather(values: ArrayLike<number>, vertexOf: Uint32Array, per: number, out?: Float32Array): Float32Array {
  const dst = out && out.length === per * vertexOf.length ? out : new Float32Array(per * vertexOf.length);
  for (let r = 0; r < vertexOf.length; r++) {
    const s = per * vertexOf[r], d = per * r;
    for (let k = 0; k < per; k++) dst[d + k] = values[s + k];
  }
  return dst;
}
