// The app: the shell (tabs, routes, status) over the labs of the registry, and the kernels wasm each
// lab names, loaded when a lab that needs it is first created: the Curves lab's small module
// (./wasm/curve-kernels), the Surfaces lab's (./wasm/surface-kernels) or the full kernels
// (./wasm/kernels), each once per page.
import './styles.css';
import type { KernelsLoaders } from './app/lab';
import { startShell } from './app/shell';
import { renderStatus, type StatusState } from './app/status';
import { LABS } from './labs/registry';

declare const __APP_VERSION__: string;

const statusEl = document.getElementById('status')!;
const status: StatusState = { version: __APP_VERSION__ };

async function boot() {
  renderStatus(statusEl, status);
  const loaded = <K extends { kernelsVersion(): string }>(k: K): K => {
    status.kernels = k.kernelsVersion();
    document.body.dataset.wasm = 'loaded';
    renderStatus(statusEl, status);
    return k;
  };
  const kernels: KernelsLoaders = {
    all: () => import('./wasm/kernels').then((m) => m.loadKernels()).then(loaded),
    curves: () => import('./wasm/curve-kernels').then((m) => m.loadCurveKernels()).then(loaded),
    surfaces: () => import('./wasm/surface-kernels').then((m) => m.loadSurfaceKernels()).then(loaded),
  };
  await startShell(LABS, kernels, status, statusEl).ready;
}

boot().catch((e) => {
  status.error = `failed to start: ${e instanceof Error ? e.message : String(e)}`;
  document.body.dataset.wasm = 'failed';
  renderStatus(statusEl, status);
});
