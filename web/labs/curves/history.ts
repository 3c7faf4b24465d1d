// Metric history for the plots: one column per field, capped in size by keeping every other sample
// (and recording half as often) whenever it fills up, so long runs cost bounded memory and plot time.

export const METRICS = ['energy', 'length', 'closure_error', 'turning_number'] as const;
export type Metric = (typeof METRICS)[number];

export class History {
  readonly steps: number[] = [];
  readonly values: Record<Metric, number[]> = { energy: [], length: [], closure_error: [], turning_number: [] };
  /** Record a sample only every `stride` steps. */
  stride = 1;

  constructor(readonly cap = 2000) {}

  clear(): void {
    this.steps.length = 0;
    for (const m of METRICS) this.values[m].length = 0;
    this.stride = 1;
  }

  /** Offer a sample; kept when its step is a multiple of the stride (or `force`). */
  push(step: number, v: Record<Metric, number>, force = false): void {
    if (!force && step % this.stride !== 0) return;
    const last = this.steps.length - 1;
    if (last >= 0 && this.steps[last] === step) return;
    this.steps.push(step);
    for (const m of METRICS) this.values[m].push(v[m]);
    if (this.steps.length >= this.cap) this.decimate();
  }

  private decimate(): void {
    const keep = (a: number[]) => {
      let j = 0;
      for (let i = 0; i < a.length; i += 2) a[j++] = a[i];
      a.length = j;
    };
    keep(this.steps);
    for (const m of METRICS) keep(this.values[m]);
    this.stride *= 2;
  }

  get length(): number {
    return this.steps.length;
  }
}
