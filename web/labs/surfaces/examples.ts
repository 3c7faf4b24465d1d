// Generated example meshes (the project's own, made by the kernels).
import { guard, type Kernels, type Mesh, type MeshData } from '../../wasm/kernels';

export const EXAMPLES: Record<string, { label: string; make: (k: Kernels) => MeshData }> = {
  blob: { label: 'bumpy blob', make: (k) => k.bumpySphere(5, 0.3) },
  sphere: { label: 'icosphere', make: (k) => k.icosphere(4) },
  torus: { label: 'torus', make: (k) => k.torusMesh(1, 0.4, 96, 48) },
};

export function loadExample(k: Kernels, id: string): Mesh {
  const ex = EXAMPLES[id];
  if (!ex) throw new Error(`unknown example '${id}'`);
  return guard(`example ${ex.label}`, () => {
    const data = ex.make(k);
    const mesh = k.Mesh.fromArrays(data.positions, data.faces);
    data.free();
    return mesh;
  });
}
