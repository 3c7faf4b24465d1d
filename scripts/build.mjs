// `npm run build`: a static site in dist/ with relative asset URLs (works under any sub-path), with
// the embeddable library (dist-lib/, `npm run build:lib`) copied into dist/lib/.
import { cpSync } from 'node:fs';
import { join } from 'node:path';
import { bootstrap } from './bootstrap.mjs';
import { buildLib, LIB_DIR } from './build-lib.mjs';
import { buildWasm } from './build-wasm.mjs';
import { ROOT, log, must } from './lib.mjs';

export async function buildSite(opts = {}) {
  await buildWasm({ optimize: opts.optimize ?? !process.argv.includes('--fast') });
  await must(join(ROOT, 'node_modules', '.bin', 'vite'), ['build', '--logLevel', 'warn']);
  await buildLib();
  cpSync(LIB_DIR, join(ROOT, 'dist', 'lib'), { recursive: true });
  log('static site written to dist/ (library in dist/lib/)');
}

if (process.argv[1] && process.argv[1].endsWith('build.mjs')) {
  bootstrap()
    .then(() => buildSite())
    .catch((e) => {
      log(e.message);
      process.exit(1);
    });
}
