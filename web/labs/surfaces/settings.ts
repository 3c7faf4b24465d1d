// The Surfaces lab's settings: which mesh, what each panel runs (a flow and, for the flows that
// take one, a Laplacian: two separate choices), every flow's parameters, and the view. Types and
// defaults only; the URL form is ./url.
import { LAPLACIAN, SURFACE_FIELD_NAMES, type LaplacianName, type SurfaceFlowName } from '../../generated/choices';
import type { ColorField } from '../../workers/surface-flow-protocol';
import { defaultParams, type PanelVariant, type ParamValues } from './flows';

/** What one panel runs: a flow and its variant (./flows VariantUi: the Laplacian for MCF, the
 *  constraint set for the conformal flow). The Laplacian is kept when the flow does not use it
 *  (switching back to MCF finds it again). */
export interface PanelSpec extends PanelVariant {
  flow: SurfaceFlowName;
}

export interface SurfaceSettings {
  /** A generated example's name, or `file:<name>` for an OBJ the user opened (not in a link). */
  mesh: string;
  /** The example's resolution (icosphere level / torus grid); undefined: the example's default. */
  res?: number;
  panels: PanelSpec[];
  /** Every flow's parameters by URL key (./flows). */
  params: ParamValues;
  colorMap: Coloring;
  wireframe: boolean;
  /** The race (seed Figure 3): every panel's wall-clock budget in seconds, each flow at its own
   *  largest stable step; undefined: the panels step in lockstep. */
  race?: number;
}

/** The race budget's range and default, in seconds. */
export const RACE_RANGE = { min: 1, max: 120, default: 10 } as const;

export const MAX_PANELS = 3;
export const DEFAULT_MESH = 'noisy-sphere';

/** The seed survey's comparison: MCF with the umbrella, scale-dependent umbrella and cotan
 *  Laplacians (Desbrun et al. 1999). */
const COMPARISON = ['umbrella', 'scale-umbrella', 'cotan'] as const satisfies readonly LaplacianName[];
export const DEFAULT_PANELS: readonly PanelSpec[] = COMPARISON.map((laplacian) => ({ flow: 'mcf', laplacian }));
/** A Laplacian for a panel that has none yet (the kernels' default). */
export const DEFAULT_LAPLACIAN: LaplacianName = LAPLACIAN.default;

/** Texture patterns of the colour choice, drawn by the renderer from texture coordinates
 *  (decflow-render's shading modes `checker` and `grid`). */
export const TEXTURES = ['checker', 'grid'] as const;
export type TextureChoice = (typeof TEXTURES)[number];
/** The colour choice: a per-vertex field of the flow worker, or a texture pattern. */
export type Coloring = ColorField | TextureChoice;
export const isTexture = (c: Coloring): c is TextureChoice => (TEXTURES as readonly string[]).includes(c);

/** The colour choices: none, one of the kernels' per-vertex fields, or a texture pattern. */
export const COLOR_NAMES: readonly Coloring[] = ['none', ...SURFACE_FIELD_NAMES, ...TEXTURES];

export function defaultSettings(): SurfaceSettings {
  return { mesh: DEFAULT_MESH, panels: DEFAULT_PANELS.map((p) => ({ ...p })), params: defaultParams(), colorMap: 'none', wireframe: false };
}

/** A file the user opened: its settings name. */
export const fileMesh = (name: string) => `file:${name}`;
export const isFileMesh = (mesh: string) => mesh.startsWith('file:');
