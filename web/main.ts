// App shell: tabs and hash routes for the two labs, the status line, one kernels instance.
import './styles.css';
import { parseHash, type LabName } from './app/router';
import { renderStatus, type StatusState } from './app/status';
import { createCurvesLab } from './labs/curves/lab';
import { createSurfacesLab } from './labs/surfaces/lab';
import { loadKernels } from './wasm/kernels';
import { curveSnippet, surfaceSnippet } from './embed/snippet';
import { embedButton, libraryUrl } from './widgets/embed-dialog';

declare const __APP_VERSION__: string;

const statusEl = document.getElementById('status')!;
const status: StatusState = { version: __APP_VERSION__ };

function showLab(lab: LabName) {
  for (const name of ['curves', 'surfaces'] as const) {
    document.getElementById(`lab-${name}`)!.hidden = name !== lab;
    document.getElementById(`tab-${name}`)!.setAttribute('aria-selected', String(name === lab));
  }
  document.body.dataset.lab = lab;
}

async function boot() {
  showLab(parseHash(location.hash).lab);
  renderStatus(statusEl, status);
  const kernels = await loadKernels();
  status.kernels = kernels.kernelsVersion();
  document.body.dataset.wasm = 'loaded';
  renderStatus(statusEl, status);

  const labs = {
    curves: createCurvesLab(document.getElementById('lab-curves')!, kernels, {
      toolbar: (state) => [embedButton('curve-embed', () => curveSnippet(state().params, { moduleUrl: libraryUrl(), controls: true, plots: true }))],
    }),
    surfaces: createSurfacesLab(document.getElementById('lab-surfaces')!, kernels, {
      toolbar: (state) => [embedButton('surface-embed', () => surfaceSnippet(state().params, { moduleUrl: libraryUrl(), controls: true, plots: true }))],
    }),
  };
  const route = () => {
    const lab = parseHash(location.hash).lab;
    showLab(lab);
    labs[lab].show();
  };
  window.addEventListener('hashchange', route);
  route();

  const gpu = await labs.surfaces.gpu;
  status.gpu = gpu.error !== undefined ? { error: gpu.error } : { backend: gpu.backend!, reason: gpu.reason!, adapter: gpu.adapter };
  renderStatus(statusEl, status);
}

boot().catch((e) => {
  status.error = `failed to start: ${e instanceof Error ? e.message : String(e)}`;
  document.body.dataset.wasm = 'failed';
  renderStatus(statusEl, status);
});
