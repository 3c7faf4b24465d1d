// decflow version [--json]: the package version and the version of the kernels inside the WASM.
import { parseArgs } from '../args.mjs';
import { loadKernels } from '../wasm.mjs';

export const HELP = 'usage: decflow version [--json]\n\nPrints the decflow version and the kernels version compiled into the WASM build.\n';

export async function run(argv, { pkg, out }) {
  const { flags } = parseArgs(argv, {});
  if (flags.help) {
    out(HELP);
    return 0;
  }
  const k = await loadKernels();
  const info = { version: pkg.version, kernels_version: k.kernelsVersion() };
  out(flags.json ? JSON.stringify(info) + '\n' : `decflow ${info.version} (kernels ${info.kernels_version})\n`);
  return 0;
}
