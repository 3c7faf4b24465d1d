// One flow panel of the Surfaces lab: its flow and (for the flows that take one) its Laplacian, a
// 3D view, the message area under the view (why it stopped, wrapping, never in the header), the
// live numbers and plots. The flow itself runs in ./flow-worker.
import { CONFORMAL_CONSTRAINTS, LAPLACIAN, type ConformalConstraintsName, type LaplacianName, type SurfaceFlowName } from '../../generated/choices';
import type { HelpEntry } from '../../app/lab';
import { colorize } from '../../widgets/colormap';
import type { MeshViewport } from '../../widgets/mesh-viewport';
import { SeriesPlots } from '../../widgets/series-plots';
import type { FlowReport } from '../../workers/surface-flow-protocol';
import { isTexture, type Coloring } from './settings';
import { stopMessage, stopText, type StopContext } from './advice';
import { FlowWorker, type FlowFailure } from './flow-worker';
import { FLOWS, FLOW_NAMES, variantValue, type ParamValues } from './flows';
import { panelHelp, panelTitle } from './help';
import { numberSpans, reportNote } from './panel-numbers';
import { RaceStatus } from './race-status';
import type { PanelSpec } from './settings';
import type { PanelMesh } from './state';

export type PanelState = 'idle' | 'running' | 'failed' | 'converged';

/** W changing by less than this, relatively, for CONVERGED_STEPS steps in a row: converged. */
export const CONVERGED_REL = 1e-7;
export const CONVERGED_STEPS = 3;

function select(label: string, options: readonly { name: string; label: string }[], value: string): HTMLSelectElement {
  const s = document.createElement('select');
  s.setAttribute('aria-label', label);
  for (const o of options) s.append(new Option(o.label, o.name));
  s.value = value;
  return s;
}

export class FlowPanel {
  readonly root = document.createElement('section');
  readonly viewHost = document.createElement('div');
  readonly flowSelect: HTMLSelectElement;
  readonly laplacianSelect: HTMLSelectElement;
  /** The conformal flow's constraint set (its panel-level variant; ./flows VariantUi). */
  readonly constraintsSelect: HTMLSelectElement;
  /** The constraint set this panel chose; undefined: the lab-wide `cons` parameter. */
  private constraints?: ConformalConstraintsName;
  readonly exportButton = document.createElement('button');
  private readonly numbers = document.createElement('div');
  private readonly warning = document.createElement('p');
  private readonly status = document.createElement('div');
  private readonly plots: SeriesPlots;
  readonly flow: FlowWorker;
  viewport?: MeshViewport;
  private field?: Float32Array;
  private colorKind: Coloring = 'none';
  private calm = 0;
  private halved = 0;
  private lastW?: number;
  /** What the stop advice needs to know beyond the panel (the parameters, the mesh's genus). */
  context: () => Omit<StopContext, 'panel' | 'step'> = () => ({ params: {}, genus: null });
  /** The race budget in seconds while the lab is in race mode (settings.race), else undefined. */
  raceBudget: () => number | undefined = () => undefined;
  private readonly raceStatus = new RaceStatus();
  /** Steps taken in the running race. */
  private raceSteps = 0;

  constructor(parent: HTMLElement, readonly index: number, spec: PanelSpec, onChange: (spec: PanelSpec) => void) {
    this.root.className = 'flow-panel';
    this.root.dataset.panel = String(index);
    this.flowSelect = select(`flow of panel ${index + 1}`, FLOW_NAMES.map((f) => ({ name: f, label: FLOWS[f].label })), spec.flow);
    this.flowSelect.className = 'panel-flow';
    this.laplacianSelect = select(`Laplacian of panel ${index + 1}`, LAPLACIAN.choices, spec.laplacian);
    this.laplacianSelect.className = 'panel-laplacian';
    this.constraints = spec.constraints;
    this.constraintsSelect = select(`constraints of panel ${index + 1}`, CONFORMAL_CONSTRAINTS.choices, spec.constraints ?? CONFORMAL_CONSTRAINTS.default);
    this.constraintsSelect.className = 'panel-constraints';
    this.constraintsSelect.addEventListener('change', () => (this.constraints = this.constraintsSelect.value as ConformalConstraintsName));
    for (const s of [this.flowSelect, this.laplacianSelect, this.constraintsSelect]) s.addEventListener('change', () => (this.syncSelects(), onChange(this.spec)));
    this.exportButton.type = 'button';
    this.exportButton.textContent = 'Export OBJ';
    this.exportButton.className = 'export-obj';
    const head = document.createElement('header');
    head.append(this.flowSelect, this.laplacianSelect, this.constraintsSelect, this.exportButton);
    this.viewHost.className = 'viewport';
    this.status.className = 'panel-status';
    this.status.setAttribute('role', 'status');
    this.numbers.className = 'panel-numbers';
    this.warning.className = 'panel-warning';
    this.warning.hidden = true;
    // The notes (why it stopped, the quality warning, the adaptive step) lie over the bottom of the
    // view, wrapping over its width: they never squeeze the header or move or shrink the view.
    const notes = document.createElement('div');
    notes.className = 'view-notes';
    notes.dataset.overlay = '';
    notes.append(this.status, this.warning);
    const area = document.createElement('div');
    area.className = 'view-area';
    area.append(this.viewHost, notes);
    this.root.append(head, area, this.raceStatus.el, this.numbers);
    this.plots = new SeriesPlots(this.root, [
      { key: 'volume', label: 'volume' },
      { key: 'area', label: 'area' },
      { key: 'willmore', label: 'Willmore W' },
    ]);
    this.syncSelects();
    parent.append(this.root);
    this.flow = new FlowWorker({
      ready: (r) => this.ready(r),
      step: (r, positions, field) => this.stepped(r, positions, field),
      failed: (f) => this.failed(f),
    });
  }

