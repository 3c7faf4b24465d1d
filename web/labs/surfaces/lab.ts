// Surfaces lab: pick a generated example or open / drop an OBJ file, run up to three flows side by
// side (each panel a flow and, for MCF, a Laplacian; Desbrun et al. 1999, Crane et al. 2013), each
// in its own Worker, read the mesh's topology and problems in the info panel. Wiring only: the
// state in ./state, the controls in ./controls, the panels in ./flow-panel, the runner in ./runner,
// the views in ./views, the URL codec in ./url.
import type { GpuReport, HelpEntry, LabInstance, Shortcut } from '../../app/lab';
import { guard, type Mesh, type SurfaceKernels } from '../../wasm/surface-kernels';
import type { MeshInfo } from '../../wasm/mesh-info';
import { Controls } from './controls';
import { EXAMPLES, exampleDefaults, exampleTitle, exampleVertices, loadExample } from './examples';
import { FlowPanel } from './flow-panel';
import { FLOWS, FLOW_NAMES, type ParamValue } from './flows';
import { renderInfoPanel, renderInfoPending } from './info-panel';
import { readObjOffThread, type ReadObj } from './obj-reader';
import { LARGE_BYTES, LARGE_VERTICES, painted, Progress } from './progress';
import { Runner } from './runner';
import { meshTexture, type ChartUv } from './texture';
import type { SeamSplit } from '../../widgets/seams';
import { readFileWithProgress } from '../../widgets/file-drop';
import { DEFAULT_MESH, DEFAULT_PANELS, fileMesh, isFileMesh, type PanelSpec, type SurfaceSettings } from './settings';
import { createSurfaceStore, type LoadedMesh, type MeshInput, type SurfaceStore } from './state';
import { readParams, writeParams } from './url';
import { Views } from './views';

export interface SurfacesLab extends LabInstance {
  /** What the 3D views got (resolves once the first panel has its view). */
  gpu: Promise<GpuReport>;
}

/** Options of the app's lab and of the `<decflow-surface>` element. */
export interface SurfacesLabOptions {
  /** The starting state in the URL vocabulary (./url, plus play=1). */
  params?: URLSearchParams;
  /** Show the toolbars and the info panel (default true). */
  controls?: boolean;
  /** Show the plots (default true). */
  plots?: boolean;
  /** Start from this OBJ file instead of an example. */
  obj?: { name: string; bytes: Uint8Array };
  /** Extra buttons for the flow toolbar (the app's Embed button). */
  toolbar?: HTMLElement[];
  /** Called after every state change with the state in the URL vocabulary. */
  onState?: (params: URLSearchParams, playing: boolean) => void;
  /** Called once the views know their backend (or that there is none). */
  reportGpu?: (r: GpuReport) => void;
}

const errorText = (e: unknown) => (e instanceof Error ? e.message : String(e));

/** The lab's state, DOM, panels and views; `createSurfacesLab` wraps it as a LabInstance. */
class SurfacesLabView {
  readonly store: SurfaceStore;
  panels: FlowPanel[] = [];
  readonly views: Views;
  readonly runner: Runner;
  private readonly controls: Controls;
  private readonly panelsHost = document.createElement('div');
  private readonly aside = document.createElement('details');
  private readonly progress = new Progress();
  /** Counts the meshes asked for (files, examples): a file whose parse ends after a later choice
   *  is dropped, so the last choice wins. */
  private asked = 0;
  readonly gpu: Promise<GpuReport>;

  constructor(private readonly root: HTMLElement, private readonly kernels: SurfaceKernels, private readonly opts: SurfacesLabOptions) {
    root.classList.add('surfaces-lab');
    root.classList.toggle('no-controls', opts.controls === false);
    root.classList.toggle('no-plots', opts.plots === false);
    const first = readParams(opts.params ?? new URLSearchParams(), exampleDefaults);
    this.store = createSurfaceStore(first.settings);
    this.views = new Views(() => this.panels);
    this.runner = new Runner(this.store, () => this.panels, () => this.views.follow());
    this.controls = this.makeControls();
    if (opts.toolbar) this.controls.addButtons(opts.toolbar);
    this.layout();
    this.store.subscribe((s, prev) => {
      this.controls.sync(s);
      if (s.settings.params !== prev.settings.params) this.panels.forEach((p) => p.syncSelects());
      if (s.settings !== prev.settings || s.playing !== prev.playing) opts.onState?.(this.params(), s.playing);
    });
    this.controls.sync(this.store.get());
    this.gpu = this.begin(first);
  }

