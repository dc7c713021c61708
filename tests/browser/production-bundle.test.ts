// The production build leaves the test hooks out: no window.__hedgehog, no killWorker or
// hangWorker, no worker `hang` call in its JavaScript, while the tests' build (dist/web-app,
// built by the global set-up in the test mode) has them, so that the search would find them.
import { readdir, readFile, rm } from 'node:fs/promises';
import { join } from 'node:path';
import { build } from 'vite';
import { afterAll, describe, expect, it } from 'vitest';
import { ARTIFACTS, ROOT } from './harness.js';

const TEST_ONLY = [/__hedgehog/, /\bkillWorker\b/, /\bhangWorker\b/, /\bhang\b/];
const PRODUCTION = join(ARTIFACTS, 'production-bundle');

async function scripts(dir: string): Promise<string> {
  const assets = join(dir, 'assets');
  const names = (await readdir(assets)).filter((n) => n.endsWith('.js'));
  expect(names.length).toBeGreaterThan(1); // the page and the core worker
  const texts = await Promise.all(names.map((n) => readFile(join(assets, n), 'utf8')));
  return texts.join('\n');
}

afterAll(async () => {
  await rm(PRODUCTION, { recursive: true, force: true });
});

describe('the production bundle', () => {
  it('has none of the test-only calls; the test build has them all', async () => {
    await build({
      configFile: join(ROOT, 'vite.config.ts'),
      mode: 'production',
      logLevel: 'warn',
      build: { outDir: PRODUCTION, emptyOutDir: true },
    });
    const production = await scripts(PRODUCTION);
    const tests = await scripts(join(ROOT, 'dist', 'web-app'));
    for (const pattern of TEST_ONLY) {
      expect(production, String(pattern)).not.toMatch(pattern);
      expect(tests, String(pattern)).toMatch(pattern);
    }
  });
});
