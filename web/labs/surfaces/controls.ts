// The Surfaces lab's toolbars: the mesh (examples, open or drop an OBJ, the page message), and the
// flow row: play / step / reset / cancel / fit, the number of panels, each flow's own parameter
// controls generated from its description (./flows; a flow's group shows while a panel runs it),
// the colour map and the wireframe. Reports intents through callbacks and mirrors the state in
// `sync`.
import { SURFACE_FIELD, entry } from '../../generated/choices';
import { attachFileDrop } from '../../widgets/file-drop';
import { EXAMPLES } from './examples';
import { FLOWS, FLOW_NAMES, type ParamSpec, type ParamValue } from './flows';
import { COLOR_NAMES, MAX_PANELS, RACE_RANGE, isFileMesh, isTexture } from './settings';
import type { SurfaceState } from './state';

export interface ControlEvents {
  example(name: string): void;
  /** A file was opened or dropped (the lab reads it, with progress). */
  file(file: File): void;
  fileError(message: string): void;
  play(): void;
  step(): void;
  reset(): void;
  cancel(): void;
  fit(): void;
  panels(n: number): void;
  param(key: string, value: ParamValue): void;
  color(name: SurfaceState['settings']['colorMap']): void;
  wireframe(on: boolean): void;
  /** Race mode on with this budget in seconds, or off (undefined). */
  race(seconds: number | undefined): void;
  dismiss(): void;
}

function el<K extends keyof HTMLElementTagNameMap>(tag: K, props: Record<string, unknown> = {}, label?: string): HTMLElementTagNameMap[K] {
  const e = Object.assign(document.createElement(tag), props);
  if (label) e.setAttribute('aria-label', label);
  return e;
}

function labeled(text: string, control: HTMLElement, title?: string): HTMLLabelElement {
  const l = el('label', title ? { title } : {});
  l.append(text, ' ', control);
  return l;
}

/** The control for one parameter; `set` mirrors a value, `on` reports a change. */
interface ParamControl {
  el: HTMLElement;
  input: HTMLElement;
  set(v: ParamValue): void;
}

function paramControl(spec: ParamSpec, on: (v: ParamValue) => void): ParamControl {
  const id = spec.id ?? `surface-${spec.key}`;
  if (spec.kind === 'flag') {
    const input = el('input', { type: 'checkbox', id });
    input.addEventListener('change', () => on(input.checked));
    return { el: labeled(spec.label, input, spec.title), input, set: (v) => void (input.checked = v === true) };
  }
  if (spec.kind === 'choice') {
    const s = el('select', { id }, spec.label);
    for (const c of spec.choices) s.append(new Option(c.name, c.name));
    s.addEventListener('change', () => on(s.value));
    return { el: labeled(spec.label, s, spec.title), input: s, set: (v) => void (s.value = String(v)) };
  }
  const input = el('input', { type: 'number', id, min: String(spec.min), max: String(spec.max), step: 'any' }, spec.title);
  let last: ParamValue = spec.default;
  input.addEventListener('change', () => {
    const v = Number(input.value);
    if (input.value.trim() !== '' && Number.isFinite(v)) on(Math.min(spec.max, Math.max(spec.min, v)));
    else input.value = String(last);
  });
  return { el: labeled(spec.label, input, spec.title), input, set: (v) => void ((last = v), (input.value = String(v))) };
}

export class Controls {
  readonly source = el('div', { className: 'toolbar surface-source' });
  readonly flowRow = el('div', { className: 'toolbar flow-controls' });
  /** The page message (a file that did not load, what a link changed): at the head of the side
   *  column, wrapping, dismissable, so it never moves the views. */
  readonly message = el('div', { className: 'lab-message', id: 'surface-message' });
  private readonly messageText = el('span');
  private readonly example = el('select', { id: 'surface-example' }, 'example mesh');
  private readonly fileOption = new Option('(file)', '');
  private readonly play = el('button', { type: 'button', textContent: 'Play', id: 'surface-play' });
  private readonly count = el('select', { id: 'surface-panels' }, 'number of panels');
  private readonly color = el('select', { id: 'surface-color' }, 'colour map');
  private readonly wire = el('input', { type: 'checkbox', id: 'surface-wire' });
  private readonly raceOn = el('input', { type: 'checkbox', id: 'surface-race-on' });
  private raceBudget?: HTMLElement;
  private readonly raceSeconds = el('input', { type: 'number', id: 'surface-race', min: String(RACE_RANGE.min), max: String(RACE_RANGE.max), step: '1' }, 'race budget in seconds');
  private readonly params = new Map<string, ParamControl>();
  private readonly groups = new Map<string, HTMLElement>();

