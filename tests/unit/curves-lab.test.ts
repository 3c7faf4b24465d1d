// The Curves lab's pure helpers (link encoding, geometry, history, exports) and its flow runner,
// driven by the real kernels wasm under Node.
import { beforeAll, describe, expect, it } from 'vitest';
import { loadKernels } from '../../cli/wasm.mjs';
import { decodePoints, encodePoints, quantize, QUANTUM } from '../../web/labs/curves/codec';
import { curvesJson, curvesSvg } from '../../web/labs/curves/export';
import { canvasToLab, minEdgeLength, thinness } from '../../web/labs/curves/geometry';
import { History } from '../../web/labs/curves/history';
import { FlowRunner } from '../../web/labs/curves/runner';
import { DEFAULT_SETTINGS } from '../../web/labs/curves/settings';
import { curvePoints, shapeFromStroke, SHAPE_POINTS } from '../../web/labs/curves/source';
import { readParams, writeParams } from '../../web/labs/curves/url';

let k: Awaited<ReturnType<typeof loadKernels>>;
beforeAll(async () => {
  k = await loadKernels();
});

function loop(n: number, cx = 0, cy = 0): Float64Array {
  const xy = new Float64Array(2 * n);
  for (let i = 0; i < n; i++) {
    const t = (2 * Math.PI * i) / n;
    const r = 1 + 0.2 * Math.sin(3 * t);
    xy[2 * i] = cx + r * Math.cos(t);
    xy[2 * i + 1] = cy + r * Math.sin(t);
  }
  return xy;
}

describe('curve link encoding', () => {
  it('round-trips quantised points exactly, and is URL-safe and compact', () => {
    const xy = quantize(loop(256, 0.3, -0.2));
    const code = encodePoints(xy);
    expect(code).toMatch(/^[A-Za-z0-9_-]+$/);
    expect(code.length).toBeLessThan(1200);
    expect(Array.from(decodePoints(code))).toEqual(Array.from(xy));
    expect(encodePoints(decodePoints(code))).toBe(code);
  });
  it('rounds to 1/QUANTUM and handles negative and large values', () => {
    const xy = [-3.14159, 2.71828, 1e3, -1e3, 0, 0];
    const back = decodePoints(encodePoints(xy));
    for (let i = 0; i < xy.length; i++) expect(Math.abs(back[i] - xy[i])).toBeLessThanOrEqual(0.5 / QUANTUM);
  });
  it('rejects malformed codes with readable errors', () => {
    expect(() => decodePoints('x123')).toThrow(/format/);
    expect(() => decodePoints('1ab$')).toThrow(/base64url/);
    expect(() => decodePoints(encodePoints(loop(8)).slice(0, 6))).toThrow(/truncated/);
  });
});

describe('curve URL parameters', () => {
  it('a preset and settings round-trip; defaults are left out', () => {
    const settings = { n: 256, posFrac: 0.3, isoTau: 0.5, stepsPerFrame: 12 };
    const p = writeParams({ kind: 'preset', name: 'figure-eight' }, settings);
    expect(p.toString()).toBe('preset=figure-eight&n=256&pf=0.3&tau=0.5&spf=12');
    const back = readParams(new URLSearchParams(p.toString()));
    expect(back.problems).toEqual([]);
    expect(back.source).toEqual({ kind: 'preset', name: 'figure-eight' });
    expect(back.settings).toEqual(settings);
    expect(writeParams({ kind: 'preset', name: 'star' }, DEFAULT_SETTINGS).toString()).toBe('preset=star&n=128');
  });
  it('a drawn curve round-trips through pts=', () => {
    const shape = quantize(loop(64));
    const p = writeParams({ kind: 'sketch', shape }, DEFAULT_SETTINGS);
    const back = readParams(new URLSearchParams(p.toString()));
    expect(back.source.kind).toBe('sketch');
    if (back.source.kind === 'sketch') expect(Array.from(back.source.shape)).toEqual(Array.from(shape));
  });
  it('bad values fall back to defaults with a problem listed; numbers are clamped', () => {
    const r = readParams(new URLSearchParams('preset=blob&n=abc&tau=7&pts=zz'));
    expect(r.source).toEqual({ kind: 'preset', name: 'star' });
    expect(r.settings.n).toBe(DEFAULT_SETTINGS.n);
    expect(r.settings.isoTau).toBe(0.99);
    expect(r.problems.join(' ')).toMatch(/n=abc/);
    expect(r.problems.join(' ')).toMatch(/drawn curve/);
  });
});

describe('geometry helpers', () => {
  it('minEdgeLength includes the closing edge', () => {
    expect(minEdgeLength([0, 0, 2, 0, 2, 2, 0, 0.5])).toBeCloseTo(0.5, 14);
  });
  it('thinness: 0 on a line, ~1 on a circle', () => {
    expect(thinness([0, 0, 1, 1, 2, 2, 3, 3])).toBeLessThan(1e-7);
    expect(thinness(loop(100))).toBeGreaterThan(0.8);
  });
  it('canvasToLab centres, flips y and spans ±1.6 on the short side', () => {
    expect(Array.from(canvasToLab([100, 50, 200, 0], 200, 100))).toEqual([0, 0, 3.2, 1.6]);
  });
});

