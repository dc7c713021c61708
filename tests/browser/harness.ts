// The browser tests' harness: builds the editor with Vite, serves the build on a free port
// of 127.0.0.1, and drives Debian's headless Chromium (software WebGL) with playwright-core.
import { existsSync } from 'node:fs';
import { mkdir } from 'node:fs/promises';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';
import type { Browser, ConsoleMessage, Page } from 'playwright-core';
import { build, preview } from 'vite';
import type { PreviewServer } from 'vite';

export const ROOT = fileURLToPath(new URL('../..', import.meta.url));
export const ARTIFACTS = join(ROOT, 'test-artifacts', 'browser');

export const CHROMIUM_FLAGS = [
  '--headless',
  '--no-sandbox',
  '--use-angle=swiftshader',
  '--enable-unsafe-swiftshader',
  '--ignore-gpu-blocklist',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--no-first-run',
];

export function chromiumPath(): string {
  const path = process.env.CHROMIUM_PATH ?? '/usr/bin/chromium';
  if (!existsSync(path)) {
    throw new Error(
      `Chromium not found at ${path}: apt-get install -y chromium (or set CHROMIUM_PATH)`,
    );
  }
  return path;
}

/**
 * Builds the app into dist/web-app in the test mode (with its test hooks: window.__hedgehog,
 * the worker's `hang`) and serves it; returns the server and its URL.
 */
export async function buildAndServe(): Promise<{ server: PreviewServer; url: string }> {
  const configFile = join(ROOT, 'vite.config.ts');
  // HEDGEHOG_BROWSER_OUT: a build folder of one's own (several people testing in one tree).
  const outDir = process.env.HEDGEHOG_BROWSER_OUT;
  const own = outDir ? { build: { outDir, emptyOutDir: true } } : {};
  await build({ configFile, mode: 'test', logLevel: 'warn', ...own });
  const server = await preview({
    configFile,
    ...own,
    preview: { host: '127.0.0.1', port: 0, strictPort: false },
  });
  const address = server.httpServer.address();
  if (!address || typeof address === 'string') throw new Error('vite preview: no port');
  return { server, url: `http://127.0.0.1:${address.port}/` };
}

export function launchChromium(): Promise<Browser> {
  return chromium.launch({ executablePath: chromiumPath(), args: CHROMIUM_FLAGS, headless: true });
}

/**
 * A page at 1280 × 720 that records console errors and uncaught exceptions; `beforeLoad` runs
 * on the page before it navigates (init scripts).
 */
export async function openEditor(
  browser: Browser,
  url: string,
  beforeLoad?: (page: Page) => Promise<void>,
): Promise<{ page: Page; errors: string[] }> {
  const page = await browser.newPage({ viewport: { width: 1280, height: 720 } });
  await beforeLoad?.(page);
  const errors: string[] = [];
  page.on('console', (m: ConsoleMessage) => {
    if (m.type() === 'error') errors.push(m.text());
  });
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.goto(url);
  await page.waitForFunction(() => window.__hedgehog?.ready === true, null, { timeout: 60_000 });
  await settle(page);
  return { page, errors };
}

/** Waits until the worker has answered everything asked of it, then two frames more. */
export async function settle(page: Page): Promise<void> {
  await page.waitForFunction(() => window.__hedgehog?.busy() === 0, null, { timeout: 60_000 });
  await page.evaluate(
    () => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))),
  );
}

export async function screenshot(page: Page, name: string): Promise<string> {
  await mkdir(ARTIFACTS, { recursive: true });
  const path = join(ARTIFACTS, `${name}.png`);
  await page.screenshot({ path });
  return path;
}