  get spec(): PanelSpec {
    return {
      flow: this.flowSelect.value as SurfaceFlowName,
      laplacian: this.laplacianSelect.value as LaplacianName,
      ...(this.constraints ? { constraints: this.constraints } : {}),
    };
  }

  get state(): PanelState {
    return (this.root.dataset.state as PanelState | undefined) ?? 'idle';
  }

  help(): HelpEntry {
    return panelHelp(this.spec, this.context().params);
  }

  /** Show the selects of the panel's flow and its variant (the lab-wide `cons` where the panel
   *  chose no constraint set); the panel's title (`title`, `data-variant`) says the variant. */
  syncSelects(): void {
    const spec = this.spec;
    const field = FLOWS[spec.flow].variant.field;
    // one variant select shows, in the same place, so every panel's view starts at the same height
    this.laplacianSelect.hidden = field !== 'laplacian';
    this.laplacianSelect.disabled = field !== 'laplacian';
    this.constraintsSelect.hidden = field !== 'constraints';
    this.constraintsSelect.disabled = field !== 'constraints';
    const variant = variantValue(spec.flow, spec, this.context().params);
    if (field === 'constraints' && variant) this.constraintsSelect.value = variant;
    this.root.dataset.flow = spec.flow;
    this.root.dataset.laplacian = spec.laplacian;
    this.root.dataset.variant = variant;
    this.root.title = panelTitle(spec, this.context().params);
  }

  /** A new mesh (or the input again): every old number, plot, note and message goes. */
  clear(): void {
    this.plots.clear();
    this.numbers.replaceChildren();
    this.warning.hidden = true;
    this.halved = 0;
    this.calm = 0;
    this.setState('idle', '');
    delete this.root.dataset.steps;
    this.raceStatus.clear();
  }

  private ready(r: FlowReport): void {
    if (r.step === 0) this.plots.push(0, r as unknown as Record<string, number>);
    this.show(r);
    if (this.state !== 'failed') this.setState('idle', '');
  }

  private stepped(r: FlowReport, positions: Float64Array, field: Float32Array | undefined): void {
    const before = this.lastW;
    this.lastW = r.willmore;
    this.halved += r.halvings ?? 0;
    this.field = field;
    this.draw(positions, field, this.colorKind);
    this.plots.push(r.step, r as unknown as Record<string, number>);
    this.show(r);
    this.root.dataset.steps = String(r.step);
    if (r.race_spent !== undefined) this.raceStatus.progress(r.race_spent, ++this.raceSteps);
    this.calm = before !== undefined && Math.abs(r.willmore - before) <= CONVERGED_REL * Math.abs(before) ? this.calm + 1 : 0;
    if (this.calm >= CONVERGED_STEPS) this.setState('converged', `converged at step ${r.step}: W = ${r.willmore.toPrecision(6)} no longer changes (by less than 1 in 10⁷ per step)`);
  }

  private failed(f: FlowFailure): void {
    const ctx = { ...this.context(), panel: this.spec, step: this.flow.report?.step ?? 0 };
    const m = stopMessage(f, ctx);
    this.setState('failed', stopText(m, ctx.step > 0));
    this.root.dataset.stop = m.kind;
    this.root.dataset.code = f.code ?? '';
  }

  /** Set up on a mesh; `resume` keeps the step count (a changed option, a cancelled step). */
  async load(mesh: PanelMesh, v: ParamValues, resume = false): Promise<void> {
    if (!resume) {
      this.clear();
      this.lastW = undefined;
    }
    delete this.root.dataset.stop;
    const race = this.raceBudget() === undefined ? undefined : FLOWS[this.spec.flow].raceEntry(this.spec);
    await this.flow.load(mesh, FLOWS[this.spec.flow].options(v, this.spec), resume, race);
  }

