// A Rust panic becomes a JS Error carrying the panic message, so no bare "unreachable executed"
// reaches the page. Both wasm modules (the full kernels, ./kernels; the Curves lab's, ./curve-kernels)
// record the message of their last panic; `k` is the module whose call trapped.

/** What a kernels module gives after a trap: the message of its last panic (cleared by reading). */
export interface PanicSource {
  takeLastPanic(): string | undefined;
}

/** Run a call into module `k`; a trap (Rust panic) becomes an Error naming `what` and carrying the panic message. */
export function guardWith<T>(k: PanicSource, what: string, f: () => T): T {
  try {
    return f();
  } catch (e) {
    if (e instanceof WebAssembly.RuntimeError) {
      const msg = k.takeLastPanic() ?? e.message;
      throw new Error(`${what} failed inside the kernels: ${msg}`);
    }
    throw e;
  }
}
