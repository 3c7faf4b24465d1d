// The Surfaces lab's settings ↔ its URL vocabulary (`#/surfaces?mesh=…&ops=…&t=…`), so a link
// reproduces an experiment. Pure. Bad or out-of-range values fall back or are clamped, and each
// such change is listed in `problems` for the page to show.
//
//   mesh    an example's name (the kernels' SURFACE_EXAMPLE), or file:<name> for an opened OBJ
//           (the file itself is not in the link)
//   res     the example's resolution (icosphere level / torus grid), 0–7
//   preset  a named experiment (./presets: the kernels' surface_preset list, e.g. figure-2): its
//           mesh, panels, steps, colour and race budget; the link's own values override them, and
//           the link written back spells the expanded settings out (no preset key)
//   ops     the panels, comma-separated: a Laplacian's name (MCF with it: umbrella, cotan, …), a
//           flow's name (conformal), or flow:variant — the flow's panel-level choice (./flows
//           VariantUi): mcf:cotan, conformal:conformal-no-handles (or its alias no-handles)
//   t, norm, fixed, fixbd, solver, tau, eigen, cons
//           the flows' parameters (./flows: each flow's own list), flags as 1 / 0; cons is the
//           constraint set of the conformal panels whose entry names none
//   color   none or a per-vertex field; wire=1 the wireframe
//   race    the race (seed Figure 3): every panel's wall-clock budget in seconds; 0 turns it off
//   play=1  playing (the shell adds it)
import { clampNote } from '../../app/clamp';
import { LAPLACIAN_NAMES, SURFACE_EXAMPLE_NAMES, type LaplacianName, type SurfaceFlowName } from '../../generated/choices';
import { ALL_PARAMS, FLOWS, FLOW_NAMES, variantName, type ParamSpec, type ParamValue, type ParamValues } from './flows';
import { PRESET_NAMES, expandPreset } from './presets';
import { COLOR_NAMES, DEFAULT_LAPLACIAN, MAX_PANELS, RACE_RANGE, defaultSettings, isFileMesh, type PanelSpec, type SurfaceSettings } from './settings';

export const RES_RANGE = { min: 0, max: 7 } as const;

/** What a link leaves out, per example: its defaults (./examples). */
export type ExampleDefaults = (mesh: string) => { params?: ParamValues; res?: number };

export interface UrlState {
  settings: SurfaceSettings;
  /** Each value that was ignored or changed, in a sentence. */
  problems: string[];
}

const isLaplacian = (s: string): s is LaplacianName => (LAPLACIAN_NAMES as readonly string[]).includes(s);
const isFlow = (s: string): s is SurfaceFlowName => (FLOW_NAMES as readonly string[]).includes(s);

/** One `ops` entry as a panel, or undefined: a Laplacian's name (MCF), a flow's name (its
 *  default variant: the default Laplacian, or the lab-wide `cons`), or flow:variant. */
export function parsePanel(token: string): PanelSpec | undefined {
  const [a, b, extra] = token.split(':');
  if (extra !== undefined) return undefined;
  if (b === undefined) {
    if (isLaplacian(a)) return { flow: 'mcf', laplacian: a };
    if (isFlow(a)) return { flow: a, laplacian: DEFAULT_LAPLACIAN };
    return undefined;
  }
  if (!isFlow(a)) return undefined;
  const v = FLOWS[a].variant;
  const name = variantName(v, b);
  if (name === undefined) return undefined;
  return v.field === 'laplacian' ? { flow: a, laplacian: name as LaplacianName } : { flow: a, laplacian: DEFAULT_LAPLACIAN, constraints: name as PanelSpec['constraints'] };
}

/** A panel's `ops` entry: the Laplacian's name for MCF (today's links), the flow's name for a
 *  panel that takes the lab-wide default, else flow:variant. */
export function formatPanel(p: PanelSpec): string {
  const v = FLOWS[p.flow].variant;
  if (v.field === 'constraints') return p.constraints ? `${p.flow}:${p.constraints}` : p.flow;
  return p.flow === 'mcf' ? p.laplacian : `${p.flow}:${p.laplacian}`;
}

/** The `ops` entries a link may use, for a message. */
const panelForms = () => [...LAPLACIAN_NAMES, ...FLOW_NAMES.filter((f) => !FLOWS[f].usesLaplacian), ...FLOW_NAMES.map((f) => `${f}:${FLOWS[f].variant.field === 'laplacian' ? 'LAPLACIAN' : FLOWS[f].variant.choices.map((c) => c.aliases?.[0] ?? c.name).join('|')}`)].join(', ');

