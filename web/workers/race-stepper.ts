// One panel's flow in the race (seed Figure 3, docs/flows.md#flows-race-lab): the kernels'
// RaceFlow, which steps its entry at the flow's own largest stable step (implicit MCF: as large as
// its quality guard allows; conformal: the largest τ the guards accept; explicit MCF: a fraction of
// its power-iteration limit), built on the positions the race starts from. Its step reports carry
// W, volume, area and the QC mean against the input, as the panels' numbers read them.
import type { Mesh } from '../pkg/surfaces/decflow_surfaces.js';
import type { FlowReport, RaceSummary } from './surface-flow-protocol';

/** The wasm RaceFlow as the worker uses it. */
export interface RaceFlowLike {
  step(): string;
  positions(): Float64Array;
  summaryJson(seconds: number): string;
  free(): void;
}

export type RaceFlowClass = new (mesh: Mesh, positions: Float64Array, entry: string) => RaceFlowLike;

/** A RaceFlow's step report as the panels' FlowReport: the inner flow's report under the race's
 *  own numbers (step used, W, volume, area, QC mean). */
export function raceReport(json: string): FlowReport {
  const r = JSON.parse(json) as FlowReport & { report?: Partial<FlowReport> };
  const { report, ...own } = r;
  return { ...(report ?? {}), ...own } as FlowReport;
}

/** The summary at the end, with the seconds the worker counted and why it stopped (if it did). */
export function raceSummary(flow: RaceFlowLike, seconds: number, stopped?: string): RaceSummary {
  const s = JSON.parse(flow.summaryJson(seconds)) as RaceSummary;
  return stopped && !s.stopped ? { ...s, stopped } : s;
}
