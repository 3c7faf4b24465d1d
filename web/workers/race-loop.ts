// The race's budget rule (seed Figure 3, docs/flows.md#flows-race), the one `decflow race` uses,
// shared by the lab's flow worker and its tests: the flow's set-up counts, then another step while
// the time spent is under the budget and a step as long as the last one would not end more than
// 10 % past it (the first steps are the slowest, so the last predicts best), at least one step. The time counted is the flow's own computing (set-up and
// steps), not the drawing between steps. Pure: the clock, the step and the report sink are passed in.

/** How far past the budget a started step may be predicted to end (10 %). */
export const RACE_OVERRUN = 0.1;

export interface RaceStep<R> {
  /** One step of the flow (throws when it fails). */
  step(): R;
  /** Each step's result, its own time and the budget spent so far (seconds). */
  done(result: R, seconds: number, spent: number): void | Promise<void>;
  /** The clock in milliseconds (performance.now). */
  now(): number;
}

export interface RaceEnd {
  steps: number;
  /** Budget spent: the sum of the step times. */
  seconds: number;
  /** Why the flow ended before the budget: the failed step's message. */
  stopped?: string;
}

/** Whether to start another step, `spent` seconds in, the last step having taken `last`. */
export function startAnother(budget: number, spent: number, last: number, steps: number): boolean {
  if (steps === 0) return true;
  return spent < budget && spent + last <= budget * (1 + RACE_OVERRUN);
}

/** Run the race of one flow for `budget` seconds, `setup` of them spent building the flow. */
export async function race<R>(budget: number, r: RaceStep<R>, setup = 0): Promise<RaceEnd> {
  let spent = setup;
  let last = 0;
  let steps = 0;
  while (startAnother(budget, spent, last, steps)) {
    const t0 = r.now();
    let result: R;
    try {
      result = r.step();
    } catch (e) {
      return { steps, seconds: spent, stopped: e instanceof Error ? e.message : String(e) };
    }
    last = (r.now() - t0) / 1000;
    spent += last;
    steps += 1;
    await r.done(result, last, spent);
  }
  return { steps, seconds: spent };
}
