// Vitest global set-up of the browser tests: one production build of the editor, served by
// `vite preview` on 127.0.0.1 for the whole run, its URL provided to the tests.
import type { TestProject } from 'vitest/node';
import { buildAndServe } from './harness.js';

declare module 'vitest' {
  export interface ProvidedContext {
    editorUrl: string;
  }
}

export default async function setup(project: TestProject): Promise<() => Promise<void>> {
  const { server, url } = await buildAndServe();
  project.provide('editorUrl', url);
  return async () => {
    await server.close();
  };
}
