// Messages between the Surfaces lab and its OBJ reader worker (./obj-read.worker.ts): the file's
// bytes in (transferred, not copied), the mesh out as soon as it is parsed (typed arrays
// transferred), the slower diagnostics (the info panel's numbers) after it.
import type { MeshInfo } from '../wasm/mesh-info';
import type { SeamSplit } from '../widgets/seams';

/** The one request: the OBJ file's bytes and the page's compiled kernels (when it has them). */
export interface ReadObjRequest {
  bytes: ArrayBuffer;
  module?: WebAssembly.Module;
}

export type FromObjReader =
  /** Parsed: float64 positions, triangles, and the OBJ's own texture coordinates split at their
   *  seams (undefined without `vt`; `textureError` when they could not be used). */
  | { type: 'mesh'; positions: Float64Array; faces: Uint32Array; texture?: SeamSplit; textureError?: string }
  /** The mesh report (counts, genus, Betti numbers, problems), after 'mesh'. */
  | { type: 'info'; info: MeshInfo }
  /** The file could not be read (the kernels' message, naming the line) or the worker failed. */
  | { type: 'error'; message: string };
