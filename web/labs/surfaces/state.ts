// The Surfaces lab's state, in one place: the settings (what a link holds), play / pause, the mesh
// loaded and its report, the highlighted problem and the page-level message. Controls, panels,
// runner and URL read it and react to its changes (./lab wires them).
import { createStore, type Store } from '../../app/store';
import type { MeshInfo, MeshProblem } from '../../wasm/mesh-info';
import type { SeamSplit } from '../../widgets/seams';
import type { SurfaceSettings } from './settings';

/** The mesh every panel starts from (float64 positions, triangles). */
export interface PanelMesh {
  positions: Float64Array;
  faces: Uint32Array;
}

export interface LoadedMesh extends PanelMesh {
  /** The mesh's own texture coordinates as drawn, split at their seams (./texture, from an OBJ's
   *  `vt` or an example's chart); undefined: the texture patterns are a solid checker of the input.
   *  They belong to the input mesh and never change under a flow. */
  texture?: SeamSplit;
  /** Shown in the info panel: the example's label or the file's name. */
  title: string;
  /** The mesh report; undefined while an opened file's diagnostics still run (the mesh is drawn
   *  and flows before they finish). */
  info?: MeshInfo;
}

/** What the lab starts every panel on: the mesh, its texture or why it has none, and its report
 *  (for an opened file, still to come). */
export interface MeshInput extends PanelMesh {
  title: string;
  texture?: SeamSplit;
  textureError?: string;
  info: MeshInfo | Promise<MeshInfo>;
}

export interface SurfaceState {
  settings: SurfaceSettings;
  playing: boolean;
  mesh?: LoadedMesh;
  highlight: MeshProblem | null;
  /** A message for the page (a file that did not load, what a link changed), or undefined. */
  message?: { text: string; error: boolean };
}

export type SurfaceStore = Store<SurfaceState>;

export function createSurfaceStore(settings: SurfaceSettings): SurfaceStore {
  return createStore<SurfaceState>({ settings, playing: false, highlight: null });
}
