// Curves lab: draw a closed curve (or pick a preset) and watch the positions flow and the two
// isometric flows side by side, in step. Wiring only: state in ./state, one concept per module.
import type { HelpEntry, LabInstance, Shortcut } from '../../app/lab';
import type { CurveKernels } from '../../wasm/curve-kernels';
import { Controls } from './controls';
import './curves.css';
import { curvesJson, curvesSvg, download } from './export';
import { Panel } from './panel';
import { FlowRunner } from './runner';
import { CURVE_HELP } from './help';
import { FLOWS, type CurveSource, type FlowName, type Settings } from './settings';
import { SketchPad } from './sketch';
import { curvePoints, shapeFromStroke } from './source';
import { createStore, type LabState } from './state';
import { readParams, writeParams } from './url';

/** The Curves lab (web/app/lab.ts); `apply` takes the URL vocabulary: preset / pts, n, tau, pf, spf, play. */
export type CurvesLab = LabInstance;

/** Options of the app's lab and of the `<decflow-curve>` element. */
export interface CurvesLabOptions {
  /** The starting state, in the URL vocabulary (see ./url). */
  params?: URLSearchParams;
  /** Show the toolbar and the drawing panel (default true). */
  controls?: boolean;
  /** Show the metric plots (default true). */
  plots?: boolean;
  /** Which flow panels to show, in order (default all three). */
  flows?: readonly FlowName[];
  /** Restart from the initial curve after this many steps, or 'converged' when every flow settled. */
  loop?: number | 'converged';
  /** Extra buttons for the toolbar (the app's Embed button). */
  toolbar?: HTMLElement[];
  /** Called after every state change with the state in the URL vocabulary. */
  onState?: (params: URLSearchParams, playing: boolean) => void;
}

const PLOT_INTERVAL_MS = 120;

function errorText(e: unknown): string {
  return e instanceof Error ? e.message : String(e);
}

function sameCurve(a: Pick<LabState, 'source' | 'settings'>, b: Pick<LabState, 'source' | 'settings'>): boolean {
  return writeParams(a.source, a.settings).toString() === writeParams(b.source, b.settings).toString();
}

/** Relative energy change per frame below which a flow counts as settled (loop 'converged'). */
const SETTLED = 1e-7;
/** A 'converged' loop restarts after this many steps at the latest. */
const LOOP_MAX_STEPS = 20_000;

/** An element with a class name and, optionally, its text. */
function make<K extends keyof HTMLElementTagNameMap>(tag: K, className: string, text?: string): HTMLElementTagNameMap[K] {
  const e = document.createElement(tag);
  if (className) e.className = className;
  if (text !== undefined) e.textContent = text;
  return e;
}

/** The lab's state, DOM and play loop; `createCurvesLab` wraps it as a LabInstance. */
class CurvesLabView {
  readonly store = createStore();
  private readonly controls: Controls;
  private readonly message: HTMLParagraphElement;
  private readonly sketch: SketchPad;
  readonly panels: Panel[];
  private initial: Float64Array = new Float64Array();
  private raf = 0;
  private lastPlot = 0;
  private fps = { frames: 0, since: 0 };
  private ready = false;
  private disposed = false;

  constructor(private readonly root: HTMLElement, private readonly kernels: CurveKernels, private readonly opts: CurvesLabOptions) {
    this.head();
    this.controls = this.makeControls();
    this.message = make('p', 'curve-message');
    this.message.id = 'curve-message';
    this.message.setAttribute('role', 'alert');
    this.message.hidden = true;
    const grid = make('div', 'curves-grid');
    root.append(grid);
    this.sketch = this.drawPanel(grid);
    this.panels = (opts.flows ?? FLOWS).map((f) => new Panel(grid, f));
    grid.style.setProperty('--curve-cells', String(this.panels.length + (opts.controls === false ? 0 : 1)));
    if (opts.toolbar) this.controls.root.append(...opts.toolbar);
    this.store.subscribe((s, prev) => this.onChange(s, prev));
    this.first();
  }

  /** The root's classes and the heading with its one-line hint. */
  private head(): void {
    const root = this.root;
    root.classList.add('curves-lab');
    root.classList.toggle('no-controls', this.opts.controls === false);
    root.classList.toggle('no-plots', this.opts.plots === false);
    const head = make('div', 'curves-head');
    head.append(
      make('h2', '', 'Curves'),
      make('p', '', 'Three flows of ∫κ² ds, side by side and in step: on the positions, and isometric in curvature space (free, or kept closed).'),
    );
    root.append(head);
  }

