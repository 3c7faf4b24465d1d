// The Surfaces lab as a Lab module (web/app/lab.ts): what the registry lists. It runs on the
// Surfaces module (web/wasm/surface-kernels.ts); the lab's code (./lab, the renderer, the workers)
// loads when the lab is created.
import type { SurfacesLabModule } from '../../app/lab';
import { surfaceSnippet } from '../../embed/snippet';

export const surfacesLab: SurfacesLabModule = {
  id: 'surfaces',
  kernels: 'surfaces',
  title: 'Surfaces',
  embed: { id: 'surface-embed', snippet: (params, moduleUrl) => surfaceSnippet(params, { moduleUrl, controls: true, plots: true }) },
  async create(root, ctx) {
    const { createSurfacesLab } = await import('./lab');
    return createSurfacesLab(root, ctx.kernels, { params: ctx.params, onState: ctx.onState, reportGpu: ctx.reportGpu, toolbar: ctx.toolbar });
  },
};
