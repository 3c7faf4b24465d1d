// Custom-element attributes ↔ the labs' URL vocabulary (web/labs/curves/url.ts,
// web/labs/surfaces/settings.ts). Pure: the elements, the Embed button and the tests share it.
import { encodePoints } from '../labs/curves/codec';
import { FLOWS, type FlowName } from '../labs/curves/settings';

/** Attribute names → values (null when absent), e.g. from Element.getAttribute. */
export type AttrReader = (name: string) => string | null;

export const CURVE_ATTRIBUTES = ['preset', 'points', 'n', 'flows', 'step', 'steps-per-frame', 'autoplay', 'loop', 'controls', 'plots'] as const;
export const SURFACE_ATTRIBUTES = ['preset', 'src', 'example', 'operators', 'step', 'race', 'autoplay', 'colormap', 'normalize', 'wireframe', 'controls', 'plots'] as const;

/** A boolean attribute: present and not one of false / off / no / 0. */
export function flag(v: string | null): boolean {
  return v !== null && !['false', 'off', 'no', '0'].includes(v.trim().toLowerCase());
}

/** Inline points: `x,y x,y …`, JSON (`[[x,y],…]` or `[x,y,x,y,…]`), or the lab's link code. */
export function parsePoints(text: string): { code?: string; error?: string } {
  const t = text.trim();
  if (/^1[A-Za-z0-9_-]+$/.test(t)) return { code: t };
  let xy: number[];
  try {
    if (t.startsWith('[')) {
      const j = JSON.parse(t) as unknown;
      if (!Array.isArray(j)) throw new Error('not an array');
      xy = (j as unknown[]).flat() as number[];
    } else {
      xy = t.split(/[\s;]+/).filter(Boolean).flatMap((p) => p.split(',')).map(Number);
    }
  } catch (e) {
    return { error: `points: ${e instanceof Error ? e.message : String(e)}` };
  }
  if (xy.length % 2 !== 0) return { error: 'points: need x,y pairs' };
  if (xy.some((v) => typeof v !== 'number' || !Number.isFinite(v))) return { error: 'points: every coordinate must be a finite number' };
  if (xy.length < 6) return { error: 'points: need at least three points' };
  return { code: encodePoints(xy) };
}

export interface CurveConfig {
  params: URLSearchParams;
  flows: FlowName[];
  loop?: number | 'converged';
  controls: boolean;
  plots: boolean;
  problems: string[];
}

export function curveConfig(get: AttrReader): CurveConfig {
  const params = new URLSearchParams();
  const problems: string[] = [];
  const points = get('points');
  const preset = get('preset');
  if (points !== null && points.trim() !== '') {
    const p = parsePoints(points);
    if (p.code) params.set('pts', p.code);
    else problems.push(p.error!);
  } else if (preset) params.set('preset', preset.trim());
  const n = get('n');
  if (n) params.set('n', n.trim());
  const step = get('step');
  if (step) {
    const [tau, frac] = step.split(',').map((s) => s.trim());
    params.set('tau', tau);
    params.set('pf', frac || tau);
  }
  const spf = get('steps-per-frame');
  if (spf) params.set('spf', spf.trim());
  if (flag(get('autoplay'))) params.set('play', '1');
  let flows = FLOWS.slice() as FlowName[];
  const fl = get('flows');
  if (fl) {
    const names = fl.split(/[\s,]+/).filter(Boolean);
    const bad = names.filter((f) => !(FLOWS as readonly string[]).includes(f));
    if (bad.length) problems.push(`unknown flow ${bad.join(', ')} (use ${FLOWS.join(', ')})`);
    const good = names.filter((f): f is FlowName => (FLOWS as readonly string[]).includes(f));
    if (good.length) flows = [...new Set(good)];
  }
  const loopAttr = get('loop');
  let loop: CurveConfig['loop'];
  if (loopAttr !== null && flag(loopAttr)) {
    const v = Number(loopAttr);
    loop = loopAttr.trim() === '' || loopAttr.trim() === 'converged' || loopAttr.trim() === 'true' ? 'converged' : Number.isInteger(v) && v > 0 ? v : undefined;
    if (loop === undefined) problems.push(`loop="${loopAttr}": use a step count or "converged"`);
  }
  return { params, flows, loop, controls: flag(get('controls')), plots: flag(get('plots')), problems };
}

export interface SurfaceConfig {
  params: URLSearchParams;
  /** An OBJ to fetch (relative to the page), when the source is not a generated example. */
  src?: string;
  controls: boolean;
  plots: boolean;
}

export function surfaceConfig(get: AttrReader, examples: readonly string[]): SurfaceConfig {
  const params = new URLSearchParams();
  // a named experiment (the lab's `preset`, e.g. figure-2); the other attributes override it
  const preset = get('preset')?.trim();
  if (preset) params.set('preset', preset);
  const src = get('src')?.trim();
  const example = get('example')?.trim() || (src && examples.includes(src) ? src : undefined);
  if (example) params.set('mesh', example);
  const ops = get('operators');
  if (ops) params.set('ops', ops.split(/[\s,]+/).filter(Boolean).join(','));
  const step = get('step');
  if (step) params.set('t', step.trim());
  const color = get('colormap');
  if (color) params.set('color', color.trim());
  const race = get('race');
  if (race) params.set('race', race.trim());
  const norm = get('normalize');
  if (norm) params.set('norm', norm.trim());
  if (flag(get('wireframe'))) params.set('wire', '1');
  if (flag(get('autoplay'))) params.set('play', '1');
  return { params, src: example ? undefined : src || undefined, controls: flag(get('controls')), plots: flag(get('plots')) };
}

export const DEC_ATTRIBUTES = ['complex', 'view', 'formula', 'dual', 'controls'] as const;

export interface DecConfig {
  /** The DEC lab's URL vocabulary (web/labs/dec/url.ts): cx, view, f, dual. */
  params: URLSearchParams;
  controls: boolean;
}

/** `<decflow-dec>` attributes → the DEC lab's parameters (the lab checks the names and says what it ignored). */
export function decConfig(get: AttrReader): DecConfig {
  const params = new URLSearchParams();
  const pairs = [['complex', 'cx'], ['view', 'view'], ['formula', 'f'], ['dual', 'dual']] as const;
  for (const [attr, key] of pairs) {
    const v = get(attr)?.trim();
    if (v) params.set(key, v);
  }
  return { params, controls: flag(get('controls')) };
}