  /** The current settings. */
  settings(): SurfaceSettings {
    return this.store.get().settings;
  }

  /** Merge `patch` into the settings. */
  private setSettings(patch: Partial<SurfaceSettings>): void {
    this.store.set({ settings: { ...this.settings(), ...patch } });
  }

  /** Show `text` in the page message (an error in red); '' clears it. */
  private note(text: string, error = false): void {
    this.store.set({ message: text ? { text, error } : undefined });
  }

  /** The current state in the URL vocabulary (play=1 while playing). */
  params(): URLSearchParams {
    const p = writeParams(this.settings(), exampleDefaults);
    if (this.store.get().playing) p.set('play', '1');
    return p;
  }

  /** Play / pause. */
  togglePlay(): void {
    this.store.set({ playing: !this.store.get().playing });
  }

  /** Pause and advance every panel by one step. */
  stepAll(): void {
    this.store.set({ playing: false });
    void this.runner.stepAll();
  }

  /** Pause and reset every panel to the input mesh. */
  resetAll(): void {
    this.store.set({ playing: false });
    this.panels.forEach((p) => void p.reset(this.settings().params, this.settings().colorMap));
  }

  /** The toolbars, their intents wired to the lab. */
  private makeControls(): Controls {
    return new Controls(this.root, {
      example: (id) => this.showExample(id),
      file: (f) => this.openFile(f),
      fileError: (m) => this.note(m, true),
      dismiss: () => this.note(''),
      play: () => this.togglePlay(),
      step: () => this.stepAll(),
      reset: () => this.resetAll(),
      cancel: () => (this.store.set({ playing: false }), this.panels.forEach((p) => void p.cancel(this.settings().params))),
      fit: () => this.views.fit(),
      panels: (n) => void this.setPanels(Array.from({ length: n }, (_, i) => this.settings().panels[i] ?? DEFAULT_PANELS[i])),
      param: (key, v) => this.setParam(key, v),
      color: (colorMap) => (this.setSettings({ colorMap }), this.panels.forEach((p) => p.redrawField(colorMap))),
      race: (seconds) => this.setRace(seconds),
      wireframe: (on) => {
        this.setSettings({ wireframe: on });
        this.panels.forEach((p) => (p.viewport?.viewer.setWireframe(on), p.viewport?.redraw()));
      },
    });
  }

  /** The panels, the side column (page message, info panel) and the progress bar. */
  private layout(): void {
    this.panelsHost.className = 'panels';
    // the info panel folds away (a summary line stays); folded at first on a narrow screen
    const aside = this.aside;
    aside.open = !window.matchMedia('(max-width: 700px)').matches;
    aside.className = 'info-panel';
    aside.id = 'mesh-info';
    const body = document.createElement('div');
    body.className = 'lab-body';
    // the page message heads the side column: it wraps there and never moves the views
    const side = document.createElement('div');
    side.className = 'lab-side';
    side.append(this.controls.message, aside);
    body.append(this.panelsHost, side, this.progress.el);
    this.root.append(body);
  }

  /** Large work shows the progress bar (after a paint); small work runs at once, as it always did. */
  private loading(large: boolean, text: string, work: () => Promise<void>): Promise<void> {
    return large ? this.progress.during(text, work) : work();
  }

  /** Show the mesh in panel `p`'s view (framing it when `fit`). */
  private draw(p: FlowPanel, fit: boolean): void {
    const s = this.store.get();
    if (s.mesh) this.views.show(p, s.mesh, s.highlight, s.settings.wireframe, fit, s.settings.colorMap);
  }