  /** The toolbar, its intents wired to the lab. */
  private makeControls(): Controls {
    return new Controls(this.root, {
      preset: (name) => this.load({ kind: 'preset', name }, this.store.get().settings),
      settings: (patch) => {
        const s = this.store.get();
        if (patch.n !== undefined && patch.n !== s.settings.n) this.load(s.source, { ...s.settings, ...patch });
        else this.store.setSettings(patch);
      },
      play: () => this.togglePlay(),
      step: () => this.stepOnce(),
      reset: () => this.reset(),
      export: (kind) => this.exportCurves(kind),
    });
  }

  /** The drawing cell (first in the grid, holding the message) and its sketch pad. */
  private drawPanel(grid: HTMLElement): SketchPad {
    const drawCell = make('section', 'curve-panel draw-panel');
    const drawBox = make('div', 'curve-view');
    const drawHint = make('p', 'draw-hint', 'Mouse, finger or pen: one stroke, closed on release, resampled to the point count.');
    drawCell.append(make('h3', '', 'Draw a closed curve'), drawBox, this.message, drawHint);
    grid.append(drawCell);
    return new SketchPad(drawBox, (stroke) => {
      try {
        this.load({ kind: 'sketch', shape: shapeFromStroke(this.kernels, stroke) }, this.store.get().settings);
      } catch (e) {
        this.store.set({ message: errorText(e) });
      }
    });
  }

  /** The first curve: from the options (a link's parameters), else the defaults. */
  private first(): void {
    const firstParams = this.opts.params ?? new URLSearchParams();
    const fromLink = readParams(firstParams);
    if (!this.load(fromLink.source, fromLink.settings)) this.load({ kind: 'preset', name: 'star' }, fromLink.settings);
    if (fromLink.problems.length > 0) this.store.set({ message: fromLink.problems.join('; ') });
    this.ready = true;
    if (firstParams.get('play') === '1') this.store.set({ playing: true });
  }

  /** Mirror a state change in the controls, the message, the URL and the play loop. */
  private onChange(s: LabState, prev: LabState): void {
    this.controls.sync(s);
    this.message.hidden = s.message === undefined;
    this.message.textContent = s.message ?? '';
    this.root.dataset.playing = String(s.playing);
    if (this.ready && (s.source !== prev.source || s.settings !== prev.settings || s.playing !== prev.playing)) {
      this.opts.onState?.(this.params(), s.playing);
    }
    if (s.playing && !prev.playing) {
      this.fps = { frames: 0, since: 0 };
      this.schedule();
    }
  }

  /** Ask for the next frame unless one is already asked for. */
  schedule(): void {
    if (this.raf === 0) this.raf = requestAnimationFrame((now) => this.tick(now));
  }

  /** Play / pause. */
  togglePlay(): void {
    this.store.set({ playing: !this.store.get().playing });
  }

  /** Pause and advance every flow by one step. */
  stepOnce(): void {
    this.store.set({ playing: false });
    this.advance(1, true);
  }

  /** Pause and restart every flow from the first curve. */
  reset(): void {
    this.store.set({ playing: false });
    this.start(this.initial);
  }

  /** All three panels restart from `points`. */
  private start(points: Float64Array): void {
    for (const p of this.panels) {
      p.runner?.free();
      p.attach(new FlowRunner(this.kernels, p.flow, points));
    }
  }

  /** Make the curve of `source` with `settings.n` points and restart; on failure keep everything and say why. */
  private load(source: CurveSource, settings: Settings): boolean {
    try {
      const points = curvePoints(this.kernels, source, settings.n);
      this.initial = points;
      this.sketch.setCurve(points);
      this.start(points);
      this.store.set({ source, settings, message: undefined });
      return true;
    } catch (e) {
      this.store.set({ message: errorText(e) });
      return false;
    }
  }

  /** Advance every flow by `count` steps (restarting a finished loop) and redraw. */
  private advance(count: number, plots: boolean): void {
    const s = this.store.get().settings;
    const before = this.panels.map((p) => p.runner!.report.energy);
    for (const p of this.panels) p.runner!.advance(count, p.flow === 'positions' ? s.posFrac : s.isoTau);
    if (this.opts.loop !== undefined && this.shouldRestart(before)) this.start(this.initial);
    for (const p of this.panels) p.render(plots || this.opts.loop !== undefined);
  }

