// The HTML snippet for the current lab state: the module's script tag and one element whose
// attributes reproduce the view (inverse of ./attrs), with a line of fallback text inside it. Pure.
// The fallback needs no script: the browser shows an unknown element's content, and once the module
// defines the element its shadow root (no slot) hides that content. So a page whose script URL is
// wrong, or that the reader opens without JavaScript, says so where the figure would stand.
import { DEFAULT_SETTINGS, FLOWS } from '../labs/curves/settings';

export interface SnippetOptions {
  /** Absolute (or page-relative) URL of decflow.js. */
  moduleUrl: string;
  /** Include the `controls` / `plots` attributes (the app view shows both). */
  controls?: boolean;
  plots?: boolean;
}

const esc = (v: string) => v.replace(/&/g, '&amp;').replace(/"/g, '&quot;').replace(/</g, '&lt;');

/** The text an element shows until the module at `url` defines it. */
export function fallbackText(url: string): string {
  return `A decflow figure loads here from ${url}. If this line stays, that script could not be loaded (or JavaScript is off).`;
}

/** The element on its own lines: the opening tag with the attributes, the fallback, the closing tag. */
function element(tag: string, attrs: [string, string | true][], url: string): string {
  const body = attrs.map(([k, v]) => (v === true ? ` ${k}` : ` ${k}="${esc(v)}"`)).join('');
  return `<${tag}${body}>\n  ${esc(fallbackText(url))}\n</${tag}>`;
}

function script(url: string): string {
  return `<script type="module" src="${esc(url)}"></script>`;
}

function flags(o: SnippetOptions, play: boolean): [string, true][] {
  const out: [string, true][] = [];
  if (play) out.push(['autoplay', true]);
  if (o.controls) out.push(['controls', true]);
  if (o.plots) out.push(['plots', true]);
  return out;
}

/** `<decflow-curve>` from the Curves lab's URL parameters (preset / pts, n, tau, pf, spf, play). */
export function curveSnippet(p: URLSearchParams, o: SnippetOptions & { flows?: readonly string[] }): string {
  const a: [string, string | true][] = [];
  const pts = p.get('pts');
  if (pts) a.push(['points', pts]);
  else a.push(['preset', p.get('preset') ?? 'star']);
  if (p.has('n')) a.push(['n', p.get('n')!]);
  if (o.flows && o.flows.join(',') !== FLOWS.join(',')) a.push(['flows', o.flows.join(',')]);
  const tau = p.get('tau') ?? String(DEFAULT_SETTINGS.isoTau), pf = p.get('pf') ?? String(DEFAULT_SETTINGS.posFrac);
  if (p.has('tau') || p.has('pf')) a.push(['step', tau === pf ? tau : `${tau},${pf}`]);
  if (p.has('spf')) a.push(['steps-per-frame', p.get('spf')!]);
  a.push(...flags(o, p.get('play') === '1'));
  return `${script(o.moduleUrl)}\n${element('decflow-curve', a, o.moduleUrl)}`;
}

/** `<decflow-surface>` from the Surfaces lab's URL parameters (mesh, ops, t, race, color, norm, wire, play). */
export function surfaceSnippet(p: URLSearchParams, o: SnippetOptions): string {
  const a: [string, string | true][] = [['example', p.get('mesh') ?? 'noisy-sphere']];
  if (p.has('ops')) a.push(['operators', p.get('ops')!]);
  if (p.has('t')) a.push(['step', p.get('t')!]);
  if (p.has('race')) a.push(['race', p.get('race')!]);
  if (p.has('color')) a.push(['colormap', p.get('color')!]);
  if (p.has('norm')) a.push(['normalize', p.get('norm')!]);
  if (p.get('wire') === '1') a.push(['wireframe', true]);
  a.push(...flags(o, p.get('play') === '1'));
  return `${script(o.moduleUrl)}\n${element('decflow-surface', a, o.moduleUrl)}`;
}

/** `<decflow-dec>` from the DEC lab's URL parameters (cx, view, f, dual; inverse of attrs' decConfig). */
export function decSnippet(p: URLSearchParams, o: SnippetOptions): string {
  const a: [string, string | true][] = [];
  const pairs = [['cx', 'complex'], ['view', 'view'], ['f', 'formula'], ['dual', 'dual']] as const;
  for (const [key, attr] of pairs) if (p.has(key)) a.push([attr, p.get(key)!]);
  if (o.controls) a.push(['controls', true]);
  return `${script(o.moduleUrl)}\n${element('decflow-dec', a, o.moduleUrl)}`;
}