  /** A panel's flow or Laplacian changed: it starts again from the input mesh. */
  private panelChanged(p: FlowPanel): void {
    this.setSettings({ panels: this.panels.map((q) => q.spec) });
    const m = this.store.get().mesh;
    p.flow.current = undefined;
    this.draw(p, false);
    if (m) void p.load(m, this.settings().params);
  }

  /** Drop or add panels until there is one per spec; new ones get a view and the mesh. */
  private async setPanels(specs: PanelSpec[]): Promise<void> {
    while (this.panels.length > specs.length) this.panels.pop()!.dispose();
    while (this.panels.length < specs.length) await this.addPanel(specs[this.panels.length]);
    this.setSettings({ panels: this.panels.map((q) => q.spec) });
  }

  /** One more panel running `spec`: its view, the mesh drawn and loaded. */
  private async addPanel(spec: PanelSpec): Promise<void> {
    const p = new FlowPanel(this.panelsHost, this.panels.length, spec, () => this.panelChanged(p));
    p.context = () => ({ params: this.settings().params, genus: this.store.get().mesh?.info?.genus ?? null });
    p.raceBudget = () => this.settings().race;
    p.syncSelects();
    if (p.index === 0) p.viewHost.id = 'surface-viewport';
    p.exportButton.addEventListener('click', () => this.exportObj(p));
    this.panels.push(p);
    await this.views.attach(p);
    this.draw(p, true);
    const m = this.store.get().mesh;
    if (m) await p.load(m, this.settings().params);
  }

  /** A flow parameter changed: the step applies to the next step; any other option restarts the
   *  flows that use it from their current state (the step count goes on). */
  private setParam(key: string, v: ParamValue): void {
    this.setSettings({ params: { ...this.settings().params, [key]: v } });
    const owner = FLOW_NAMES.find((f) => FLOWS[f].params.some((s) => s.key === key));
    if (!owner || FLOWS[owner].stepKey === key) return;
    this.store.set({ playing: false });
    const m = this.store.get().mesh;
    if (m) for (const p of this.panels) if (p.spec.flow === owner) void p.load(p.flow.current ?? m, this.settings().params, true);
    if (key === 'norm') this.views.fit();
  }

  /** Race mode on (with its budget) or off: the panels start again from the input, set up for it. */
  private setRace(seconds: number | undefined): void {
    const was = this.settings().race;
    this.store.set({ playing: false });
    this.setSettings({ race: seconds });
    const m = this.store.get().mesh;
    if (m && (was === undefined) !== (seconds === undefined)) for (const p of this.panels) void p.load(m, this.settings().params);
  }

  /** Download panel `p`'s current mesh as an OBJ file named after the mesh, flow and step. */
  private exportObj(p: FlowPanel): void {
    const cur = p.flow.current;
    if (!cur) return;
    const text = guard('export', () => {
      const m = this.kernels.Mesh.fromArrays(cur.positions, cur.faces);
      const t = m.toObj();
      m.free();
      return t;
    });
    const a = document.createElement('a');
    a.href = URL.createObjectURL(new Blob([text], { type: 'text/plain' }));
    const name = this.store.get().mesh?.title ?? 'mesh';
    a.download = `${name.replace(/\.obj$/i, '')}-${p.spec.flow === 'mcf' ? p.spec.laplacian : p.spec.flow}-step${p.flow.report?.step ?? 0}.obj`;
    a.click();
    setTimeout(() => URL.revokeObjectURL(a.href), 1000);
  }

  /** The kernels' Mesh `mesh` (freed here) as the lab's input: its arrays, its report, its
   *  texture (./texture: the OBJ's `vt` or an example's `chart`). */
  private fromKernels(title: string, mesh: Mesh, chart?: ChartUv): MeshInput {
    const info = JSON.parse(mesh.infoJson()) as MeshInfo;
    const [positions, faces] = [mesh.positions, mesh.faces];
    let texture: SeamSplit | undefined, textureError: string | undefined;
    try {
      texture = guard('texture coordinates', () => meshTexture(positions, faces, mesh, chart));
    } catch (e) {
      textureError = errorText(e);
    }
    mesh.free();
    return { title, positions, faces, texture, textureError, info };
  }

