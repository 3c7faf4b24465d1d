// A panel's race read-out (seed Figure 3, docs/flows.md#flows-race-lab): the budget running down
// and the steps taken while it races, then the final W and QC. Tests and scripts read the
// element `.race-status`: `data-race` (running | done | stopped | cancelled), `data-steps`,
// `data-seconds`, `data-willmore`, `data-qc-mean`. DOM only; the budget itself is counted by the
// flow worker (web/workers/race-loop.ts).
import type { RaceSummary } from '../../workers/surface-flow-protocol';
import { fmt } from './panel-numbers';

export class RaceStatus {
  readonly el = document.createElement('div');
  private timer?: ReturnType<typeof setInterval>;
  private budget = 0;
  private spent = 0;
  private steps = 0;
  /** When the last step's report came (ms), so the budget runs down between steps. */
  private at = 0;

  constructor() {
    this.el.className = 'race-status';
    this.el.setAttribute('role', 'status');
    this.el.hidden = true;
  }

  /** The race starts with `seconds` of budget. */
  start(seconds: number): void {
    this.clear();
    this.budget = seconds;
    this.at = performance.now();
    this.el.hidden = false;
    this.el.dataset.race = 'running';
    this.el.dataset.budget = String(seconds);
    this.timer = setInterval(() => this.render(), 100);
    this.render();
  }

  /** A step came: `spent` seconds of budget used after `steps` steps. */
  progress(spent: number, steps: number): void {
    this.spent = spent;
    this.steps = steps;
    this.at = performance.now();
    this.el.dataset.steps = String(steps);
    this.render();
  }

  private render(): void {
    if (this.el.dataset.race !== 'running') return;
    const running = Math.min(this.budget, this.spent + (performance.now() - this.at) / 1000);
    const left = Math.max(0, this.budget - running);
    this.el.textContent = `race: ${left.toFixed(1)} s of ${this.budget} s left · ${this.steps} step${this.steps === 1 ? '' : 's'}`;
    this.el.style.setProperty('--race-left', String(left / this.budget));
  }

  /** The race ended (or the flow stopped early): the final numbers. */
  finish(s: RaceSummary): void {
    this.stopTimer();
    const d = this.el.dataset;
    d.race = s.stopped ? 'stopped' : 'done';
    d.steps = String(s.steps);
    d.seconds = String(s.seconds);
    d.willmore = String(s.willmore);
    d.qcMean = s.qc_mean === undefined ? '' : String(s.qc_mean);
    const qc = s.qc_mean === undefined ? '' : ` · QC mean ${fmt(s.qc_mean, 4)}`;
    const why = s.stopped ? ` (stopped early: ${s.stopped})` : '';
    this.el.textContent = `race over: ${s.steps} step${s.steps === 1 ? '' : 's'} in ${s.seconds.toFixed(1)} s · W ${fmt(s.willmore)}${qc}${why}`;
  }

  /** Stopped by the user: the steps so far, no final result. */
  cancelled(): void {
    if (this.el.dataset.race !== 'running') return;
    this.stopTimer();
    this.el.dataset.race = 'cancelled';
    this.el.textContent = `race stopped after ${this.steps} step${this.steps === 1 ? '' : 's'} (${this.spent.toFixed(1)} s); Race replays it from the input`;
  }

  clear(): void {
    this.stopTimer();
    this.el.hidden = true;
    this.el.textContent = '';
    for (const k of ['race', 'steps', 'seconds', 'willmore', 'qcMean', 'budget']) delete this.el.dataset[k];
    this.spent = 0;
    this.steps = 0;
  }

  private stopTimer(): void {
    if (this.timer !== undefined) clearInterval(this.timer);
    this.timer = undefined;
  }
}