  constructor(root: HTMLElement, on: ControlEvents) {
    for (const [id, ex] of Object.entries(EXAMPLES)) this.example.append(new Option(ex.label, id));
    this.example.append(this.fileOption);
    this.example.addEventListener('change', () => this.example.value && on.example(this.example.value));
    const picker = attachFileDrop(root, {
      accept: '.obj,text/plain',
      label: 'Open OBJ…',
      onFile: () => {}, // onPick takes every file
      onPick: (f) => on.file(f),
      maxBytes: 256 * 2 ** 20, // the kernels' OBJ limit (decflow_dec::obj::MAX_BYTES)
      onError: (m) => on.fileError(m),
    });
    this.message.setAttribute('role', 'status');
    this.message.hidden = true;
    const dismiss = el('button', { type: 'button', textContent: '×', className: 'dismiss' }, 'dismiss the message');
    dismiss.addEventListener('click', () => on.dismiss());
    this.message.append(this.messageText, dismiss);
    this.source.append(el('h2', { textContent: 'Surfaces' }), this.example, picker, el('span', { className: 'hint', textContent: 'or drop an .obj file here' }));

    const button = (id: string, text: string, f: () => void, title?: string) => {
      const b = el('button', { type: 'button', textContent: text, id, ...(title ? { title } : {}) });
      b.addEventListener('click', f);
      return b;
    };
    this.play.addEventListener('click', () => on.play());
    for (let n = 1; n <= MAX_PANELS; n++) this.count.append(new Option(String(n), String(n)));
    this.count.addEventListener('change', () => on.panels(Number(this.count.value)));
    for (const v of COLOR_NAMES) this.color.append(new Option(v === 'none' ? 'none' : isTexture(v) ? `texture: ${v}` : (entry(SURFACE_FIELD, v)?.label ?? v), v));
    this.color.addEventListener('change', () => on.color(this.color.value as SurfaceState['settings']['colorMap']));
    this.wire.addEventListener('change', () => on.wireframe(this.wire.checked));
    const actions = el('span', { className: 'ctl-group' });
    actions.append(this.play, button('surface-step', 'Step', on.step), button('surface-reset', 'Reset', on.reset),
      button('surface-fit', 'Fit', on.fit, 'Frame the mesh in every view (F)'), button('surface-cancel', 'Cancel', on.cancel));
    actions.lastElementChild!.className = 'cancel';
    this.flowRow.append(actions, labeled('panels', this.count));
    for (const f of FLOW_NAMES) {
      const group = el('span', { className: 'ctl-group flow-params' });
      group.dataset.flow = f;
      for (const spec of FLOWS[f].params) {
        const c = paramControl(spec, (v) => on.param(spec.key, v));
        this.params.set(spec.key, c);
        group.append(c.el);
      }
      this.groups.set(f, group);
      this.flowRow.append(group);
    }
    this.flowRow.append(labeled('colour', this.color), labeled('wireframe', this.wire), this.raceGroup(on));
    root.append(this.source, this.flowRow);
  }

  /** The race (seed Figure 3): on / off and the budget every panel gets. */
  private raceGroup(on: ControlEvents): HTMLElement {
    const g = el('span', { className: 'ctl-group race-controls', title: 'The race (seed Figure 3): every panel gets the same wall-clock budget and runs at its own largest stable step' });
    const seconds = () => {
      const v = Number(this.raceSeconds.value);
      return Number.isFinite(v) && this.raceSeconds.value.trim() !== '' ? Math.min(RACE_RANGE.max, Math.max(RACE_RANGE.min, v)) : RACE_RANGE.default;
    };
    this.raceOn.addEventListener('change', () => on.race(this.raceOn.checked ? seconds() : undefined));
    this.raceSeconds.addEventListener('change', () => on.race(seconds()));
    this.raceBudget = labeled('s', this.raceSeconds, 'Every panel\'s budget in seconds');
    g.append(labeled('race', this.raceOn), this.raceBudget);
    return g;
  }

  sync(s: SurfaceState): void {
    const st = s.settings;
    const file = isFileMesh(st.mesh);
    this.fileOption.hidden = !file;
    this.example.value = file ? '' : st.mesh;
    const racing = st.race !== undefined;
    this.play.textContent = racing ? (s.playing ? 'Stop' : 'Race') : s.playing ? 'Pause' : 'Play';
    this.raceOn.checked = racing;
    if (this.raceBudget) this.raceBudget.hidden = !racing;
    if (document.activeElement !== this.raceSeconds) this.raceSeconds.value = String(st.race ?? RACE_RANGE.default);
    this.play.setAttribute('aria-pressed', String(s.playing));
    this.count.value = String(st.panels.length);
    for (const [key, c] of this.params) if (document.activeElement !== c.input) c.set(st.params[key]);
    const used = new Set(st.panels.map((p) => p.flow));
    for (const [f, g] of this.groups) g.hidden = !used.has(f as never);
    this.color.value = st.colorMap;
    this.wire.checked = st.wireframe;
    this.message.hidden = !s.message?.text;
    this.messageText.textContent = s.message?.text ?? '';
    this.message.classList.toggle('err', s.message?.error === true);
  }

  /** Extra buttons (the app's Embed button) at the end of the flow row. */
  addButtons(buttons: HTMLElement[]): void {
    this.flowRow.append(...buttons);
  }
}
