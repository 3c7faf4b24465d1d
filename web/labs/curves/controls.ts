// The lab's toolbar: curve source, point count, play / pause / step / reset, step sizes, steps per
// frame, exports. It reports intents through callbacks and mirrors the state in `sync`.
import type { LabState } from './state';
import { POINT_COUNTS, PRESET_TITLES, PRESETS, RANGES, type PresetName, type Settings } from './settings';

export interface ControlEvents {
  preset(name: PresetName): void;
  settings(patch: Partial<Settings>): void;
  play(): void;
  step(): void;
  reset(): void;
  export(kind: 'svg' | 'json'): void;
}

function el<K extends keyof HTMLElementTagNameMap>(tag: K, props: Record<string, string | boolean> = {}, ...kids: (Node | string)[]): HTMLElementTagNameMap[K] {
  const e = document.createElement(tag);
  Object.assign(e, props);
  e.append(...kids);
  return e;
}

function labelled(text: string, control: HTMLElement, extra?: HTMLElement): HTMLLabelElement {
  return el('label', { className: 'ctl' }, `${text} `, control, ...(extra ? [extra] : []));
}

export class Controls {
  readonly root = el('div', { className: 'curve-toolbar' });
  private readonly preset = el('select', { id: 'curve-preset' });
  private readonly drawn = el('option', { value: '', textContent: 'drawn curve', disabled: true });
  private readonly n = el('select', { id: 'curve-n' });
  private readonly play = el('button', { id: 'curve-play', type: 'button' });
  private readonly posFrac = el('input', { id: 'curve-pos-frac', type: 'range', step: '0.01' });
  private readonly posOut = el('output', { id: 'curve-pos-frac-value' });
  private readonly isoTau = el('input', { id: 'curve-iso-tau', type: 'range', step: '0.01' });
  private readonly isoOut = el('output', { id: 'curve-iso-tau-value' });
  private readonly spf = el('input', { id: 'curve-spf', type: 'number', step: '1' });
  readonly fps = el('span', { id: 'curve-fps', className: 'fps' });

  constructor(parent: HTMLElement, on: ControlEvents) {
    this.preset.append(this.drawn, ...PRESETS.map((p) => el('option', { value: p, textContent: PRESET_TITLES[p] })));
    this.n.append(...POINT_COUNTS.map((c) => el('option', { value: String(c), textContent: String(c) })));
    Object.assign(this.posFrac, { min: String(RANGES.posFrac.min), max: String(RANGES.posFrac.max) });
    Object.assign(this.isoTau, { min: String(RANGES.isoTau.min), max: String(RANGES.isoTau.max) });
    Object.assign(this.spf, { min: String(RANGES.stepsPerFrame.min), max: String(RANGES.stepsPerFrame.max) });
    this.posFrac.title = 'Positions flow: fraction of its maximum stable step (which scales like the shortest edge cubed)';
    this.isoTau.title = 'Isometric flows: τ, stable in (0, 1) at any resolution';

    const button = (id: string, text: string, f: () => void) => {
      const b = el('button', { id, type: 'button', textContent: text });
      b.addEventListener('click', f);
      return b;
    };
    this.preset.addEventListener('change', () => on.preset(this.preset.value as PresetName));
    this.n.addEventListener('change', () => on.settings({ n: Number(this.n.value) }));
    this.play.addEventListener('click', () => on.play());
    this.posFrac.addEventListener('input', () => on.settings({ posFrac: Number(this.posFrac.value) }));
    this.isoTau.addEventListener('input', () => on.settings({ isoTau: Number(this.isoTau.value) }));
    this.spf.addEventListener('change', () => {
      const v = Math.round(Number(this.spf.value));
      if (Number.isFinite(v)) on.settings({ stepsPerFrame: Math.min(RANGES.stepsPerFrame.max, Math.max(RANGES.stepsPerFrame.min, v)) });
    });

    this.root.append(
      labelled('curve', this.preset),
      labelled('points', this.n),
      el('span', { className: 'ctl-group' }, this.play, button('curve-step', 'Step', on.step), button('curve-reset', 'Reset', on.reset)),
      labelled('positions τ / τmax', this.posFrac, this.posOut),
      labelled('isometric τ', this.isoTau, this.isoOut),
      labelled('steps / frame', this.spf),
      el('span', { className: 'ctl-group' }, button('curve-export-svg', 'Export SVG', () => on.export('svg')), button('curve-export-json', 'Export JSON', () => on.export('json'))),
      this.fps,
    );
    parent.append(this.root);
  }

  sync(s: LabState): void {
    const st = s.settings;
    this.drawn.hidden = s.source.kind !== 'sketch';
    this.preset.value = s.source.kind === 'preset' ? s.source.name : '';
    if (!POINT_COUNTS.includes(st.n as (typeof POINT_COUNTS)[number]) && !this.n.querySelector(`option[value="${st.n}"]`)) {
      this.n.append(el('option', { value: String(st.n), textContent: String(st.n) }));
    }
    this.n.value = String(st.n);
    this.play.textContent = s.playing ? 'Pause' : 'Play';
    this.play.setAttribute('aria-pressed', String(s.playing));
    this.posFrac.value = String(st.posFrac);
    this.posOut.textContent = st.posFrac.toFixed(2);
    this.isoTau.value = String(st.isoTau);
    this.isoOut.textContent = st.isoTau.toFixed(2);
    if (document.activeElement !== this.spf) this.spf.value = String(st.stepsPerFrame);
  }
}
