// Loading what decflow needs at run time (the wasm modules, the Surfaces lab's script) with errors
// that name the URL that failed, so a page can say what is missing: a 404, a network error, a file
// that is not wasm (a server's HTML error page), a script chunk that is not there.

/** Something decflow needs did not load; the message names it and its URL. */
export class LoadError extends Error {
  /** @param what e.g. "the kernels wasm" @param url absolute ('' when unknown) @param reason why, in a few words */
  constructor(readonly what: string, readonly url: string, readonly reason: string) {
    super(`could not load ${what}${url ? ` from ${url}` : ''} (${reason})`);
    this.name = 'LoadError';
  }
}

const reasonOf = (e: unknown) => (e instanceof Error ? e.message : String(e));
const absolute = (url: string | URL) => new URL(url, self.location.href).href;

/** Fetch `abs` (an absolute URL) for `what`. @throws LoadError on a network error or an HTTP error status. */
async function fetchOk(abs: string, what: string): Promise<Response> {
  let res: Response;
  try {
    res = await fetch(abs);
  } catch (e) {
    throw new LoadError(what, abs, reasonOf(e));
  }
  if (!res.ok) throw new LoadError(what, abs, `HTTP ${res.status}${res.statusText ? ` ${res.statusText}` : ''}`);
  return res;
}

/**
 * Initialise a wasm-bindgen module (its default export `init`) from `url`, in a page or a worker.
 * @throws LoadError when the fetch fails, answers an HTTP error, or the body does not instantiate.
 */
export async function initWasm(init: (o: { module_or_path: Response }) => Promise<unknown>, url: string, what: string): Promise<void> {
  const abs = absolute(url);
  const res = await fetchOk(abs, what);
  try {
    await init({ module_or_path: res });
  } catch (e) {
    throw new LoadError(what, abs, reasonOf(e));
  }
}

/**
 * Fetch and compile a wasm module once, so that the page and every worker instantiate the same
 * `WebAssembly.Module` (a Module posts to a worker; it is compiled code, not bytes to compile).
 * @throws LoadError when the fetch fails, answers an HTTP error, or the body does not compile.
 */
export async function compileWasm(url: string, what: string): Promise<WebAssembly.Module> {
  const abs = absolute(url);
  const res = await fetchOk(abs, what);
  try {
    // streaming compilation needs the wasm MIME type; a server that sends another compiles from bytes
    if (res.headers.get('content-type')?.startsWith('application/wasm')) return await WebAssembly.compileStreaming(res);
    return await WebAssembly.compile(await res.arrayBuffer());
  } catch (e) {
    throw new LoadError(what, abs, reasonOf(e));
  }
}

/**
 * Initialise a wasm-bindgen module from a compiled `module` (from compileWasm, possibly in
 * another thread). @throws LoadError naming `what` when it does not instantiate.
 */
export async function initWasmModule(init: (o: { module_or_path: WebAssembly.Module }) => Promise<unknown>, module: WebAssembly.Module, what: string): Promise<void> {
  try {
    await init({ module_or_path: module });
  } catch (e) {
    throw new LoadError(what, '', reasonOf(e));
  }
}

/**
 * The error of a failed dynamic `import()`, as a LoadError naming the script's URL where the browser
 * gives it (Chromium and Firefox put it in the message).
 */
export function importError(what: string, e: unknown): LoadError {
  const reason = reasonOf(e);
  const url = reason.match(/\b(?:https?|file|blob):\/*[^\s'"]+/)?.[0];
  if (!url) return new LoadError(what, '', reason);
  return new LoadError(what, url, reason.replace(url, '').replace(/[\s:]+$/, '') || 'failed');
}

/** A wasm module that a page compiles once and shares with its workers (./kernels, ./surface-kernels). */
export interface SharedWasm<N> {
  /** The module, fetched and compiled once (a failure is not kept: the next call tries again). */
  module(): Promise<WebAssembly.Module>;
  /** The compiled module once `module` (or `load`) has resolved, for a worker's first message;
   *  undefined before (the worker then fetches and compiles its own). */
  compiled(): WebAssembly.Module | undefined;
  /** The module instantiated in this thread: its namespace `ns` (a failure is not kept). */
  load(): Promise<N>;
}

/**
 * The compile-once loader of a wasm-bindgen module (`init`, its `url`, its namespace `ns`), whose
 * errors name `what` and the URL (LoadError).
 */
export function sharedWasm<N>(init: (o: { module_or_path: WebAssembly.Module }) => Promise<unknown>, url: string, what: string, ns: N): SharedWasm<N> {
  let compiling: Promise<WebAssembly.Module> | undefined;
  let loading: Promise<N> | undefined;
  let compiled: WebAssembly.Module | undefined;
  const module = () =>
    (compiling ??= compileWasm(url, what).then(
      (m) => (compiled = m),
      (e) => {
        compiling = undefined;
        throw e;
      },
    ));
  const load = () =>
    (loading ??= module()
      .then((m) => initWasmModule(init, m, what))
      .then(
        () => ns,
        (e) => {
          loading = undefined;
          throw e;
        },
      ));
  return { module, compiled: () => compiled, load };
}