  /** Whether a looping lab starts again: every flow failed, the step limit, or every flow settled. */
  private shouldRestart(before: number[]): boolean {
    const panels = this.panels;
    if (panels.every((p) => p.runner!.error !== undefined)) return true;
    const step = Math.max(...panels.map((p) => p.runner!.report.step));
    if (typeof this.opts.loop === 'number') return step >= this.opts.loop;
    if (step >= LOOP_MAX_STEPS) return true;
    return panels.every((p, i) => {
      const r = p.runner!;
      return r.error !== undefined || Math.abs(r.report.energy - before[i]) <= SETTLED * Math.abs(before[i]);
    });
  }

  /** The current state in the URL vocabulary (play=1 while playing). */
  params(): URLSearchParams {
    const s = this.store.get();
    const p = writeParams(s.source, s.settings);
    if (s.playing) p.set('play', '1');
    return p;
  }

  /** One animation frame while playing: steps, plots now and then, the fps readout. */
  private tick(now: number): void {
    this.raf = 0;
    if (!this.store.get().playing || this.root.hidden || this.disposed) return;
    const plots = now - this.lastPlot >= PLOT_INTERVAL_MS;
    if (plots) this.lastPlot = now;
    this.advance(this.store.get().settings.stepsPerFrame, plots);
    this.countFrame(now);
    if (this.opts.loop === undefined && this.panels.every((p) => p.runner!.error !== undefined)) {
      this.store.set({ playing: false });
      for (const p of this.panels) p.render(true);
      return;
    }
    this.schedule();
  }

  /** Count a frame; every half second show the frame rate. */
  private countFrame(now: number): void {
    this.fps.frames++;
    if (now - this.fps.since < 500) return;
    const rate = this.fps.since > 0 ? (1000 * this.fps.frames) / (now - this.fps.since) : 0;
    this.root.dataset.fps = rate.toFixed(1);
    this.controls.fps.textContent = rate > 0 ? `${rate.toFixed(0)} fps` : '';
    this.fps = { frames: 0, since: now };
  }

  /** Download every flow's curve as SVG or JSON. */
  private exportCurves(kind: 'svg' | 'json'): void {
    const curves = this.panels.map((p) => ({ flow: p.flow, step: p.runner!.report.step, initial: this.initial, points: p.runner!.current() }));
    const s = this.store.get();
    if (kind === 'svg') download(curvesSvg(curves), 'decflow-curves.svg', 'image/svg+xml');
    else {
      const source = s.source.kind === 'preset' ? s.source.name : 'drawn';
      download(curvesJson(curves, { source, settings: s.settings }), 'decflow-curves.json', 'application/json');
    }
  }

  /** The user edited the hash: a different curve reloads, problems show, play follows. */
  apply(params: URLSearchParams): void {
    const s = this.store.get();
    const u = readParams(params);
    if (!sameCurve(u, s)) this.load(u.source, u.settings);
    if (u.problems.length > 0) this.store.set({ message: u.problems.join('; ') });
    if (params.has('play')) this.store.set({ playing: params.get('play') === '1' });
  }

  /** Redraw every panel (plots included). */
  renderAll(): void {
    for (const p of this.panels) p.render(true);
  }

  /** Stop the loop, free the runners, empty the root. */
  dispose(): void {
    this.disposed = true;
    this.store.set({ playing: false });
    cancelAnimationFrame(this.raf);
    for (const p of this.panels) p.runner?.free();
    this.root.replaceChildren();
  }
}

/** Build the Curves lab into `root` (see CurvesLabOptions). */
export function createCurvesLab(root: HTMLElement, kernels: CurveKernels, opts: CurvesLabOptions = {}): CurvesLab {
  const lab = new CurvesLabView(root, kernels, opts);
  const shortcuts: Shortcut[] = [
    { key: ' ', label: 'play / pause', run: () => lab.togglePlay() },
    { key: 's', label: 'one step', run: () => lab.stepOnce() },
    { key: 'r', label: 'reset to the first curve', run: () => lab.reset() },
  ];
  return {
    shortcuts,
    params: () => lab.params(),
    help: (): HelpEntry[] => lab.panels.map((p) => CURVE_HELP[p.flow]),
    show() {
      lab.renderAll();
      if (lab.store.get().playing) lab.schedule();
    },
    apply(params) {
      lab.apply(params);
      lab.renderAll();
    },
    get playing() {
      return lab.store.get().playing;
    },
    setPlaying(on) {
      if (on !== lab.store.get().playing) lab.store.set({ playing: on });
    },
    dispose: () => lab.dispose(),
  };
}
