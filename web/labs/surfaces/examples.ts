// Generated example meshes (the project's own, made by the kernels).
import { guard, type Kernels, type Mesh, type MeshData } from '../../wasm/kernels';

export const EXAMPLES: Record<string, { label: string; make: (k: Kernels) => MeshData }> = {
  'noisy-sphere': { label: 'noisy sphere (2.6k V)', make: (k) => k.exampleSurface('noisy-sphere', 4) },
  'noisy-torus': { label: 'noisy torus (2k V)', make: (k) => k.exampleSurface('noisy-torus', 3) },
  'bumpy-blob-small': { label: 'bumpy blob (2.6k V)', make: (k) => k.exampleSurface('bumpy-blob', 4) },
  'bumpy-blob': { label: 'bumpy blob (10k V)', make: (k) => k.exampleSurface('bumpy-blob', 5) },
  'noisy-sphere-41k': { label: 'noisy sphere (41k V)', make: (k) => k.exampleSurface('noisy-sphere', 6) },
  'noisy-sphere-164k': { label: 'noisy sphere (164k V)', make: (k) => k.exampleSurface('noisy-sphere', 7) },
  torus: { label: 'smooth torus (4.6k V)', make: (k) => k.torusMesh(1, 0.4, 96, 48) },
  'bumpy-torus': { label: 'bumpy torus (2k V, genus 1)', make: (k) => k.exampleSurface('bumpy-torus', 4) },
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
