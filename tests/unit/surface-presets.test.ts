// Issue 15 (the seed's Figures 2 and 3 as one-click experiments): per-panel variants (two conformal
// panels with different constraint sets), the kernels' named presets expanded by the Surfaces lab's
// URL codec, and the race's budget rule. Older links must read as before.
import { describe, expect, it } from 'vitest';
import { CONFORMAL_CONSTRAINTS, SURFACE_EXAMPLE_NAMES, SURFACE_PRESET } from '../../web/generated/choices';
import { exampleDefaults } from '../../web/labs/surfaces/examples';
import { FLOWS } from '../../web/labs/surfaces/flows';
import { panelHelp, panelTitle } from '../../web/labs/surfaces/help';
import { PRESETS, expandPreset } from '../../web/labs/surfaces/presets';
import { COLOR_NAMES, MAX_PANELS } from '../../web/labs/surfaces/settings';
import { formatPanel, parsePanel, readParams, writeParams } from '../../web/labs/surfaces/url';
import { RACE_OVERRUN, race, startAnother } from '../../web/workers/race-loop';
import { raceReport } from '../../web/workers/race-stepper';

const read = (q: string) => readParams(new URLSearchParams(q), exampleDefaults);
const write = (s: ReturnType<typeof read>['settings']) => writeParams(s, exampleDefaults);

describe('per-panel variants', () => {
  it('a conformal panel names its constraint set (name or alias); the lab-wide cons is the default', () => {
    expect(parsePanel('conformal:conformal-no-handles')).toEqual({ flow: 'conformal', laplacian: 'cotan', constraints: 'conformal-no-handles' });
    expect(parsePanel('conformal:no-projection')?.constraints).toBe('conformal-no-projection');
    expect(parsePanel('conformal')).toEqual({ flow: 'conformal', laplacian: 'cotan' });
    expect(parsePanel('conformal:nonsense')).toBeUndefined();
    expect(parsePanel('mcf:no-handles')).toBeUndefined();
    expect(parsePanel('conformal:constrained:x')).toBeUndefined();
    for (const c of CONFORMAL_CONSTRAINTS.choices) expect(formatPanel(parsePanel(`conformal:${c.name}`)!)).toBe(`conformal:${c.name}`);
  });
  it('two conformal panels differ: each gets its own options; one without a variant takes cons', () => {
    const u = read('mesh=bumpy-torus&ops=conformal:constrained,conformal:no-handles,conformal&cons=conformal-no-projection');
    expect(u.problems).toEqual([]);
    const cons = u.settings.panels.map((p) => FLOWS[p.flow].options(u.settings.params, p)).map((o) => (o.flow === 'conformal' ? o.constraints : undefined));
    expect(cons).toEqual(['conformal-constrained', 'conformal-no-handles', 'conformal-no-projection']);
    expect(write(u.settings).get('ops')).toBe('conformal:conformal-constrained,conformal:conformal-no-handles,conformal');
  });
  it('old links are unchanged: ops=conformal with cons= (and cons=0) read and write as before', () => {
    const u = read('mesh=torus&ops=cotan,conformal&tau=0.3&cons=conformal-no-handles');
    expect(u.settings.panels).toEqual([{ flow: 'mcf', laplacian: 'cotan' }, { flow: 'conformal', laplacian: 'cotan' }]);
    const p = write(u.settings);
    expect(p.get('ops')).toBe('cotan,conformal');
    expect(p.get('cons')).toBe('conformal-no-handles');
    expect(p.has('race')).toBe(false);
    expect(read('ops=conformal&cons=0').settings.params.cons).toBe('conformal-no-projection');
    expect(read('ops=umbrella,scale-umbrella,cotan&t=1').settings.panels.map(formatPanel)).toEqual(['umbrella', 'scale-umbrella', 'cotan']);
  });
  it('round-trips variants, cons and the race budget', () => {
    for (const q of ['mesh=bumpy-torus&ops=cotan,conformal:no-handles,conformal&tau=0.25&cons=conformal-no-projection&race=7&color=checker', 'mesh=noisy-sphere&ops=mcf:umbrella,conformal:no-projection&t=0.5']) {
      const u = read(q);
      expect(u.problems, q).toEqual([]);
      expect(read(write(u.settings).toString()).settings, q).toEqual(u.settings);
    }
  });
  it('panel titles and help say the variant', () => {
    const v = { cons: 'conformal-constrained' };
    expect(panelTitle({ flow: 'conformal', laplacian: 'cotan', constraints: 'conformal-no-handles' }, v)).toMatch(/conformal.*no handle constraints/);
    expect(panelTitle({ flow: 'conformal', laplacian: 'cotan' }, v)).toMatch(/constrained$/);
    expect(panelTitle({ flow: 'mcf', laplacian: 'umbrella' }, v)).toMatch(/umbrella/);
    const h = panelHelp({ flow: 'conformal', laplacian: 'cotan', constraints: 'conformal-no-handles' }, v);
    expect(h.seed).toMatch(/Figure 2/);
    expect(h.doc).toBe('conformal.md#conformal-constraint-sets');
  });
});

