// Exports of the current curves: JSON (`{"points": [[x, y], …]}` per panel, the CLI's input format)
// and SVG (the panels side by side). Builders are pure; `download` hands a Blob URL to the browser.
import { bounds, toPairs } from './geometry';
import { FLOW_TITLES, type FlowName } from './settings';

export interface PanelCurve {
  flow: FlowName;
  step: number;
  initial: Float64Array;
  points: Float64Array;
}

export function curvesJson(panels: PanelCurve[], meta: Record<string, unknown>): string {
  const out: Record<string, unknown> = { ...meta };
  if (panels.length > 0) out.initial = { points: toPairs(panels[0].initial) };
  out.panels = Object.fromEntries(panels.map((p) => [p.flow, { step: p.step, points: toPairs(p.points) }]));
  return JSON.stringify(out, null, 1);
}

/** Closed curves as closed paths; the unconstrained isometric flow's chain is open. */
export function isOpen(flow: FlowName): boolean {
  return flow === 'isometric';
}

function pathData(xy: Float64Array, map: (x: number, y: number) => [number, number], closed: boolean): string {
  const parts: string[] = [];
  for (let i = 0; i < xy.length; i += 2) {
    const [x, y] = map(xy[i], xy[i + 1]);
    parts.push(`${i === 0 ? 'M' : 'L'}${x.toFixed(2)} ${y.toFixed(2)}`);
  }
  return parts.join('') + (closed ? 'Z' : '');
}

export function curvesSvg(panels: PanelCurve[], size = 320): string {
  const pad = 16, title = 22;
  const w = size * panels.length, h = size + title;
  const body = panels.map((p, i) => {
    const b = bounds(p.points, bounds(p.initial));
    const span = Math.max(b.maxX - b.minX, b.maxY - b.minY) || 1;
    const s = (size - 2 * pad) / span;
    const cx = (b.minX + b.maxX) / 2, cy = (b.minY + b.maxY) / 2;
    const ox = i * size + size / 2, oy = title + size / 2;
    const map = (x: number, y: number): [number, number] => [ox + (x - cx) * s, oy - (y - cy) * s];
    return [
      `<g data-flow="${p.flow}">`,
      `<text x="${ox}" y="16" text-anchor="middle" font-family="sans-serif" font-size="13">${FLOW_TITLES[p.flow]} — step ${p.step}</text>`,
      `<path d="${pathData(p.initial, map, true)}" fill="none" stroke="#999" stroke-opacity="0.5" stroke-width="1"/>`,
      `<path d="${pathData(p.points, map, !isOpen(p.flow))}" fill="none" stroke="#c0392b" stroke-width="1.5" stroke-linejoin="round"/>`,
      '</g>',
    ].join('\n');
  });
  return `<?xml version="1.0" encoding="UTF-8"?>\n<svg xmlns="http://www.w3.org/2000/svg" width="${w}" height="${h}" viewBox="0 0 ${w} ${h}">\n<rect width="100%" height="100%" fill="white"/>\n${body.join('\n')}\n</svg>\n`;
}

/** Offer `text` as a file download through a Blob URL (nothing leaves the browser). */
export function download(text: string, filename: string, type: string): void {
  const url = URL.createObjectURL(new Blob([text], { type }));
  const a = document.createElement('a');
  a.href = url;
  a.download = filename;
  a.hidden = true;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 10_000);
}
