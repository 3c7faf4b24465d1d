// The Lab contract: what every lab module gives the app shell (web/app/shell.ts) and the registry
// (web/labs/registry.ts). A lab is one folder under web/labs/ with an index.ts exporting a
// `LabModule`; adding a lab is that folder plus one line in the registry; the router, the header's
// tabs, the status line and main.ts read the registry and need no edit.
//
// Inside its folder every lab has the same shape: its state in one place (state.ts: one store
// that the rest reads and reacts to), its controls (controls.ts), its runner (what steps the flows),
// its URL codec (url.ts: state ↔ the `#/<id>?key=value` vocabulary, pure, with the problems found
// in a link) and the wiring (lab.ts). Labs never touch location.hash: they start from the
// parameters the shell gives them and report every state change through `onState`; the shell
// owns the hash.
import type { CurveKernels } from '../wasm/curve-kernels';
import type { Kernels } from '../wasm/kernels';
import type { SurfaceKernels } from '../wasm/surface-kernels';

/** One panel of a lab, explained in a sentence, with the part of the seed survey ([Seed] in
 *  docs/references.md) it shows and the docs section (`page.md#anchor`) with its mathematics. */
export interface HelpEntry {
  /** The panel, as its title reads on screen. */
  panel: string;
  /** One sentence: what the panel shows and what to look for. */
  text: string;
  /** The seed survey's section, equation or figure, e.g. "§2, eq. (3)". */
  seed: string;
  /** The docs page and anchor, e.g. "mcf.md#mcf-system". */
  doc: string;
}

/** A keyboard shortcut of a lab, dispatched by the shell while the lab is shown (not while the
 *  focus is in a text field). */
export interface Shortcut {
  /** `KeyboardEvent.key`, e.g. " ", "s", "r", "f". */
  key: string;
  /** What it does, for the help overlay ("play / pause"). */
  label: string;
  run(): void;
}

/** What the GPU gave the 3D views (the status line shows it). */
export interface GpuReport {
  backend?: string;
  reason?: string;
  adapter?: string;
  error?: string;
}

/** What the shell gives a lab when it creates it: `kernels` is the module the lab names
 *  (`LabModule`: the full kernels; `CurvesLabModule`: the curves-only module;
 *  `SurfacesLabModule`: the Surfaces module). */
export interface LabContext<K = Kernels> {
  kernels: K;
  /** The starting state in the lab's URL vocabulary (the link's parameters when the page opened
   *  on this lab, else empty: the lab's defaults). */
  params: URLSearchParams;
  /** Called after every state change with the state in the URL vocabulary (`play=1` while
   *  playing); the shell writes it into the hash while the lab is shown. */
  onState(params: URLSearchParams, playing: boolean): void;
  /** A lab with 3D views reports the backend they got (or why none). */
  reportGpu?(report: GpuReport): void;
  /** Extra buttons for the lab's toolbar (the shell's Embed button). */
  toolbar?: HTMLElement[];
}

/** A running lab. */
export interface LabInstance {
  /** Its tab was shown. */
  show(): void;
  /** Its tab was hidden (a lab may pause its drawing). */
  hide?(): void;
  readonly playing: boolean;
  setPlaying(on: boolean): void;
  /** The current state in the URL vocabulary (`play=1` while playing). */
  params(): URLSearchParams;
  /** Apply a link's parameters to the running lab (the user edited the hash). */
  apply(params: URLSearchParams): void;
  /** One entry per panel now on screen. */
  help(): readonly HelpEntry[];
  /** The lab's keyboard shortcuts (play / pause, step, reset, …). */
  readonly shortcuts: readonly Shortcut[];
  dispose(): void;
}

/** What every lab module has, whichever kernels it runs on. */
interface LabModuleBase {
  /** The route (`#/<id>`), the tab's and section's DOM ids (`tab-<id>`, `lab-<id>`). */
  id: string;
  /** The tab's label. */
  title: string;
  /** The Embed button: its DOM id and the HTML snippet for a state in the URL vocabulary. */
  embed?: { id: string; snippet(params: URLSearchParams, moduleUrl: string): string };
}

/** A lab module on the full kernels wasm (web/wasm/kernels.ts): what the registry lists. */
export interface LabModule extends LabModuleBase {
  kernels?: 'all';
  /** Build the lab into `root` (an empty section). May load the lab's code first. */
  create(root: HTMLElement, ctx: LabContext): Promise<LabInstance>;
}

/** A lab module that needs only the curve flows: the shell loads the small curves wasm for it
 *  (web/wasm/curve-kernels.ts, docs/building.md#build-curves), not the full kernels. */
export interface CurvesLabModule extends LabModuleBase {
  kernels: 'curves';
  /** Build the lab into `root` (an empty section). May load the lab's code first. */
  create(root: HTMLElement, ctx: LabContext<CurveKernels>): Promise<LabInstance>;
}

/** A lab module on the Surfaces lab's wasm (web/wasm/surface-kernels.ts,
 *  docs/building.md#build-surfaces): the kernels without the DEC lab. */
export interface SurfacesLabModule extends LabModuleBase {
  kernels: 'surfaces';
  /** Build the lab into `root` (an empty section). May load the lab's code first. */
  create(root: HTMLElement, ctx: LabContext<SurfaceKernels>): Promise<LabInstance>;
}

/** Any lab of the registry. */
export type AnyLabModule = LabModule | CurvesLabModule | SurfacesLabModule;

/** How the shell loads each kernels module (once per page; main.ts also reports it in the status line). */
export interface KernelsLoaders {
  all(): Promise<Kernels>;
  curves(): Promise<CurveKernels>;
  surfaces(): Promise<SurfaceKernels>;
}
