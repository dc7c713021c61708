// The browser's asset source: preset files and meshes fetched from the app's public folder
// (public/ of the repository, served at the site root by Vite). They do not change while the
// page is open, so each is fetched once: a read started early (prefetchPreset, while the core
// compiles) is the one a later read finds.
import type { AssetSource } from '../engine/preset-library.js';

export class FetchAssets implements AssetSource {
  private readonly reads = new Map<string, Promise<string>>();

  constructor(private readonly base: string) {}

  readText(path: string): Promise<string> {
    const url = new URL(path.replace(/^\/+/, ''), this.base);
    const known = this.reads.get(url.href);
    if (known) return known;
    const read = FetchAssets.fetchText(url, path);
    this.reads.set(url.href, read);
    read.catch(() => this.reads.delete(url.href)); // a failed read is tried again next time
    return read;
  }

  private static async fetchText(url: URL, path: string): Promise<string> {
    const response = await fetch(url);
    // A single-page server answers a missing file with its index.html: that is "not found" too.
    const html = (response.headers.get('content-type') ?? '').includes('text/html');
    if (!response.ok || (html && !path.endsWith('.html'))) {
      throw new Error(
        `cannot load ${url.pathname}: ${response.ok ? 'not found' : `HTTP ${response.status}`}`,
      );
    }
    return response.text();
  }
}
