// The embedding helpers: element attributes → lab parameters, the Embed snippet, their round trip,
// and the docs' Markdown renderer.
import { describe, expect, it } from 'vitest';
import { curveConfig, flag, parsePoints, surfaceConfig } from '../../web/embed/attrs';
import { curveSnippet, surfaceSnippet } from '../../web/embed/snippet';
import { decodePoints } from '../../web/labs/curves/codec';
import { render } from '../../scripts/markdown.mjs';

const attrs = (o: Record<string, string>) => (n: string) => (n in o ? o[n] : null);
const EXAMPLES = ['noisy-sphere', 'torus'];

/** The attributes of the element in a snippet, as an AttrReader. */
function parseSnippet(snippet: string) {
  const tag = snippet.split('\n')[1];
  const o: Record<string, string> = {};
  for (const m of tag.matchAll(/\s([a-z-]+)(?:="([^"]*)")?/g)) o[m[1]] = (m[2] ?? '').replace(/&quot;/g, '"').replace(/&lt;/g, '<').replace(/&amp;/g, '&');
  return attrs(o);
}

describe('attribute parsing', () => {
  it('reads boolean attributes like HTML, with explicit off values', () => {
    expect(flag(null)).toBe(false);
    expect(flag('')).toBe(true);
    expect(flag('autoplay')).toBe(true);
    for (const v of ['false', 'off', 'NO', '0']) expect(flag(v)).toBe(false);
  });

  it('maps curve attributes to the Curves lab URL parameters', () => {
    const c = curveConfig(attrs({ preset: 'ellipse', n: '64', step: '0.3', 'steps-per-frame': '7', autoplay: '', flows: 'isometric-closed, positions', loop: '500', plots: '' }));
    expect(Object.fromEntries(c.params)).toEqual({ preset: 'ellipse', n: '64', tau: '0.3', pf: '0.3', spf: '7', play: '1' });
    expect(c.flows).toEqual(['isometric-closed', 'positions']);
    expect(c.loop).toBe(500);
    expect([c.controls, c.plots]).toEqual([false, true]);
    expect(c.problems).toEqual([]);
    expect(curveConfig(attrs({ step: '0.4,0.8' })).params.get('pf')).toBe('0.8');
    expect(curveConfig(attrs({ loop: '' })).loop).toBe('converged');
    expect(curveConfig(attrs({ loop: 'converged' })).loop).toBe('converged');
    expect(curveConfig(attrs({ loop: 'off' })).loop).toBeUndefined();
  });

  it('reports bad flows and loop values but keeps the good part', () => {
    const c = curveConfig(attrs({ flows: 'positions,bogus', loop: 'often' }));
    expect(c.flows).toEqual(['positions']);
    expect(c.problems.join(' ')).toMatch(/unknown flow bogus.*loop="often"/);
  });

  it('reads inline points in three forms', () => {
    const square = [1, 0, 0, 1, -1, 0, 0, -1];
    for (const text of ['1,0 0,1 -1,0 0,-1', '[[1,0],[0,1],[-1,0],[0,-1]]', JSON.stringify(square), '1,0; 0,1; -1,0; 0,-1']) {
      const p = parsePoints(text);
      expect(p.error, text).toBeUndefined();
      expect([...decodePoints(p.code!)]).toEqual(square);
    }
    const code = parsePoints('1,0 0,1 -1,0').code!;
    expect(parsePoints(code).code).toBe(code);
    expect(parsePoints('1,0 0,1').error).toMatch(/three points/);
    expect(parsePoints('1,0 0').error).toMatch(/pairs/);
    expect(parsePoints('1,0 0,x 2,2').error).toMatch(/finite/);
    expect(parsePoints('[oops').error).toMatch(/points:/);
    expect(curveConfig(attrs({ points: '1,0 0,1 -1,0', preset: 'star' })).params.has('preset')).toBe(false);
  });

  it('maps surface attributes, telling examples from OBJ files', () => {
    const s = surfaceConfig(attrs({ src: 'meshes/cow.obj', operators: 'umbrella cotan', step: '2', colormap: 'displacement', autoplay: '', wireframe: '' }), EXAMPLES);
    expect(s.src).toBe('meshes/cow.obj');
    expect(Object.fromEntries(s.params)).toEqual({ ops: 'umbrella,cotan', t: '2', color: 'displacement', wire: '1', play: '1' });
    expect(surfaceConfig(attrs({ src: 'torus' }), EXAMPLES)).toMatchObject({ src: undefined });
    expect(surfaceConfig(attrs({ src: 'torus' }), EXAMPLES).params.get('mesh')).toBe('torus');
    expect(surfaceConfig(attrs({ example: 'noisy-sphere', src: 'x.obj' }), EXAMPLES).src).toBeUndefined();
  });
  it('passes a preset and the race budget to the lab, the other attributes on top', () => {
    expect(Object.fromEntries(surfaceConfig(attrs({ preset: 'figure-2', autoplay: '' }), EXAMPLES).params)).toEqual({ preset: 'figure-2', play: '1' });
    expect(Object.fromEntries(surfaceConfig(attrs({ preset: ' figure-3 ', race: '5', colormap: 'none' }), EXAMPLES).params)).toEqual({ preset: 'figure-3', race: '5', color: 'none' });
  });
});

describe('the Embed snippet', () => {
  const moduleUrl = 'https://example.org/notes/lib/decflow.js';

  it('prints the script tag and a curve element for the lab state', () => {
    const p = new URLSearchParams('preset=figure-eight&n=256&tau=0.4&spf=3&play=1');
    expect(curveSnippet(p, { moduleUrl, plots: true })).toBe(
      `<script type="module" src="${moduleUrl}"></script>\n<decflow-curve preset="figure-eight" n="256" step="0.4,0.5" steps-per-frame="3" autoplay plots>\n` +
        `  A decflow figure loads here from ${moduleUrl}. If this line stays, that script could not be loaded (or JavaScript is off).\n</decflow-curve>`,
    );
    expect(curveSnippet(new URLSearchParams('preset=star&n=128&tau=0.3&pf=0.3'), { moduleUrl })).toContain('step="0.3"');
    expect(curveSnippet(new URLSearchParams('preset=star'), { moduleUrl, flows: ['positions'] })).toContain('flows="positions"');
    expect(curveSnippet(new URLSearchParams('preset=star'), { moduleUrl: 'a"b' })).toContain('src="a&quot;b"');
  });

  it('round-trips: the snippet\'s attributes give back the lab parameters', () => {
    for (const q of ['preset=ellipse&n=64&tau=0.4&pf=0.5&spf=3&play=1', 'pts=1AbCd&n=128', 'preset=star&n=32&tau=0.3&pf=0.3']) {
      const p = new URLSearchParams(q);
      const back = curveConfig(parseSnippet(curveSnippet(p, { moduleUrl })));
      expect(Object.fromEntries(back.params), q).toEqual(Object.fromEntries(p));
    }
    for (const q of ['mesh=noisy-torus&ops=cotan,umbrella&t=2&color=mean-curvature', 'mesh=torus&ops=cotan&t=1&norm=area&wire=1&play=1', 'mesh=bumpy-torus&ops=cotan,conformal:conformal-no-handles&t=1&race=3&color=checker']) {
      const p = new URLSearchParams(q);
      const back = surfaceConfig(parseSnippet(surfaceSnippet(p, { moduleUrl })), EXAMPLES);
      expect(Object.fromEntries(back.params), q).toEqual(Object.fromEntries(p));
    }
  });
});

describe('the docs renderer', () => {
  it('renders headings, lists, code, tables and links to the other pages', () => {
    const html = render('# Title\n\nSome `code` and **bold**, see [api](api.md#x).\n\n- one\n  continued\n- two\n\n```js\na < b\n```\n\n| a | b |\n|---|---|\n| `x \\| y` | 2 |\n');
    expect(html).toContain('<h1 id="title">Title</h1>');
    expect(html).toContain('<code>code</code> and <strong>bold</strong>, see <a href="api.html#x">api</a>.');
    expect(html).toContain('<ul><li>one continued</li><li>two</li></ul>');
    expect(html).toContain('<pre><code class="lang-js">a &lt; b</code></pre>');
    expect(html).toContain('<td><code>x | y</code></td><td>2</td>');
  });
});