describe('presets (the kernels\' surface_preset list)', () => {
  it('each preset names an example, valid panels, a colour of the lab and steps of flows it shows', () => {
    expect(PRESETS.map((p) => p.name)).toEqual(SURFACE_PRESET.choices.map((c) => c.name));
    for (const p of PRESETS) {
      expect(SURFACE_EXAMPLE_NAMES as readonly string[], p.name).toContain(p.mesh);
      expect((COLOR_NAMES as readonly string[]).includes(p.color), p.name).toBe(true);
      const e = expandPreset(p.name)!;
      expect(e.panels.length).toBeGreaterThan(0);
      expect(e.panels.length).toBeLessThanOrEqual(MAX_PANELS);
      // every panel is a valid ops entry, and reads back as itself
      for (const panel of e.panels) expect(parsePanel(formatPanel(panel)), p.name).toEqual(panel);
    }
  });
  it('figure-2 opens the constrained / no-handles comparison on a surface with a handle, checkerboard', () => {
    const u = read('preset=figure-2');
    expect(u.problems).toEqual([]);
    expect(u.settings.mesh).toBe('bumpy-torus');
    expect(u.settings.colorMap).toBe('checker');
    expect(u.settings.panels.map((p) => p.constraints)).toEqual(['conformal-constrained', 'conformal-no-handles']);
    expect(u.settings.race).toBeUndefined();
  });
  it('figure-3 is the race with its budget', () => {
    const u = read('preset=figure-3');
    expect(u.settings.race).toBe(SURFACE_PRESET.choices.find((c) => c.name === 'figure-3')!.race_seconds);
    expect(u.settings.panels.length).toBe(3);
    expect(u.settings.panels[0]).toEqual({ flow: 'mcf', laplacian: 'cotan' });
  });
  it("the link's own values override the preset's; the written link spells the expansion out", () => {
    const u = read('preset=figure-3&race=3&color=none&tau=0.3');
    expect(u.settings.race).toBe(3);
    expect(u.settings.colorMap).toBe('none');
    expect(u.settings.params.tau).toBe(0.3);
    const p = write(u.settings);
    expect(p.has('preset')).toBe(false);
    expect(p.get('race')).toBe('3');
    expect(p.get('mesh')).toBe('bumpy-torus');
    // a copy of the written link reproduces the settings without the preset
    expect(read(p.toString()).settings).toEqual(u.settings);
    expect(read(write(read('preset=figure-2').settings).toString()).settings).toEqual(read('preset=figure-2').settings);
    expect(read('preset=figure-2&ops=cotan').settings.panels).toEqual([{ flow: 'mcf', laplacian: 'cotan' }]);
    expect(read('preset=figure-3&race=0').settings.race).toBeUndefined();
  });
  it('an unknown preset or a bad race value is said, and the rest of the link still applies', () => {
    const u = read('preset=figure-9&mesh=torus&race=abc');
    expect(u.settings.mesh).toBe('torus');
    expect(u.problems[0]).toMatch(/unknown preset 'figure-9' \(use figure-2/);
    expect(u.problems[1]).toMatch(/race=abc/);
    expect(read('race=1000').problems[0]).toMatch(/race=1000 is out of range/);
  });
});

describe('the race budget rule (web/workers/race-loop.ts)', () => {
  it('stops at the budget and never starts a step predicted to overrun it by more than 10 %', async () => {
    for (const stepTime of [0.3, 0.7, 2.2, 4]) {
      let t = 0;
      const end = await race(10, { step: () => (t += stepTime * 1000), now: () => t, done: () => {} });
      expect(end.steps).toBeGreaterThanOrEqual(1);
      expect(end.seconds).toBeCloseTo(end.steps * stepTime, 9);
      expect(end.seconds, `${stepTime}`).toBeLessThanOrEqual(10 * (1 + RACE_OVERRUN) + 1e-9);
      // one more step would have broken the rule
      expect(startAnother(10, end.seconds, stepTime, end.steps)).toBe(false);
    }
  });
  it('always takes a first step (a step longer than the budget still shows), and a failure ends it with the reason', async () => {
    let t = 0;
    expect((await race(1, { step: () => (t += 5000), now: () => t, done: () => {} })).steps).toBe(1);
    let n = 0;
    const end = await race(10, {
      step: () => {
        if (++n === 3) throw new Error('the step was refused');
        t += 100;
      },
      now: () => t,
      done: () => {},
    });
    expect(end).toMatchObject({ steps: 2, stopped: 'the step was refused' });
  });
});

describe("a RaceFlow step report as the panel's numbers", () => {
  it("keeps the race's own numbers over the inner flow's report", () => {
    const r = raceReport(JSON.stringify({ flow: 'cotan', step: 4, step_used: 0.02, willmore: 12.5, volume: 1, area: 2, qc_mean: 1.1, report: { willmore: 99, solver: 'direct', qc_max: 1.4 } }));
    expect(r).toMatchObject({ step: 4, step_used: 0.02, willmore: 12.5, qc_mean: 1.1, solver: 'direct', qc_max: 1.4 });
  });
});