  /** Every panel starts again on `input`: drawn at once, its report in the info panel when it is
   *  there (an OBJ's comes after its mesh, ./obj-reader), then each flow set up. */
  private async setMesh(input: MeshInput, patch: Partial<SurfaceSettings>): Promise<void> {
    const { title, positions, faces, texture, textureError, info } = input;
    // the mesh stays usable without its texture: its patterns fall back to the solid checker
    if (textureError) this.note(`${title}: texture coordinates not used (${textureError}); the texture patterns are a solid checker`, true);
    const loaded: LoadedMesh = { title, positions, faces, texture, info: info instanceof Promise ? undefined : info };
    this.store.set({ playing: false, mesh: loaded, highlight: null, settings: { ...this.settings(), ...patch } });
    this.root.dataset.mesh = title;
    delete this.root.dataset.meshInfo;
    if (loaded.info) this.showInfo(loaded, loaded.info);
    else {
      renderInfoPending(this.aside, title);
      (info as Promise<MeshInfo>).then(
        (i) => this.store.get().mesh === loaded && this.showInfo(loaded, i),
        (e) => this.store.get().mesh === loaded && this.note(`${title}: the mesh report failed (${errorText(e)}); the flows run without it`, true),
      );
    }
    for (const p of this.panels) {
      p.clear();
      p.flow.current = undefined;
      this.draw(p, true);
    }
    performance.mark('decflow:mesh-drawn'); // every view has the mesh and asked for a frame
    // the first frame is painted before the flows are set up (each gets a copy of the mesh)
    await painted();
    if (this.store.get().mesh !== loaded) return; // another mesh came meanwhile
    await Promise.all(this.panels.map((p) => p.load(loaded, this.settings().params)));
  }

  /** The mesh report `info` of `loaded` in the info panel (its problems highlight in the views). */
  private showInfo(loaded: LoadedMesh, info: MeshInfo): void {
    loaded.info = info;
    this.root.dataset.meshInfo = 'ready';
    renderInfoPanel(this.aside, loaded.title, info, (pr) => {
      this.store.set({ highlight: pr });
      this.panels.forEach((p) => this.draw(p, false));
    });
  }

  /** Read `file` (opened or dropped) with its progress on the bar, then parse and load it (`readObj`). */
  private openFile(file: File): void {
    const mb = (file.size / 1e6).toFixed(1);
    const text = `Reading ${file.name} (${mb} MB)`;
    const turn = ++this.asked;
    void this.loading(file.size >= LARGE_BYTES, `${text}…`, async () => {
      let bytes: Uint8Array;
      try {
        bytes = await readFileWithProgress(file, (f) => this.progress.say(`${text}… ${Math.round(100 * f)} %`, f));
      } catch (e) {
        this.note(`${file.name}: ${errorText(e)}`, true);
        return;
      }
      await this.readObj(file.name, bytes, turn);
    });
  }

  /** Load an OBJ file's bytes (a copy: the caller keeps its own), with the progress bar when large. */
  private loadObj(name: string, bytes: Uint8Array): void {
    const mb = (bytes.length / 1e6).toFixed(1);
    const turn = ++this.asked;
    void this.loading(bytes.length >= LARGE_BYTES, `Reading ${name} (${mb} MB)…`, () => this.readObj(name, bytes.slice(), turn));
  }

  /** Parse `bytes` off the main thread (transferred) and start every panel on the mesh; a bad file
   *  keeps the previous mesh and says why (the kernels' message names the line). `turn`: the count
   *  of `asked` when the file was chosen; once something else has been chosen, the file is dropped. */
  private async readObj(name: string, bytes: Uint8Array, turn: number): Promise<void> {
    if (turn !== this.asked) return;
    this.progress.say(`Parsing ${name}…`);
    let read: ReadObj;
    try {
      read = await readObjOffThread(bytes);
      if (turn !== this.asked) return; // something else was chosen while this file was parsed
    } catch (e) {
      if (turn !== this.asked) return;
      // Bad input loses nothing: the previous mesh stays.
      this.note(`${name}: ${errorText(e)}`, true);
      return;
    }
    performance.mark('decflow:obj-parsed'); // user timing for bench/obj-drop.mjs
    this.note(`loaded ${name} (the file itself is not in a copied link: whoever opens it gets the file's name and opens the file)`);
    this.progress.say(`${name}: drawing it and setting up the flows…`);
    await this.setMesh({ title: name, ...read }, { mesh: fileMesh(name), res: undefined });
  }

