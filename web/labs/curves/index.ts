// The Curves lab as a Lab module (web/app/lab.ts): what the registry lists. The lab's code
// (./lab and what it imports) loads when the lab is created, on the curves-only wasm
// (docs/building.md#build-curves): the page on #/curves never fetches the full kernels.
import type { CurvesLabModule } from '../../app/lab';
import { curveSnippet } from '../../embed/snippet';

export const curvesLab: CurvesLabModule = {
  id: 'curves',
  kernels: 'curves',
  title: 'Curves',
  embed: { id: 'curve-embed', snippet: (params, moduleUrl) => curveSnippet(params, { moduleUrl, controls: true, plots: true }) },
  async create(root, ctx) {
    const { createCurvesLab } = await import('./lab');
    return createCurvesLab(root, ctx.kernels, { params: ctx.params, onState: ctx.onState, toolbar: ctx.toolbar });
  },
};
