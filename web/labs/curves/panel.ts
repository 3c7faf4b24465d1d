// One of the three synchronised panels: title, curve view, read-outs, plots and the reason it
// stopped. It renders a FlowRunner; it owns no lab state.
import { isOpen } from './export';
import { fmt } from './format';
import { MetricPlots } from './plots';
import type { FlowRunner, Report } from './runner';
import { FLOW_TITLES, type FlowName } from './settings';
import { CurveView } from './view';

const READOUTS: { key: keyof Report | 'tau' | 'closure_rel'; label: string; title: string }[] = [
  { key: 'step', label: 'step', title: 'steps taken' },
  { key: 'tau', label: 'τ', title: 'raw time step of the last step (world units for the positions flow)' },
  { key: 'energy', label: 'energy', title: 'E = Σ φᵢ² / Lᵢ' },
  { key: 'length', label: 'length', title: 'total length' },
  { key: 'closure_error', label: 'closure', title: 'closure error: the gap |γₙ − γ₀| of the reconstructed chain' },
  { key: 'closure_rel', label: 'closure/L', title: 'closure error relative to the total length' },
  { key: 'turning_number', label: 'turning', title: 'turning number Σ φᵢ / 2π' },
  { key: 'max_edge_length_change', label: 'max Δℓ/ℓ', title: 'largest relative change of an edge length since the start' },
];

export class Panel {
  readonly root = document.createElement('section');
  readonly view: CurveView;
  private readonly plots: MetricPlots;
  private readonly error = document.createElement('p');
  private readonly cells = new Map<string, HTMLElement>();
  runner?: FlowRunner;

  constructor(parent: HTMLElement, readonly flow: FlowName) {
    this.root.className = 'curve-panel';
    this.root.dataset.panel = flow;
    const h = document.createElement('h3');
    h.textContent = FLOW_TITLES[flow];
    const box = document.createElement('div');
    box.className = 'curve-view';
    this.error.className = 'panel-error';
    this.error.setAttribute('role', 'alert');
    this.error.hidden = true;
    const dl = document.createElement('dl');
    dl.className = 'curve-metrics';
    for (const r of READOUTS) {
      const dt = document.createElement('dt');
      dt.textContent = r.label;
      dt.title = r.title;
      const dd = document.createElement('dd');
      dd.dataset.metric = r.key;
      this.cells.set(r.key, dd);
      dl.append(dt, dd);
    }
    this.root.append(h, box, this.error, dl);
    parent.append(this.root);
    this.view = new CurveView(box);
    this.plots = new MetricPlots(this.root);
  }

  attach(runner: FlowRunner): void {
    this.runner = runner;
    this.view.setInitial(runner.initial);
    this.render(true);
  }

  /** Draw the curve and the read-outs; the plots too when `plots`. */
  render(plots: boolean): void {
    const r = this.runner;
    if (!r) return;
    this.view.show(r.current(), isOpen(this.flow));
    const rep = r.report;
    const values: Record<string, number> = { ...rep, tau: r.tau, closure_rel: rep.closure_error / rep.length };
    for (const [key, el] of this.cells) {
      const v = values[key];
      const text = key === 'step' || key === 'turning_number' ? String(v) : fmt(v);
      if (el.textContent !== text) el.textContent = text;
      el.dataset.value = String(v);
    }
    this.root.dataset.step = String(rep.step);
    this.root.dataset.state = r.error ? 'stopped' : 'ok';
    this.error.hidden = r.error === undefined;
    this.error.textContent = r.error ?? '';
    if (plots) this.plots.update(r.history, rep);
  }
}
