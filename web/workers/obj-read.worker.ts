// The OBJ reader: parses a dropped or opened file off the main thread, so a big file never blocks the
// page (docs/building.md#build-obj-worker). The mesh goes back first, as transferred typed arrays, so
// the lab draws it at once; the mesh report (topology, genus, problems) follows. One file per worker:
// the lab starts one per file and it closes itself when done, giving its memory back.
import { Mesh, takeLastPanic } from '../pkg/surfaces/decflow_surfaces.js';
import type { MeshInfo } from '../wasm/mesh-info';
import { splitCorners, type SeamSplit } from '../widgets/seams';
import { startKernels } from './kernels-in-worker';
import type { FromObjReader, ReadObjRequest } from './obj-read-protocol';

const post = (m: FromObjReader, transfer: Transferable[] = []) => (self as unknown as Worker).postMessage(m, transfer);

/** A trap (Rust panic) as its panic message; anything else as its message. */
function messageOf(e: unknown, what: string): string {
  if (e instanceof WebAssembly.RuntimeError) return `${what} failed inside the kernels: ${takeLastPanic() ?? e.message}`;
  return e instanceof Error ? e.message : String(e);
}

/** The OBJ's texture coordinates split at their seams, or why they could not be used. */
function texture(mesh: Mesh, faces: Uint32Array): { texture?: SeamSplit; textureError?: string } {
  if (!mesh.hasUvs) return {};
  try {
    return { texture: splitCorners(faces, mesh.cornerUvs!, mesh.texcoordCorners!) };
  } catch (e) {
    return { textureError: messageOf(e, 'texture coordinates') };
  }
}

self.onmessage = async (ev: MessageEvent<ReadObjRequest>) => {
  const { bytes, module } = ev.data;
  let mesh: Mesh | undefined;
  try {
    await startKernels(module);
    mesh = Mesh.fromObjBytes(new Uint8Array(bytes));
    const [positions, faces] = [mesh.positions, mesh.faces];
    const t = texture(mesh, faces); // before `faces` is transferred
    const uvBuffers = t.texture ? [t.texture.vertexOf.buffer, t.texture.faces.buffer, t.texture.uvs.buffer] : [];
    post({ type: 'mesh', positions, faces, ...t }, [positions.buffer, faces.buffer, ...uvBuffers]);
    post({ type: 'info', info: JSON.parse(mesh.infoJson()) as MeshInfo });
  } catch (e) {
    post({ type: 'error', message: messageOf(e, 'reading the OBJ file') });
  } finally {
    mesh?.free();
    self.close();
  }
};
