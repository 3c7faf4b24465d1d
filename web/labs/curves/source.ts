// Turning a curve source (preset or drawn shape) into the n points the flows start from, through the
// kernels; every failure becomes an Error with a message fit for the page.
import type { CurveKernels } from '../../wasm/curve-kernels';
import { guardWith } from '../../wasm/guard';
import { quantize } from './codec';
import { thinness } from './geometry';
import type { CurveSource } from './settings';

/** Points of a drawn shape kept in the URL (the stroke is first resampled to this many). */
export const SHAPE_POINTS = 256;
/** Near-duplicate tolerance, relative to the total length. */
export const SKETCH_REL_TOL = 1e-3;
/** Below this thinness (see geometry.thinness) a shape counts as a straight line. */
export const MIN_THINNESS = 0.03;

type SourceKernels = Pick<CurveKernels, 'curvePreset' | 'curveFromSketch' | 'takeLastPanic'>;

function message(e: unknown): string {
  return e instanceof Error ? e.message : String(e);
}

/**
 * A raw stroke (lab coordinates) → the shape stored in the URL: resampled, quantised, checked.
 * Throws a readable Error for degenerate strokes.
 */
export function shapeFromStroke(k: SourceKernels, stroke: Float64Array): Float64Array {
  let shape: Float64Array;
  try {
    shape = quantize(guardWith(k, 'resampling the stroke', () => k.curveFromSketch(stroke, SHAPE_POINTS, SKETCH_REL_TOL)));
  } catch (e) {
    throw new Error(`This stroke is not a usable closed curve: ${message(e)}.`);
  }
  checkShape(shape);
  return shape;
}

function checkShape(shape: Float64Array): void {
  const t = thinness(shape);
  if (t < MIN_THINNESS) {
    throw new Error(
      `This stroke is (nearly) a straight line: it is only ${(100 * t).toFixed(1)} % as wide as it is long, so it encloses nothing. Draw a loop.`,
    );
  }
}

/** The n starting points of a source. Throws a readable Error. */
export function curvePoints(k: SourceKernels, source: CurveSource, n: number): Float64Array {
  try {
    if (source.kind === 'preset') return guardWith(k, 'preset', () => k.curvePreset(source.name, n));
    checkShape(source.shape);
    return guardWith(k, 'resampling', () => k.curveFromSketch(source.shape, n, SKETCH_REL_TOL));
  } catch (e) {
    const what = source.kind === 'preset' ? `the preset '${source.name}'` : 'the drawn curve';
    throw new Error(`Could not make ${what} with ${n} points: ${message(e)}`);
  }
}
