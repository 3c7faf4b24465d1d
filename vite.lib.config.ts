// `npm run build:lib`: decflow as an ES module library in dist-lib/ — decflow.js (the elements and
// the kernels API), chunks loaded on demand (the Surfaces lab, the renderer glue), the workers and
// the wasm files. Every file is located relative to the module (`new URL(…, import.meta.url)`),
// so the folder works from any host path or when copied elsewhere. Types: scripts/build-lib.mjs.
import { resolve } from 'node:path';
import { defineConfig, type Plugin } from 'vite';

/** Library mode inlines every asset as a data: URL; the wasm files stay files next to the module. */
function wasmAsFiles(): Plugin {
  return {
    name: 'decflow-wasm-as-files',
    enforce: 'pre',
    async resolveId(source, importer, options) {
      if (!/\.wasm\?url$/.test(source)) return null;
      return this.resolve(`${source}&no-inline`, importer, { ...options, skipSelf: true });
    },
    // wasm-bindgen's glue defaults to `new URL('x_bg.wasm', import.meta.url)`, which would inline the
    // wasm a second time; decflow always passes the URL, so that default is dropped.
    transform(code, id) {
      if (!/[\\/]pkg[\\/].*\.js$/.test(id)) return null;
      return code.replace(/new URL\('[\w-]+_bg\.wasm', import\.meta\.url\)/g, "(() => { throw new Error('decflow: no wasm URL given'); })()");
    },
  };
}

export default defineConfig({
  root: resolve(import.meta.dirname, 'web'),
  publicDir: false,
  base: './',
  plugins: [wasmAsFiles()],
  worker: { format: 'es', plugins: () => [wasmAsFiles()] },
  build: {
    outDir: resolve(import.meta.dirname, 'dist-lib'),
    emptyOutDir: true,
    target: 'es2022',
    copyPublicDir: false,
    lib: {
      entry: resolve(import.meta.dirname, 'web/lib/index.ts'),
      formats: ['es'],
      fileName: () => 'decflow.js',
      cssFileName: 'decflow',
    },
    rolldownOptions: {
      // Fully minified: the library is loaded as it is by course pages, not bundled again (Vite keeps
      // the whitespace of an ES library by default, for a later bundler's tree-shaking).
      output: { chunkFileNames: 'chunks/[name]-[hash].js', assetFileNames: 'assets/[name]-[hash][extname]', minify: true },
    },
  },
});
