// The app shell: one tab and one section per lab of the registry, hash routing, the hash written
// from each lab's state, keyboard shortcuts dispatched to the lab on screen, the status line.
// Everything lab-specific comes through the Lab contract (./lab.ts).
import { embedButton, libraryUrl } from '../widgets/embed-dialog';
import { HelpOverlay } from './help-overlay';
import type { AnyLabModule, GpuReport, KernelsLoaders, LabInstance } from './lab';
import { formatHash, parseHash, type LabName } from './router';
import { renderStatus, type StatusState } from './status';

/** Settings changes (sliders) reach the hash at most this often; play / pause at once, so a link
 *  copied right after Pause never says play=1. */
export const URL_DEBOUNCE_MS = 200;

export interface Shell {
  /** The running labs by id (once created). */
  readonly labs: ReadonlyMap<LabName, LabInstance>;
  /** Resolves once the lab on screen at start is created (the others are created when first
   *  shown, so a page that opens on the Curves tab never loads the Surfaces lab's code). */
  readonly ready: Promise<void>;
  /** The id of the lab on screen. */
  current(): LabName;
}

function tab(lab: AnyLabModule): HTMLAnchorElement {
  const a = document.createElement('a');
  a.setAttribute('role', 'tab');
  a.href = `#/${lab.id}`;
  a.id = `tab-${lab.id}`;
  a.dataset.lab = lab.id;
  a.textContent = lab.title;
  return a;
}

function section(lab: AnyLabModule): HTMLElement {
  const s = document.createElement('section');
  s.id = `lab-${lab.id}`;
  s.className = 'lab';
  s.setAttribute('role', 'tabpanel');
  s.setAttribute('aria-labelledby', `tab-${lab.id}`);
  s.hidden = true;
  return s;
}

/** A key press meant for a text field, a menu or a button is not a shortcut. */
function typing(e: KeyboardEvent): boolean {
  const t = e.target as HTMLElement | null;
  if (!t || e.ctrlKey || e.metaKey || e.altKey) return true;
  if (t.isContentEditable || t.closest('dialog[open]')) return true;
  if (t instanceof HTMLInputElement) return !['checkbox', 'radio', 'range', 'button'].includes(t.type);
  return t instanceof HTMLTextAreaElement || t instanceof HTMLSelectElement || (e.key === ' ' && t instanceof HTMLButtonElement);
}

/** The shell's state and its routing, hash writing and lazy lab creation, in short methods. */
class AppShell {
  private readonly ids: LabName[];
  private readonly roots = new Map<LabName, HTMLElement>();
  readonly running = new Map<LabName, LabInstance>();
  private readonly timers = new Map<LabName, ReturnType<typeof setTimeout>>();
  private readonly lastPlaying = new Map<LabName, boolean>();
  private readonly creating = new Map<LabName, Promise<void>>();
  /** The parameters a lab was created with, until its first route (they are not applied twice). */
  private readonly createdWith = new Map<LabName, string>();
  shown: LabName;

  constructor(
    private readonly labs: readonly AnyLabModule[],
    private readonly kernels: KernelsLoaders,
    private readonly status: StatusState,
    private readonly statusEl: HTMLElement,
  ) {
    this.ids = labs.map((l) => l.id);
    this.build();
    this.shown = parseHash(location.hash, this.ids).lab;
  }

  /** One tab in #lab-tabs and one section in #labs per lab. */
  private build(): void {
    const tabs = document.getElementById('lab-tabs')!;
    const main = document.getElementById('labs')!;
    for (const lab of this.labs) {
      tabs.append(tab(lab));
      const s = section(lab);
      this.roots.set(lab.id, s);
      main.append(s);
    }
  }

  /** Write lab `id`'s state into the hash, if it is still the lab on screen and in the hash. */
  private writeHash(id: LabName): void {
    this.timers.delete(id);
    const lab = this.running.get(id);
    if (!lab || this.shown !== id || parseHash(location.hash, this.ids).lab !== id) return;
    const hash = formatHash({ lab: id, params: lab.params() });
    if (location.hash !== hash) history.replaceState(history.state, '', hash);
  }

  /** Lab `id`'s onState: play / pause reach the hash at once, other changes debounced. */
  private onState(id: LabName): (params: URLSearchParams, playing: boolean) => void {
    return (_params, playing) => {
      clearTimeout(this.timers.get(id));
      if (this.lastPlaying.get(id) !== playing) {
        this.lastPlaying.set(id, playing);
        this.writeHash(id);
      } else this.timers.set(id, setTimeout(() => this.writeHash(id), URL_DEBOUNCE_MS));
    };
  }

  /** A lab's 3D backend report, shown in the status line. */
  private readonly reportGpu = (g: GpuReport): void => {
    this.status.gpu = g.error !== undefined ? { error: g.error } : { backend: g.backend!, reason: g.reason!, adapter: g.adapter };
    renderStatus(this.statusEl, this.status);
  };

  /** Show lab `id`'s section and tab, hide the others (telling their labs). */
  show(id: LabName): void {
    for (const [name, root] of this.roots) {
      root.hidden = name !== id;
      document.getElementById(`tab-${name}`)!.setAttribute('aria-selected', String(name === id));
      if (name !== id) this.running.get(name)?.hide?.();
    }
    document.body.dataset.lab = id;
  }