  /** Load an example; picked in the menu (`defaults`), its defaults replace the parameters, from a
   *  link the link's values stay. */
  private showExample(id: string, res?: number, defaults = true): void {
    try {
      const ex = exampleDefaults(id);
      const r = res ?? ex.res;
      const patch = { mesh: id, res: r, params: defaults ? { ...this.settings().params, ...ex.params } : this.settings().params };
      this.asked++;
      this.note('');
      void this.loading(exampleVertices(id, r) >= LARGE_VERTICES, `Building the ${EXAMPLES[id]?.label ?? id} and setting up the flows…`, () => {
        const { mesh, chart } = loadExample(this.kernels, id, r);
        return this.setMesh(this.fromKernels(exampleTitle(id, mesh.vertexCount), mesh, chart), patch);
      }).catch((e) => this.note(errorText(e), true));
    } catch (e) {
      this.note(errorText(e), true);
    }
  }

  /** Start from `u` (a link, or the element's OBJ file): its panels, its mesh, its message. */
  async start(u: ReturnType<typeof readParams>, obj?: { name: string; bytes: Uint8Array }): Promise<void> {
    this.store.set({ playing: false, settings: u.settings });
    this.disposePanels();
    await this.setPanels(u.settings.panels);
    if (obj) this.loadObj(obj.name, obj.bytes);
    else if (isFileMesh(u.settings.mesh)) {
      const name = u.settings.mesh.slice('file:'.length);
      this.showExample(DEFAULT_MESH, undefined, false);
      u.problems.unshift(`this link was made with the file ${name}, which a link cannot carry: open it (Open OBJ… or drop it here) to continue`);
    } else this.showExample(u.settings.mesh, u.settings.res, false);
    if (u.problems.length) this.note(u.problems.join('; '), true);
  }

  /** The first start (from the options), play if asked, then the views' backend report. */
  private async begin(first: ReturnType<typeof readParams>): Promise<GpuReport> {
    await this.start(first, this.opts.obj);
    if (this.opts.params?.get('play') === '1') this.store.set({ playing: true });
    const r = this.views.report();
    this.opts.reportGpu?.(r);
    return r;
  }

  /** Dispose of every panel. */
  private disposePanels(): void {
    this.panels.forEach((p) => p.dispose());
    this.panels = [];
  }

  /** Stop, drop the panels, empty the root. */
  dispose(): void {
    this.store.set({ playing: false });
    this.disposePanels();
    this.root.replaceChildren();
  }
}

/** Build the Surfaces lab into `root` (see SurfacesLabOptions). */
export function createSurfacesLab(root: HTMLElement, kernels: SurfaceKernels, opts: SurfacesLabOptions = {}): SurfacesLab {
  const lab = new SurfacesLabView(root, kernels, opts);
  const shortcuts: Shortcut[] = [
    { key: ' ', label: 'play / pause', run: () => lab.togglePlay() },
    { key: 's', label: 'one step in every panel', run: () => lab.stepAll() },
    { key: 'r', label: 'reset every panel to the input mesh', run: () => lab.resetAll() },
    { key: 'f', label: 'fit the mesh in every view', run: () => lab.views.fit() },
  ];
  return {
    gpu: lab.gpu,
    shortcuts,
    params: () => lab.params(),
    help: (): HelpEntry[] => lab.panels.map((p) => p.help()),
    show: () => lab.panels.forEach((p) => p.viewport?.redraw()),
    apply: (p) => void lab.start(readParams(p, exampleDefaults)).then(() => p.get('play') === '1' && lab.store.set({ playing: true })),
    get playing() {
      return lab.store.get().playing;
    },
    setPlaying: (on) => lab.store.set({ playing: on }),
    dispose: () => lab.dispose(),
  };
}
