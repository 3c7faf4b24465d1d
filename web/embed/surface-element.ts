// <decflow-surface>: the Surfaces lab as a figure. Attributes (see docs/embedding.md): preset (a
// named experiment: figure-2, figure-3, …), src (an OBJ, same origin) | example, operators, step,
// race, autoplay, colormap, normalize, wireframe, controls, plots. The lab (and with it the renderer wasm) is imported on first use.
import { EXAMPLES } from '../labs/surfaces/examples';
import { loadSurfaceKernels } from '../wasm/surface-kernels';
import { importError } from '../wasm/load';
import { SURFACE_ATTRIBUTES, surfaceConfig } from './attrs';
import { DecflowElement } from './base-element';

/** Fetch an OBJ named relative to the page; only the page's own origin (or a file: page) is allowed. */
export async function fetchObj(src: string, base: string = document.baseURI): Promise<{ name: string; bytes: Uint8Array }> {
  const url = new URL(src, base);
  const page = new URL(base);
  if (url.origin !== page.origin && !(url.protocol === 'file:' && page.protocol === 'file:')) {
    throw new Error(`decflow-surface: src must be on this page's origin (${page.origin}), not ${url.origin}`);
  }
  const res = await fetch(url);
  if (!res.ok) throw new Error(`decflow-surface: could not load ${src} (HTTP ${res.status})`);
  return { name: url.pathname.split('/').pop() || src, bytes: new Uint8Array(await res.arrayBuffer()) };
}

export class DecflowSurface extends DecflowElement {
  static readonly observedAttributes = SURFACE_ATTRIBUTES;

  /** The current state in the Surfaces lab's URL vocabulary (mesh, ops, t, color, …, play). */
  state = new URLSearchParams();

  protected async build(): Promise<void> {
    const cfg = surfaceConfig((n) => this.getAttribute(n), Object.keys(EXAMPLES));
    const [kernels, { createSurfacesLab }, obj] = await Promise.all([
      loadSurfaceKernels(),
      import('../labs/surfaces/lab').catch((e) => {
        throw importError("the Surfaces lab's script", e);
      }),
      cfg.src ? fetchObj(cfg.src) : Promise.resolve(undefined),
    ]);
    this.lab?.dispose();
    this.container.replaceChildren();
    const root = document.createElement('div');
    root.className = 'surfaces-root';
    this.container.append(root);
    const lab = createSurfacesLab(root, kernels, {
      params: cfg.params,
      controls: cfg.controls,
      plots: cfg.plots,
      obj,
      onState: (params, playing) => {
        this.state = params;
        this.playState(playing);
        this.dispatchEvent(new CustomEvent('decflow-state', { detail: { params: params.toString(), playing } }));
      },
    });
    this.lab = lab;
    this.playButton.hidden = cfg.controls;
    this.playState(lab.playing);
    const gpu = await lab.gpu;
    this.dataset.backend = gpu.backend ?? 'none';
  }
}
