// The design files a scene names (formats.md: paths relative to the scene file) found among
// the files a user opened with it in the browser (dropped or picked together), which cannot
// read a folder. The rule (docs/scenes.md, "Files and links"): a path is resolved against the
// scene file's own relative path where the browser gives one (a folder picked or dropped)
// and matched against the other files' relative paths; else it is the one file opened with
// the scene whose name is the path's last part. A path that matches no file, or several of
// the same name, is refused with the path named; nothing is looked up anywhere else (not the
// shipped presets, not the server).
import type { DesignFiles } from './validate.js';

/** A file opened together with a scene file (a File in the browser). */
export interface OpenedFile {
  name: string;
  /** Its path below the folder the user opened ('' where the browser gives none). */
  webkitRelativePath?: string;
}

/** A path's parts: `\` read as `/`, `.` and empty parts dropped, `..` taking one back. */
export function pathParts(path: string): string[] {
  const out: string[] = [];
  for (const part of path.replace(/\\/g, '/').split('/')) {
    if (part === '' || part === '.') continue;
    if (part === '..' && out.length > 0 && out[out.length - 1] !== '..') out.pop();
    else out.push(part);
  }
  return out;
}

export type Resolution<F> = { file: F } | { error: string };

/**
 * The file `path` (a scene's `designs[i].design`) names among `files`, the files opened with
 * `scene`; `presets` are the shipped presets' names (for the hint of a path that names one).
 */
export function resolveDesignPath<F extends OpenedFile>(
  path: string,
  scene: OpenedFile,
  files: readonly F[],
  presets: readonly string[] = [],
): Resolution<F> {
  const parts = pathParts(path);
  const name = parts[parts.length - 1] ?? '';
  const sceneRelative = scene.webkitRelativePath ?? '';
  if (sceneRelative !== '') {
    const wanted = pathParts([...pathParts(sceneRelative).slice(0, -1), ...parts].join('/'));
    const key = wanted.join('/');
    const exact = files.find((f) => pathParts(f.webkitRelativePath ?? '').join('/') === key);
    if (exact) return { file: exact };
  }
  const named = files.filter((f) => f.name === name);
  if (named.length === 1) return { file: named[0] };
  if (named.length > 1) {
    const where = named.map((f) => f.webkitRelativePath || f.name).join(', ');
    return {
      error: `${named.length} files named ${name} were opened with the scene (${where}); open only the one it names`,
    };
  }
  // A shipped preset's file: presets/NAME.json (the server's folder of them).
  const stem = name.replace(/\.json$/i, '');
  const folder = parts[parts.length - 2] ?? '';
  const preset =
    /^presets(-fitted)?$/.test(folder) && presets.includes(stem)
      ? ` (${stem} is a shipped preset: its file is not a design file; add the preset with “+ Preset…” instead)`
      : '';
  return {
    error:
      `not among the files opened with the scene: drop (or pick) the scene file together ` +
      `with the design files it names${preset}`,
  };
}

/**
 * A shipped preset's file (public/presets/NAME.json: a mesh path and a material, no
 * `format`), which the design reader would take as a design of default values.
 */
export function isPresetFile(text: string): boolean {
  let value: unknown;
  try {
    value = JSON.parse(text);
  } catch {
    return false; // the design reader says what is wrong with it
  }
  if (typeof value !== 'object' || value === null || Array.isArray(value)) return false;
  const v = value as Record<string, unknown>;
  return (
    v.format === undefined &&
    typeof v.mesh === 'string' &&
    typeof v.material === 'object' &&
    v.body === undefined
  );
}

/** The `designs[i].design` paths a parsed scene names (its inline designs left out). */
export function namedDesignPaths(input: unknown): string[] {
  const designs = (input as { designs?: unknown } | null)?.designs;
  if (!Array.isArray(designs)) return [];
  const paths = designs
    .map((d) => (d as { design?: unknown } | null)?.design)
    .filter((d): d is string => typeof d === 'string' && d !== '');
  return [...new Set(paths)];
}

/**
 * The scene reader's design files from those opened with the scene: every named path is
 * resolved and its file read first (`read` of a File: its text); `read` of the result
 * then answers the text, or throws the path's reason (validate.ts puts the key path and the
 * path before it). `used` lists the files the scene names.
 */
export async function openedDesignFiles<F extends OpenedFile>(
  input: unknown,
  scene: OpenedFile,
  files: readonly F[],
  readText: (file: F) => Promise<string>,
  presets: readonly string[] = [],
): Promise<DesignFiles & { used: F[] }> {
  const texts = new Map<string, { text: string } | { error: string }>();
  const used: F[] = [];
  for (const path of namedDesignPaths(input)) {
    const found = resolveDesignPath(path, scene, files, presets);
    if ('error' in found) {
      texts.set(path, found);
      continue;
    }
    let text: string;
    try {
      text = await readText(found.file);
    } catch (error) {
      texts.set(path, { error: `${found.file.name} could not be read (${String(error)})` });
      continue;
    }
    if (isPresetFile(text)) {
      texts.set(path, {
        error:
          `${found.file.name} is a shipped preset's file (public/presets/), not a design ` +
          `file: add the preset with “+ Preset…”, or save it from the editor as a design file`,
      });
      continue;
    }
    texts.set(path, { text });
    if (!used.includes(found.file)) used.push(found.file);
  }
  return {
    used,
    read(name: string): string {
      const entry = texts.get(name);
      if (entry === undefined) throw new Error('not among the files opened with the scene');
      if ('error' in entry) throw new Error(entry.error);
      return entry.text;
    },
  };
}
