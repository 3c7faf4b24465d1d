// Reading an OBJ file for the Surfaces lab off the main thread (../../workers/obj-read.worker.ts):
// the mesh as soon as it is parsed, its report (the info panel's numbers) when the slower
// diagnostics are done. The bytes are transferred to the worker (the caller gives up its copy).
import type { FromObjReader } from '../../workers/obj-read-protocol';
import { compiledSurfaceKernels } from '../../wasm/surface-kernels';
import type { MeshInfo } from '../../wasm/mesh-info';
import type { SeamSplit } from '../../widgets/seams';

/** A parsed OBJ: the mesh at once, its report to come. */
export interface ReadObj {
  positions: Float64Array;
  faces: Uint32Array;
  texture?: SeamSplit;
  /** Why the file's texture coordinates are not used, when it has some that could not be. */
  textureError?: string;
  info: Promise<MeshInfo>;
}

/** Parse `bytes` (an OBJ file; transferred, so detached afterwards) in a worker.
 *  @throws Error with the kernels' message (it names the line) when the file cannot be read. */
export function readObjOffThread(bytes: Uint8Array): Promise<ReadObj> {
  const w = new Worker(new URL('../../workers/obj-read.worker.ts', import.meta.url), { type: 'module' });
  let info!: { resolve(i: MeshInfo): void; reject(e: Error): void };
  const infoP = new Promise<MeshInfo>((resolve, reject) => (info = { resolve, reject }));
  infoP.catch(() => {}); // a caller that stopped waiting for it does not leave an unhandled rejection
  return new Promise<ReadObj>((resolve, reject) => {
    const fail = (message: string) => {
      const e = new Error(message);
      reject(e);
      info.reject(e);
      w.terminate();
    };
    w.onmessage = (ev: MessageEvent<FromObjReader>) => {
      const m = ev.data;
      if (m.type === 'mesh') resolve({ positions: m.positions, faces: m.faces, texture: m.texture, textureError: m.textureError, info: infoP });
      else if (m.type === 'info') info.resolve(m.info);
      else fail(m.message);
    };
    // a worker whose script did not load reports an error without a message
    w.onerror = (e) => fail(e.message ? `the OBJ reader failed: ${e.message}` : 'could not start the OBJ reader (its script did not load)');
    const buf = bytes.byteOffset === 0 && bytes.byteLength === bytes.buffer.byteLength ? bytes.buffer : bytes.slice().buffer;
    w.postMessage({ bytes: buf, module: compiledSurfaceKernels() }, [buf as ArrayBuffer]);
  });
}