  /** Follow the hash: show its lab, creating it the first time or applying the link's parameters. */
  readonly route = (): void => {
    const r = parseHash(location.hash, this.ids);
    this.shown = r.lab;
    this.show(r.lab);
    const lab = this.running.get(r.lab);
    if (!lab) {
      this.create(r.lab).catch((e) => {
        this.status.error = `could not start the ${r.lab} lab: ${e instanceof Error ? e.message : String(e)}`;
        renderStatus(this.statusEl, this.status);
      });
      return;
    }
    // A bare `#/<id>` (a tab click) keeps the lab's state; a link with parameters applies them
    // (not the ones the lab was just created with).
    const fresh = this.createdWith.get(r.lab);
    this.createdWith.delete(r.lab);
    if ([...r.params.keys()].length > 0 && r.params.toString() !== fresh && r.params.toString() !== lab.params().toString()) lab.apply(r.params);
    lab.show();
    // a page opened without a hash keeps its plain URL until the state changes
    if (location.hash) this.writeHash(r.lab);
  };

  /** Create lab `id` (once), from the link's parameters when the hash routes to it; the lab is
   *  routed (shown, the hash written) when it is ready and still on screen. */
  create(id: LabName): Promise<void> {
    let p = this.creating.get(id);
    if (!p) {
      p = this.instantiate(id);
      // a lab that failed to start is tried again when it is next shown
      p.catch(() => this.creating.delete(id));
      this.creating.set(id, p);
    }
    return p;
  }

  /** Build lab `id` into its section with the kernels it names (the full module, the curves
   *  module for a `CurvesLabModule`, the Surfaces module for a `SurfacesLabModule`), then route to
   *  it if it is on screen. */
  private async instantiate(id: LabName): Promise<void> {
    const lab = this.labs.find((l) => l.id === id)!;
    const link = parseHash(location.hash, this.ids);
    const params = link.lab === id ? link.params : new URLSearchParams();
    const toolbar = lab.embed ? [embedButton(lab.embed.id, () => lab.embed!.snippet(this.running.get(lab.id)!.params(), libraryUrl()))] : [];
    const ctx = { params, onState: this.onState(id), reportGpu: this.reportGpu, toolbar };
    const root = this.roots.get(id)!;
    const instance = lab.kernels === 'curves'
      ? await lab.create(root, { ...ctx, kernels: await this.kernels.curves() })
      : lab.kernels === 'surfaces'
        ? await lab.create(root, { ...ctx, kernels: await this.kernels.surfaces() })
        : await lab.create(root, { ...ctx, kernels: await this.kernels.all() });
    this.running.set(id, instance);
    this.lastPlaying.set(id, instance.playing);
    this.createdWith.set(id, params.toString());
    if (id === this.shown) this.route();
  }
}

/** Dispatch a key press: `?` opens the help, a lab shortcut runs on the lab on screen. */
function onKey(e: KeyboardEvent, shell: AppShell, help: () => void): void {
  if (typing(e)) return;
  if (e.key === '?') {
    e.preventDefault();
    help();
    return;
  }
  const sc = shell.running.get(shell.shown)?.shortcuts.find((s) => s.key === e.key || s.key === e.key.toLowerCase());
  if (!sc) return;
  e.preventDefault();
  sc.run();
}

/** Build the tabs and sections of `labs` at once; a lab is created (its code loaded) when it is
 *  first shown, once the kernels it names are loaded (`kernels`: each module loaded once). */
export function startShell(labs: readonly AnyLabModule[], kernels: KernelsLoaders, status: StatusState, statusEl: HTMLElement): Shell {
  const shell = new AppShell(labs, kernels, status, statusEl);
  shell.show(shell.shown);
  const ready = shell.create(shell.shown);
  window.addEventListener('hashchange', shell.route);
  const help = helpOverlay(labs, shell.running, () => shell.shown);
  document.addEventListener('keydown', (e) => onKey(e, shell, help));
  return { labs: shell.running, ready, current: () => shell.shown };
}

/** The "?" overlay for the lab on screen, and the header's ? button that opens it; returns the
 *  function that opens it. */
function helpOverlay(labs: readonly AnyLabModule[], running: ReadonlyMap<LabName, LabInstance>, shown: () => LabName): () => void {
  const docs = document.querySelector<HTMLAnchorElement>('header a.docs-link');
  const overlay = new HelpOverlay(docs?.href ?? new URL('docs/index.html', location.href).href);
  const open = () => {
    const lab = running.get(shown());
    overlay.open({ title: labs.find((l) => l.id === shown())?.title ?? shown(), entries: lab?.help() ?? [], shortcuts: lab?.shortcuts ?? [] });
  };
  const button = document.createElement('button');
  button.type = 'button';
  button.id = 'help-button';
  button.className = 'help-button';
  button.textContent = '?';
  button.title = 'What each panel shows, and the keyboard shortcuts (?)';
  button.setAttribute('aria-label', 'help and keyboard shortcuts');
  button.addEventListener('click', open);
  if (docs) docs.before(button);
  else document.querySelector('header')?.append(button);
  return open;
}
