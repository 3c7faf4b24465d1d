// Builds the wasm modules: the kernels facade (loads in Workers and Node without the renderer), the
// Curves lab's module (the curve flows alone, docs/building.md#build-curves), the Surfaces lab's
// (the kernels without the DEC lab, docs/building.md#build-surfaces) and the wgpu renderer,
// twice: WebGPU only and WebGL2 only (docs/building.md#build-renderer). Route
// (docs/building.md#build-route): cargo → wasm-bindgen --target web → (optionally) wasm-opt from the
// npm binaryen package. `optimize` (npm run build) also switches to the size-oriented cargo profiles;
// the dev loop keeps `--release`, which rebuilds faster.
import { existsSync, mkdirSync } from 'node:fs';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';
import { writeChoices } from './gen-choices.mjs';
import { ROOT, RUST, cargoTargetDir, log, must } from './lib.mjs';

// `profile`, `opt` and `shipArgs` apply when optimising: the kernels stay at -O3 (their speed is the
// product, and -Oz costs it: docs/building.md#build-renderer) and leave out the bench cases, the
// renderer goes for bytes.
export const WASM_CRATES = [
  // `with`: the Curves lab's module (docs/building.md#build-curves) and the Surfaces lab's
  // (docs/building.md#build-surfaces), built in the same cargo run so that their dependencies are
  // the kernels' own (same profile and features): one more link each, not a second build of faer
  // and the kernels.
  { crate: 'decflow-wasm', out: 'web/pkg/kernels', profile: 'wasm-kernels', opt: '-O3', shipArgs: ['--no-default-features'],
    with: [{ crate: 'decflow-wasm-curves', name: 'decflow_curves', out: 'web/pkg/curves' },
      { crate: 'decflow-wasm-surfaces', name: 'decflow_surfaces', out: 'web/pkg/surfaces' }] },
  { crate: 'decflow-render', name: 'decflow_render_webgpu', out: 'web/pkg/render-webgpu', features: 'webgpu', profile: 'wasm-size', opt: '-Oz' },
  { crate: 'decflow-render', name: 'decflow_render_webgl2', out: 'web/pkg/render-webgl2', features: 'webgl', profile: 'wasm-size', opt: '-Oz' },
];
const WASM_FEATURES = ['--enable-simd', '--enable-bulk-memory', '--enable-nontrapping-float-to-int', '--enable-sign-ext',
  '--enable-mutable-globals', '--enable-reference-types', '--enable-multivalue'];

/** wasm-bindgen (and, when optimising, wasm-opt) for module `c` of the cargo run of `profile`. */
async function bindgen(c, profile, optimize) {
  const lib = c.crate.replace(/-/g, '_');
  const name = c.name ?? lib;
  const wasm = join(cargoTargetDir(), 'wasm32-unknown-unknown', profile, `${lib}.wasm`);
  const out = join(ROOT, c.out);
  mkdirSync(out, { recursive: true });
  await must('wasm-bindgen', ['--target', 'web', '--out-dir', out, '--out-name', name, wasm]);
  if (!optimize) return;
  const bin = join(ROOT, 'node_modules', '.bin', 'wasm-opt');
  if (!existsSync(bin)) throw new Error('wasm-opt missing: run npm install (package binaryen)');
  const file = join(out, `${name}_bg.wasm`);
  log(`wasm-opt ${c.opt} ${c.out}`);
  await must(bin, [c.opt, ...WASM_FEATURES, file, '-o', file]);
}

/** @param {{optimize?: boolean, only?: string}} opts */
export async function buildWasm(opts = {}) {
  const crates = WASM_CRATES.filter((c) => !opts.only || c.crate === opts.only);
  for (const c of crates) {
    // One cargo run per module (and its `with`): the renderer's two builds differ in features and share an output file.
    const profile = opts.optimize ? c.profile : 'release';
    const args = ['build', '--target', 'wasm32-unknown-unknown', '--profile', profile, '-p', c.crate];
    for (const w of c.with ?? []) args.push('-p', w.crate);
    if (c.features) args.push('--no-default-features', '--features', c.features);
    if (opts.optimize && c.shipArgs) args.push(...c.shipArgs);
    log(`cargo ${args.join(' ')}`);
    await must('cargo', args, { cwd: RUST });
    for (const m of [c, ...(c.with ?? []).map((w) => ({ ...c, ...w }))]) await bindgen(m, profile, opts.optimize);
  }
  // the kernels' named choices as a TS module (web/generated/choices.ts)
  if (crates.some((c) => c.crate === 'decflow-wasm')) await writeChoices();
}

if (process.argv[1] && import.meta.url === pathToFileURL(process.argv[1]).href) {
  buildWasm({ optimize: process.argv.includes('--optimize') }).catch((e) => {
    log(e.message);
    process.exit(1);
  });
}