  /** The race (seed Figure 3): from the input, step for `seconds` of step time at the flow's own
   *  largest stable step, drawing the mesh as it moves; then the final W and QC in the panel. */
  async race(v: ParamValues, seconds: number, colorMap: Coloring): Promise<void> {
    await this.reset(v);
    if (this.state === 'failed') return;
    const f = FLOWS[this.spec.flow];
    this.colorKind = colorMap;
    this.raceSteps = 0;
    this.setState('running', '');
    this.raceStatus.start(seconds);
    const summary = await this.flow.race(seconds, Number(v[f.stepKey]), f.adaptive, isTexture(colorMap) ? 'none' : colorMap);
    if (summary) this.raceStatus.finish(summary);
    else this.raceStatus.cancelled();
    if (this.state === 'running') this.setState('idle', '');
  }

  /** Run `steps` steps with the panel's flow parameters. */
  run(v: ParamValues, steps: number, colorMap: Coloring): Promise<void> {
    if (this.state === 'failed' || this.state === 'converged') return Promise.resolve();
    const f = FLOWS[this.spec.flow];
    this.setState('running', '');
    this.colorKind = colorMap;
    const busy = setTimeout(() => this.root.classList.add('busy'), 200);
    // a texture pattern needs no field from the worker
    return this.flow.run(Number(v[f.stepKey]), f.adaptive, steps, isTexture(colorMap) ? 'none' : colorMap).finally(() => {
      clearTimeout(busy);
      this.root.classList.remove('busy');
      if (this.state === 'running') this.setState('idle', '');
    });
  }

  /** Back to the input mesh, drawn in `coloring` (a texture pattern stays on: it is the input's). */
  reset(v: ParamValues, coloring: Coloring = this.colorKind): Promise<void> {
    if (!this.flow.input) return Promise.resolve();
    this.draw(this.flow.input.positions, undefined, coloring);
    return this.load(this.flow.input, v);
  }

  /** Stop a running step now; the flow goes on later from the last good state. */
  async cancel(v: ParamValues): Promise<void> {
    this.root.classList.remove('busy');
    const step = this.flow.report?.step ?? 0;
    this.raceStatus.cancelled();
    await this.flow.cancel(FLOWS[this.spec.flow].options(v, this.spec));
    this.setState('idle', `cancelled; kept step ${step}`);
  }

  private setState(state: PanelState, text: string): void {
    this.root.dataset.state = state;
    this.status.textContent = text;
    this.status.hidden = text === '';
    this.status.classList.toggle('err', state === 'failed' && this.root.dataset.stop !== 'singularity');
  }

  private show(r: FlowReport): void {
    this.numbers.replaceChildren(...numberSpans(r));
    const note = reportNote(r, this.halved, FLOWS[this.spec.flow].stepKey);
    this.warning.hidden = !note;
    this.warning.textContent = note ?? '';
    this.root.dataset.quality = r.quality_warning ? 'degrading' : 'ok';
  }

  /** Redraw this panel's mesh (positions float64, optional per-vertex scalar field or a texture). */
  draw(positions: Float64Array, field: Float32Array | undefined, kind: Coloring = 'none'): void {
    if (!this.viewport) return;
    if (isTexture(kind)) {
      // the texture coordinates (or the solid checker's reference) stay on the GPU: positions only
      this.viewport.update(positions);
      if (this.viewport.canvas.dataset.shading !== kind) this.viewport.setShading(kind);
      this.viewport.redraw();
      return;
    }
    if (this.viewport.canvas.dataset.shading && this.viewport.canvas.dataset.shading !== 'colors') this.viewport.setShading('colors');
    const colors = field ? colorize(field, kind === 'mean-curvature' ? 'diverging' : 'sequential') : new Float32Array(0);
    const c = colors.length ? colors : baseColors(positions.length / 3);
    try {
      // per mesh vertex; the viewport gathers them to its render vertices (texture seams)
      this.viewport.update(positions, c);
    } catch {
      // the view held more vertices (a highlight's markers): set the mesh again, camera kept
      const faces = this.flow.current?.faces ?? this.flow.input?.faces;
      if (faces) this.viewport.setMesh(new Float32Array(positions), faces, c, false);
    }
    this.viewport.redraw();
  }

  redrawField(kind: Coloring): void {
    if (this.flow.current) this.draw(this.flow.current.positions, kind === 'none' || isTexture(kind) ? undefined : this.field, kind);
  }

  dispose(): void {
    this.flow.dispose();
    this.viewport?.dispose();
    this.root.remove();
  }
}

let base: Float32Array | undefined;
function baseColors(n: number): Float32Array {
  if (!base || base.length !== 3 * n) {
    base = new Float32Array(3 * n);
    for (let i = 0; i < n; i++) base.set([0.8, 0.62, 0.38], 3 * i);
  }
  return base;
}
