// Vite: the browser editor, rooted at web/ (index.html), public/ served at the site root
// (presets, meshes), the core's build/wasm reachable in dev; production build in dist/web-app.
// `--mode test` (the browser tests, the benchmark, `vite` in dev) compiles the test hooks in
// (web/build-flags.d.ts); a production build leaves them out.
import { fileURLToPath } from 'node:url';
import { defineConfig } from 'vite';

const root = fileURLToPath(new URL('.', import.meta.url));

export default defineConfig(({ mode }) => ({
  root: `${root}web`,
  define: { __HEDGEHOG_TEST_HOOKS__: JSON.stringify(mode !== 'production') },
  publicDir: `${root}public`,
  base: '/',
  build: {
    outDir: `${root}dist/web-app`,
    emptyOutDir: true,
    target: 'es2022',
    chunkSizeWarningLimit: 1200,
  },
  worker: { format: 'es' },
  server: { fs: { allow: [root] }, host: '127.0.0.1' },
  preview: { host: '127.0.0.1' },
  optimizeDeps: { exclude: ['hedgehog-core'] },
}));
