// The Surfaces lab's named experiments (`#/surfaces?preset=figure-2`): the kernels' surface_preset
// list (rust/decflow-kernels/src/presets.rs), each a mesh, the panels with their variants, the
// steps, the colour and, for the race (seed Figure 3), the budget. Expanding one gives the settings
// a link would otherwise spell out; the URL codec (./url) applies a link's own values on top.
import {
  SURFACE_PRESET,
  type ConformalConstraintsName,
  type LaplacianName,
  type SurfaceExampleName,
  type SurfaceFlowName,
} from '../../generated/choices';
import { FLOWS, type ParamValues } from './flows';
import { COLOR_NAMES, DEFAULT_LAPLACIAN, type Coloring, type PanelSpec } from './settings';

/** One preset as the kernels export it. */
export interface PresetEntry {
  readonly name: string;
  readonly label: string;
  readonly description: string;
  readonly mesh: SurfaceExampleName;
  readonly panels: readonly { readonly flow: SurfaceFlowName; readonly laplacian?: LaplacianName; readonly constraints?: ConformalConstraintsName }[];
  /** Steps by flow name, in each flow's scale-free unit (FLOWS[flow].stepKey). */
  readonly step: Readonly<Partial<Record<SurfaceFlowName, number>>>;
  readonly color: string;
  readonly race_seconds: number | null;
}

export const PRESETS: readonly PresetEntry[] = SURFACE_PRESET.choices;
export const PRESET_NAMES: readonly string[] = PRESETS.map((p) => p.name);

/** What a preset sets (the rest of the settings stay the link's or the defaults). */
export interface PresetSettings {
  mesh: SurfaceExampleName;
  panels: PanelSpec[];
  params: ParamValues;
  colorMap: Coloring;
  race?: number;
}

/** The settings preset `name` expands to, or undefined for an unknown name. */
export function expandPreset(name: string): PresetSettings | undefined {
  const p = PRESETS.find((x) => x.name === name);
  if (!p) return undefined;
  const params: ParamValues = {};
  for (const [flow, v] of Object.entries(p.step)) if (v !== undefined) params[FLOWS[flow as SurfaceFlowName].stepKey] = v;
  return {
    mesh: p.mesh,
    panels: p.panels.map((q) => ({ flow: q.flow, laplacian: q.laplacian ?? DEFAULT_LAPLACIAN, ...(q.constraints ? { constraints: q.constraints } : {}) })),
    params,
    colorMap: (COLOR_NAMES as readonly string[]).includes(p.color) ? (p.color as Coloring) : 'none',
    ...(p.race_seconds !== null ? { race: p.race_seconds } : {}),
  };
}