describe('metric history', () => {
  it('stays under its cap by halving, keeping the first sample', () => {
    const h = new History(100);
    for (let s = 0; s <= 1000; s++) h.push(s, { energy: s, length: 1, closure_error: 0, turning_number: 1 });
    expect(h.length).toBeLessThan(100);
    expect(h.steps[0]).toBe(0);
    expect(h.stride).toBeGreaterThan(1);
    for (let i = 1; i < h.length; i++) expect(h.steps[i]).toBeGreaterThan(h.steps[i - 1]);
    expect(h.values.energy).toEqual(h.steps);
  });
});

describe('curve sources', () => {
  it('presets and drawn shapes give n finite points', () => {
    for (const name of ['star', 'ellipse', 'figure-eight', 'doubly-wound', 'noisy-circle'] as const) {
      const p = curvePoints(k, { kind: 'preset', name }, 64);
      expect(p.length).toBe(128);
      expect(p.every(Number.isFinite)).toBe(true);
    }
    const shape = shapeFromStroke(k, loop(40));
    expect(shape.length).toBe(2 * SHAPE_POINTS);
    expect(curvePoints(k, { kind: 'sketch', shape }, 300).length).toBe(600);
  });
  it('degenerate strokes give readable errors, never NaN points', () => {
    const line = new Float64Array(80);
    for (let i = 0; i < 40; i++) {
      line[2 * i] = i * 0.05;
      line[2 * i + 1] = 0.3 + i * 0.01 + (i % 2) * 1e-3; // a hand-drawn "straight" line
    }
    expect(() => shapeFromStroke(k, line)).toThrow(/straight line/);
    expect(() => shapeFromStroke(k, new Float64Array([0.1, 0.1, 0.1, 0.1]))).toThrow(/not a usable closed curve/);
    expect(() => shapeFromStroke(k, new Float64Array([0, 0, 1, 1]))).toThrow(/at least 3 distinct points/);
  });
});

describe('flow runner', () => {
  it('the positions flow at a fraction < 1 of its re-estimated stable step runs without blow-up on a noisy curve', () => {
    const pts = k.curvePreset('noisy-circle', 128);
    const r = new FlowRunner(k, 'positions', pts);
    expect(r.advance(400, 0.5)).toBe(400);
    expect(r.error).toBeUndefined();
    expect(r.report.energy).toBeLessThan(r.history.values.energy[0]);
    expect(r.tau).toBeGreaterThan(0);
    expect(r.tau).toBeLessThanOrEqual(r.tauMax * 0.5);
    r.free();
  });
  it('above the stable step the positions flow stops with a reason and keeps the last good curve', () => {
    const r = new FlowRunner(k, 'positions', k.curvePreset('star', 64));
    const taken = r.advance(200, 1.8);
    expect(taken).toBeLessThan(200);
    expect(r.error).toMatch(/Stopped at step \d+: .*last good curve/);
    expect(r.current().every(Number.isFinite)).toBe(true);
    expect(r.report.step).toBe(taken);
    expect(r.advance(5, 0.1)).toBe(0); // stays stopped
    r.free();
  });
  it('the isometric runners use τ as given and record their history', () => {
    const r = new FlowRunner(k, 'isometric-closed', k.curvePreset('ellipse', 64));
    r.advance(30, 0.25);
    expect(r.tau).toBe(0.25);
    expect(r.report.step).toBe(30);
    expect(r.history.steps.at(-1)).toBe(30);
    expect(r.report.closure_error / r.report.length).toBeLessThan(1e-9);
    r.free();
  });
});

describe('exports', () => {
  const panels = [
    { flow: 'positions' as const, step: 3, initial: loop(8), points: loop(8, 0.1) },
    { flow: 'isometric' as const, step: 3, initial: loop(8), points: loop(8, 0.2) },
  ];
  it('JSON has {"points": [[x, y], …]} per panel', () => {
    const j = JSON.parse(curvesJson(panels, { source: 'star' }));
    expect(j.source).toBe('star');
    expect(j.panels.positions.points).toHaveLength(8);
    expect(j.panels.isometric.points[0]).toEqual([panels[1].points[0], panels[1].points[1]]);
    expect(j.initial.points).toHaveLength(8);
  });
  it('SVG has one group per panel, the open chain not closed', () => {
    const svg = curvesSvg(panels);
    expect(svg).toMatch(/^<\?xml/);
    expect(svg.match(/<g data-flow=/g)).toHaveLength(2);
    expect(svg).not.toMatch(/NaN/);
    const iso = svg.slice(svg.indexOf('data-flow="isometric"'));
    expect(iso.match(/d="[^"]*"/g)![1]).not.toMatch(/Z"/);
  });
});
