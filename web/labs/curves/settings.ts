// The Curves lab's settings and curve source: types, defaults and allowed ranges. Pure.

export const FLOWS = ['positions', 'isometric', 'isometric-closed'] as const;
export type FlowName = (typeof FLOWS)[number];

export const FLOW_TITLES: Record<FlowName, string> = {
  positions: 'Positions flow',
  isometric: 'Isometric, unconstrained',
  'isometric-closed': 'Isometric, constrained',
};

export const PRESETS = ['star', 'ellipse', 'figure-eight', 'doubly-wound', 'noisy-circle', 'circle'] as const;
export type PresetName = (typeof PRESETS)[number];

export const PRESET_TITLES: Record<PresetName, string> = {
  star: 'Star',
  ellipse: 'Ellipse',
  'figure-eight': 'Figure eight (turning number 0)',
  'doubly-wound': 'Doubly wound',
  'noisy-circle': 'Noisy circle',
  circle: 'Circle',
};

export const POINT_COUNTS = [32, 64, 128, 256, 512, 1024, 2048] as const;

/** Where the curve comes from: a named preset, or a drawn shape (normalised, quantised points). */
export type CurveSource = { kind: 'preset'; name: PresetName } | { kind: 'sketch'; shape: Float64Array };

export interface Settings {
  /** Number of points of the curve. */
  n: number;
  /** Positions flow step as a fraction of its current maximum stable step. */
  posFrac: number;
  /** Isometric flows' τ, in (0, 1). */
  isoTau: number;
  /** Steps of every flow per animation frame. */
  stepsPerFrame: number;
}

export const DEFAULT_SETTINGS: Settings = { n: 128, posFrac: 0.5, isoTau: 0.25, stepsPerFrame: 5 };
export const DEFAULT_SOURCE: CurveSource = { kind: 'preset', name: 'star' };

export const RANGES = {
  n: { min: 8, max: 4096 },
  posFrac: { min: 0.01, max: 2 },
  isoTau: { min: 0.01, max: 0.99 },
  stepsPerFrame: { min: 1, max: 200 },
} as const;

export function clamp(v: number, lo: number, hi: number): number {
  return Math.min(hi, Math.max(lo, v));
}
