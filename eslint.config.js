// Lint: typescript-eslint's recommended rules over the TypeScript sources and tests, and the
// layers of docs/architecture.md (eslint-rules/layers.mjs): an import that climbs a layer fails.
import js from '@eslint/js';
import tseslint from 'typescript-eslint';
import { layersPlugin } from './eslint-rules/layers.mjs';

export default tseslint.config(
  { ignores: ['node_modules/', 'build/', 'dist/', 'test-artifacts/', 'public/', 'web/dist/'] },
  js.configs.recommended,
  ...tseslint.configs.recommended,
  {
    rules: {
      '@typescript-eslint/no-unused-vars': ['error', { argsIgnorePattern: '^_' }],
    },
  },
  {
    files: ['web/**/*.ts'],
    plugins: { hedgehog: layersPlugin },
    rules: { 'hedgehog/layers': 'error' },
  },
  {
    files: ['**/*.js', '**/*.mjs'],
    languageOptions: { globals: { process: 'readonly', console: 'readonly', URL: 'readonly' } },
  },
);