function readValue(spec: ParamSpec, raw: string, problems: string[]): ParamValue | undefined {
  if (spec.kind === 'flag') {
    if (raw === '1' || raw === '0') return raw === '1';
    problems.push(`ignored ${spec.key}=${raw}: use 1 or 0`);
    return undefined;
  }
  if (spec.kind === 'choice') {
    if (spec.choices.some((c) => c.name === raw)) return raw;
    if (spec.aliases && raw in spec.aliases) return spec.aliases[raw];
    problems.push(`ignored ${spec.key}=${raw}: use ${spec.choices.map((c) => c.name).join(', ')}`);
    return undefined;
  }
  const v = Number(raw);
  if (raw.trim() === '' || !Number.isFinite(v)) {
    problems.push(`ignored ${spec.key}=${raw}: not a number`);
    return undefined;
  }
  return clampNote(spec.key, v, spec.min, spec.max, problems);
}

function readPanels(raw: string | null, problems: string[]): PanelSpec[] | undefined {
  if (raw === null) return undefined;
  const tokens = raw.split(',').filter(Boolean);
  const panels: PanelSpec[] = [];
  for (const t of tokens) {
    const p = parsePanel(t);
    if (p) panels.push(p);
    else problems.push(`ignored panel '${t}' (use ${panelForms()})`);
  }
  if (panels.length > MAX_PANELS) problems.push(`at most ${MAX_PANELS} panels: kept the first ${MAX_PANELS}`);
  return panels.length ? panels.slice(0, MAX_PANELS) : undefined;
}

export function readParams(p: URLSearchParams, exampleDefaults: ExampleDefaults = () => ({})): UrlState {
  const problems: string[] = [];
  const s = defaultSettings();
  const presetName = p.get('preset');
  const preset = presetName === null ? undefined : expandPreset(presetName);
  if (presetName !== null && !preset) problems.push(`unknown preset '${presetName}' (use ${PRESET_NAMES.join(', ')})`);
  if (preset) s.mesh = preset.mesh;
  const mesh = p.get('mesh');
  if (mesh && ((SURFACE_EXAMPLE_NAMES as readonly string[]).includes(mesh) || isFileMesh(mesh))) s.mesh = mesh;
  else if (mesh) problems.push(`unknown mesh '${mesh}' (use ${SURFACE_EXAMPLE_NAMES.join(', ')})`);
  const ex = exampleDefaults(s.mesh);
  Object.assign(s.params, ex.params);
  s.res = ex.res;
  if (preset) {
    // the preset over the example's defaults; the link's own values below override both
    Object.assign(s.params, preset.params);
    s.panels = preset.panels;
    s.colorMap = preset.colorMap;
    s.race = preset.race;
  }
  const res = p.get('res');
  if (res !== null) {
    const v = Number(res);
    if (Number.isInteger(v)) s.res = clampNote('res', v, RES_RANGE.min, RES_RANGE.max, problems);
    else problems.push(`ignored res=${res}: not an integer`);
  }
  s.panels = readPanels(p.get('ops'), problems) ?? s.panels;
  for (const spec of ALL_PARAMS) {
    const raw = p.get(spec.key);
    const v = raw === null ? undefined : readValue(spec, raw, problems);
    if (v !== undefined) s.params[spec.key] = v;
  }
  const color = p.get('color');
  if (color !== null && (COLOR_NAMES as readonly string[]).includes(color)) s.colorMap = color as SurfaceSettings['colorMap'];
  else if (color !== null) problems.push(`ignored color=${color}: use ${COLOR_NAMES.join(', ')}`);
  s.wireframe = p.get('wire') === '1';
  const race = p.get('race');
  if (race !== null) {
    const v = Number(race);
    if (race.trim() === '' || !Number.isFinite(v)) problems.push(`ignored race=${race}: not a number of seconds`);
    else s.race = v === 0 ? undefined : clampNote('race', v, RACE_RANGE.min, RACE_RANGE.max, problems);
  }
  return { settings: s, problems };
}

const text = (v: ParamValue) => (typeof v === 'boolean' ? (v ? '1' : '0') : String(v));

export function writeParams(s: SurfaceSettings, exampleDefaults: ExampleDefaults = () => ({})): URLSearchParams {
  const p = new URLSearchParams();
  const ex = exampleDefaults(s.mesh);
  p.set('mesh', s.mesh);
  if (s.res !== undefined && s.res !== ex.res) p.set('res', String(s.res));
  p.set('ops', s.panels.map(formatPanel).join(','));
  const used = new Set(s.panels.map((x) => x.flow));
  for (const spec of ALL_PARAMS) {
    const v = s.params[spec.key];
    const def = ex.params?.[spec.key] ?? spec.default;
    // each step is always written for the flows on screen (a link states its step)
    const isStep = FLOW_NAMES.some((f) => used.has(f) && FLOWS[f].stepKey === spec.key);
    if (isStep || v !== def) p.set(spec.key, text(v));
  }
  if (s.colorMap !== 'none') p.set('color', s.colorMap);
  if (s.wireframe) p.set('wire', '1');
  if (s.race !== undefined) p.set('race', String(s.race));
  return p;
}
