import { describe, expect, it } from 'vitest';
import { formatHash, parseHash } from '../../web/app/router';

describe('hash routes', () => {
  it('parses each lab and falls back to curves for anything else', () => {
    expect(parseHash('#/curves').lab).toBe('curves');
    expect(parseHash('#/surfaces').lab).toBe('surfaces');
    expect(parseHash('#surfaces/').lab).toBe('surfaces');
    expect(parseHash('').lab).toBe('curves');
    expect(parseHash('#/nowhere').lab).toBe('curves');
  });
  it('keeps lab parameters and round-trips them', () => {
    const r = parseHash('#/surfaces?mesh=torus&step=0.5');
    expect(r.lab).toBe('surfaces');
    expect(r.params.get('mesh')).toBe('torus');
    expect(r.params.get('step')).toBe('0.5');
    expect(parseHash(formatHash(r)).params.toString()).toBe(r.params.toString());
    expect(formatHash({ lab: 'curves', params: new URLSearchParams() })).toBe('#/curves');
  });
  it('keeps panel lists readable (commas and colons unescaped) and still round-trips them', () => {
    const p = new URLSearchParams({ ops: 'cotan,conformal:no-handles', mesh: 'bumpy-torus' });
    const h = formatHash({ lab: 'surfaces', params: p });
    expect(h).toBe('#/surfaces?ops=cotan,conformal:no-handles&mesh=bumpy-torus');
    expect(parseHash(h).params.get('ops')).toBe('cotan,conformal:no-handles');
  });
});
