// Saving a file from the page: the one download path of the editor (design files, exports,
// scenes, plots). The browser writes it to the user's downloads; nothing leaves the machine.

/** A file name's stem from a user's name for something: safe characters, at most 80. */
export function fileStem(name: string, fallback: string): string {
  const stem = name.replace(/[^\w.-]+/g, '-').replace(/^-+|-+$/g, '');
  return stem.slice(0, 80) || fallback;
}

/** Offers `data` (text, bytes or a Blob) as a download named `name`. */
export function download(name: string, data: string | Uint8Array | Blob, type = ''): void {
  const blob =
    data instanceof Blob
      ? data
      : new Blob([typeof data === 'string' ? data : (data.slice().buffer as ArrayBuffer)], {
          type,
        });
  const url = URL.createObjectURL(blob);
  const a = document.createElement('a');
  a.href = url;
  a.download = name;
  document.body.append(a);
  a.click();
  a.remove();
  // The click starts the download synchronously; the URL is kept a while for slow browsers.
  setTimeout(() => URL.revokeObjectURL(url), 10_000);
}
