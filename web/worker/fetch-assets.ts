// The browser's asset source: preset files and meshes fetched from the app's public folder
// (public/ of the repository, served at the site root by Vite).
import type { AssetSource } from '../engine/preset-library.js';

export class FetchAssets implements AssetSource {
  constructor(private readonly base: string) {}

  async readText(path: string): Promise<string> {
    const url = new URL(path.replace(/^\/+/, ''), this.base);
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
