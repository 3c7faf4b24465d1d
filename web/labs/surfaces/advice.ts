// What a panel says when its flow stops: what happened (the kernels' message, without the advice
// the kernels append for the command line) and what to do, chosen from the error's code (typed
// across the boundary) and what the panel runs, so the advice is never wrong for the panel (no
// "a smaller step" where the mesh is the problem, no "use the umbrella operator" in the umbrella
// panel) and never said twice. Pure.
import { ERROR_CODE, entry, type ErrorCodeName, type LaplacianName } from '../../generated/choices';
import type { FlowFailure } from './flow-worker';
import type { ParamValues } from './flows';
import type { PanelSpec } from './settings';

export interface StopContext {
  panel: PanelSpec;
  params: ParamValues;
  /** The mesh's genus (null: undefined for this mesh). */
  genus: number | null;
  /** Steps done when it stopped. */
  step: number;
  /** The conformal flow halves a refused τ this many times before it gives up (kernels' MAX_HALVINGS). */
  halvings?: number;
}

export interface StopMessage {
  /** One line: why it stopped. */
  headline: string;
  /** What to do, or undefined when nothing would help (the flow's own limit). */
  advice?: string;
  /** `singularity`: the flow itself met one (a torus's tube pinching under MCF); `failed`: any
   *  other refusal. */
  kind: 'singularity' | 'failed';
}

/** The kernels' messages are "what happened; the last good mesh is kept; advice": the first part. */
export function facts(message: string): string {
  const first = message.split('; ')[0].trim();
  return first.replace(/[.;]$/, '');
}

/** The MCF quality refusals: the triangulation broke down under the flow. */
const QUALITY: readonly ErrorCodeName[] = ['slivers', 'crumpling', 'degenerate-surface', 'non-finite'];

function betterLaplacian(current: LaplacianName, fixed: boolean): string | undefined {
  const ideas: string[] = [];
  if (current !== 'umbrella') ideas.push('the umbrella Laplacian keeps triangles regular');
  if (!fixed) ideas.push('the fixed-Laplacian mode (fixed L) keeps the triangle shapes of the input');
  return ideas.length ? `${ideas.join('; ')}` : undefined;
}

function mcfAdvice(code: ErrorCodeName | undefined, ctx: StopContext, retry: boolean): string | undefined {
  const fixed = ctx.params.fixed === true;
  if (code === 'slivers') return betterLaplacian(ctx.panel.laplacian, fixed);
  if (retry) return `try a smaller step (t / h² = ${ctx.params.t} now)`;
  if (code === 'non-manifold' || code === 'flip-budget') return ctx.panel.laplacian !== 'cotan' ? 'the cotan Laplacian works on this mesh' : undefined;
  if (code === 'out-of-memory' || code === 'too-large') return ctx.params.solver !== 'cg' ? 'the CG solver needs far less memory' : 'a smaller mesh';
  return undefined;
}

/** Explicit MCF: its step is a fraction of the stable limit (docs/mcf.md#mcf-explicit). */
function explicitAdvice(code: ErrorCodeName | undefined, ctx: StopContext, retry: boolean): string | undefined {
  const frac = Number(ctx.params.frac);
  if (retry && frac > 1) return `the step is ${frac} times the stable limit: forward Euler blows up above 1 (try 0.9)`;
  if (retry) return `try a smaller fraction of the stable limit (${frac} now)`;
  return mcfAdvice(code, ctx, false);
}

function conformalAdvice(code: ErrorCodeName | undefined, ctx: StopContext, retry: boolean): string | undefined {
  switch (code) {
    case 'has-boundary':
    case 'several-components':
    case 'non-manifold':
    case 'inconsistent-orientation':
      return 'the conformal flow needs one closed, oriented surface: MCF runs on this mesh';
    case 'needs-constraints':
      return 'turn the constraints on (a surface with handles needs them)';
    default:
      if (retry) return `τ was already halved ${ctx.halvings ?? 4} times; a smaller τ to start with may get past it`;
      return undefined;
  }
}

/** The genuine singularity of MCF on a torus: its tube pinches in finite time, and the
 *  triangulation around the pinch is what the quality guard refuses. */
function isPinch(f: FlowFailure, ctx: StopContext): boolean {
  return ctx.panel.flow === 'mcf' && (ctx.genus ?? 0) >= 1 && ctx.step > 0 && f.code !== undefined && QUALITY.includes(f.code);
}

export function stopMessage(f: FlowFailure, ctx: StopContext): StopMessage {
  const what = facts(f.message);
  if (isPinch(f, ctx)) {
    return {
      kind: 'singularity',
      headline: `The tube pinched off at step ${ctx.step}: mean curvature flow of a torus meets this singularity in finite time, and the triangulation cannot follow it further`,
    };
  }
  const label = f.code ? entry(ERROR_CODE, f.code)?.label : undefined;
  const headline = `${label && !what.toLowerCase().includes(label) ? `${label}: ` : ''}${what}`;
  const advice =
    ctx.panel.flow === 'conformal' ? conformalAdvice(f.code, ctx, f.retrySmallerStep) : ctx.panel.flow === 'explicit-mcf' ? explicitAdvice(f.code, ctx, f.retrySmallerStep) : mcfAdvice(f.code, ctx, f.retrySmallerStep);
  return { kind: 'failed', headline, advice };
}

/** The panel's text: "stopped: … — kept the last good mesh; advice". */
export function stopText(m: StopMessage, kept: boolean): string {
  const head = m.kind === 'singularity' ? m.headline : `stopped: ${m.headline}`;
  return `${head}${kept ? ' — kept the last good mesh' : ''}${m.advice ? `. ${m.advice[0].toUpperCase()}${m.advice.slice(1)}.` : '.'}`;
}
