// `npm run build:lib`: the library in dist-lib/ — decflow.js + chunks + workers + the wasm files
// (vite.lib.config.ts), the .d.ts types (tsc, tsconfig.lib.json) and a package.json. Prints sizes.
import { readdirSync, readFileSync, rmSync, statSync, writeFileSync } from 'node:fs';
import { join, relative } from 'node:path';
import { gzipSync } from 'node:zlib';
import { ROOT, log, must } from './lib.mjs';

export const LIB_DIR = join(ROOT, 'dist-lib');
const bin = (name) => join(ROOT, 'node_modules', '.bin', name);

function files(dir) {
  return readdirSync(dir).flatMap((n) => (statSync(join(dir, n)).isDirectory() ? files(join(dir, n)) : [join(dir, n)]));
}

/** Raw and gzip sizes of the JS and wasm files (the types are left out). */
export function libSizes(dir = LIB_DIR) {
  return files(dir)
    .filter((f) => /\.(js|wasm)$/.test(f))
    .map((f) => {
      const data = readFileSync(f);
      return { file: relative(dir, f), raw: data.length, gzip: gzipSync(data, { level: 9 }).length };
    });
}

export async function buildLib() {
  await must(bin('vite'), ['build', '-c', 'vite.lib.config.ts', '--logLevel', 'warn']);
  // The labs import their CSS globally for the app; the elements inline it into shadow roots instead.
  for (const f of files(LIB_DIR)) if (f.endsWith('.css')) rmSync(f);
  await must(bin('tsc'), ['-p', 'tsconfig.lib.json']);
  writeFileSync(join(LIB_DIR, 'decflow.d.ts'), "export * from './types/lib/index.js';\n");
  const pkg = JSON.parse(readFileSync(join(ROOT, 'package.json'), 'utf8'));
  const libPkg = { name: 'decflow-embed', version: pkg.version, license: pkg.license, type: 'module', module: './decflow.js', types: './decflow.d.ts', exports: { '.': { types: './decflow.d.ts', default: './decflow.js' } }, sideEffects: true };
  writeFileSync(join(LIB_DIR, 'package.json'), `${JSON.stringify(libPkg, null, 2)}\n`);
  log('library written to dist-lib/');
}

if (process.argv[1] && process.argv[1].endsWith('build-lib.mjs')) {
  try {
    await buildLib();
    for (const s of libSizes()) log(`${s.file.padEnd(44)} ${(s.raw / 1024).toFixed(1).padStart(8)} KiB  gzip ${(s.gzip / 1024).toFixed(1).padStart(8)} KiB`);
  } catch (e) {
    log(e.message);
    process.exit(1);
  }
}
