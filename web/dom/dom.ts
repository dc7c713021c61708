// The page's DOM helpers, in one module that imports nothing: an element with its properties
// and children, a button, a hidden file input, and saving a file from the page (the one
// download path of the editor: design files, exports, scenes, plots; the browser writes it to
// the user's downloads, nothing leaves the machine). Text is set with textContent only.

/** An element with its properties set and its children appended. */
export function element<K extends keyof HTMLElementTagNameMap>(
  tag: K,
  props: Partial<HTMLElementTagNameMap[K]> = {},
  ...children: (Node | string)[]
): HTMLElementTagNameMap[K] {
  const node = document.createElement(tag);
  Object.assign(node, props);
  node.append(...children);
  return node;
}

/** A button running `run` when clicked. */
export function button(
  id: string,
  label: string,
  title: string,
  run: (event: MouseEvent) => void,
): HTMLButtonElement {
  const b = document.createElement('button');
  b.id = id;
  b.textContent = label;
  b.title = title;
  b.addEventListener('click', run);
  return b;
}

/** A hidden file input calling `open` with the files picked (the input is cleared). */
export function fileInput(
  id: string,
  accept: string,
  open: (files: File[]) => void,
  multiple = false,
): HTMLInputElement {
  const input = document.createElement('input');
  input.type = 'file';
  input.accept = accept;
  input.id = id;
  input.hidden = true;
  input.multiple = multiple;
  input.addEventListener('change', () => {
    const files = Array.from(input.files ?? []);
    input.value = '';
    if (files.length > 0) open(files);
  });
  return input;
}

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
