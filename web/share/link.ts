// Share links (formats.md "Share links"): a design with its whole undo history in the URL
// fragment `#d=h1.<base64url(deflate-raw(JSON))>`. The decoder takes untrusted text: it never
// throws, never evaluates anything, bounds every size, and validates with parseDesign.
// The format (version 1, prefix `h1.`) is described in docs/sharing.md and pinned by a test.
import { deflateSync, Inflate } from 'fflate';
import { InputError } from '../design/errors.js';
import { parseJsonText } from '../design/json-text.js';
import { MAX_NESTING } from '../design/limits.js';
import { isJsonObject } from '../design/readers.js';
import { DEFAULTS } from '../design/defaults.js';
import { valueAt } from '../design/layout-values.js';
import type { Design, FieldEdit, HistoryEntry, Origin } from '../design/types.js';
import { isParamsEntry } from '../design/types.js';
import { parseDesign, PRESET_DEFAULT_KEYS, presetDefaultedKeys } from '../design/validate.js';
import { isPresetName } from '../engine/preset-library.js';
import { fromBase64Url, toBase64Url } from './base64url.js';

/** The prefix of version 1: `h` for Hedgehog, the version, a dot; then the payload. */
export const LINK_PREFIX = 'h1.';
/** The URL fragment key: `#d=h1.…`. */
export const FRAGMENT_KEY = 'd';
/** Longest link text read (characters); a longer one is refused before any work. */
export const MAX_LINK_LENGTH = 2 * 1024 * 1024;
/** Largest decompressed payload (bytes); inflating stops as soon as it would pass this. */
export const MAX_PAYLOAD_BYTES = 8 * 1024 * 1024;
/** Longest string inside a link (a name, a mesh file name, an unknown key's text). */
export const MAX_LINK_STRING = 10_000;
/** Brush weights written as integers of this many parts when they are exact multiples. */
const WEIGHT_SCALE = 10_000;

/** The origin named by a link instead of written in it: a shipped preset's fitted fields. */
export interface PresetOrigin {
  /** The preset's name (`leaf`), as in `body.mesh` = `preset:leaf`. */
  name: string;
  /** originFingerprint of the preset's origin when the link was made. */
  fingerprint: string;
}

/** What a link holds, validated. */
export interface LinkContent {
  /**
   * The design with its whole history (redo entries included). Its `force`/`torque`
   * coefficients are not in the link: here they are copies of the origin, and the history
   * must be replayed (restore.ts, or the worker's openDesign) to get them. Where
   * `presetOrigin` is set, `origin.force`/`origin.torque` are zero placeholders too, to be
   * replaced by the preset's fields.
   */
  design: Design;
  /** The origin is this preset's, rebuilt by the reader; null: the origin is in `design`. */
  presetOrigin: PresetOrigin | null;
  /** Entries applied (the undo cursor), 0 … design.history.length. */
  cursor: number;
  /**
   * Keys of PRESET_DEFAULT_KEYS the link's design does not hold although it names a preset
   * mesh (a link made before these keys): their preset's values apply (the reader puts them).
   */
  presetDefaulted: string[];
}

export type LinkResult = { ok: true; content: LinkContent } | { ok: false; message: string };

export interface EncodeOptions {
  /** Entries applied (the undo cursor); all of them where absent. */
  cursor?: number;
  /**
   * The fingerprint of today's preset origin for the design's `preset:NAME` mesh: where the
   * design's origin has the same fingerprint, the link names the preset instead of holding
   * 2 × K × 3 numbers.
   */
  presetOrigin?: PresetOrigin;
}

/**
 * A 64-bit fingerprint (16 hex digits) of an origin's numbers, from their IEEE-754 bytes:
 * two FNV-1a hashes with different offsets. Equal origins give equal fingerprints.
 */
export function originFingerprint(origin: Pick<Origin, 'force' | 'torque'>): string {
  let a = 0x811c9dc5;
  let b = 0x01000193 ^ 0x5bd1e995;
  const view = new DataView(new ArrayBuffer(8));
  for (const rows of [origin.force, origin.torque]) {
    for (const row of rows) {
      for (const x of row) {
        view.setFloat64(0, x, true);
        for (let i = 0; i < 8; i++) {
          const byte = view.getUint8(i);
          a = Math.imul(a ^ byte, 0x01000193);
          b = Math.imul(b ^ byte, 0x01000193) ^ (b >>> 15);
        }
      }
    }
  }
  const hex = (n: number) => (n >>> 0).toString(16).padStart(8, '0');
  return hex(a) + hex(b);
}

/** The name of the preset a design's mesh names (`preset:leaf` → `leaf`), or null. */
export function presetNameOf(design: Pick<Design, 'body'>): string | null {
  const mesh = design.body.mesh;
  if (typeof mesh !== 'string' || !mesh.startsWith('preset:')) return null;
  const name = mesh.slice('preset:'.length);
  return isPresetName(name) ? name : null;
}

/**
 * The link text (`h1.…`, without `#d=`) of a design and its whole history. Throws
 * InputError for a design whose link the decoder would refuse (markup in a string).
 */
export function encodeLink(design: Design, options: EncodeOptions = {}): string {
  const cursor = options.cursor ?? design.history.length;
  if (!Number.isInteger(cursor) || cursor < 0 || cursor > design.history.length) {
    throw new InputError(`cursor ${cursor} out of range 0..${design.history.length}`);
  }
  const preset = options.presetOrigin;
  const byPreset =
    preset !== undefined &&
    presetNameOf(design) === preset.name &&
    originFingerprint(design.origin) === preset.fingerprint;

  // An imported mesh (body.meshData) stays local: the link names its file only.
  const body: Record<string, unknown> = { ...design.body };
  delete body.meshData;
  const rest: Record<string, unknown> = structuredClone({ ...design, body });
  omitNewDefaults(rest, presetNameOf(design) !== null);
  delete rest.history;
  delete (rest.force as Record<string, unknown>).coefficients;
  delete (rest.torque as Record<string, unknown>).coefficients;
  if (byPreset) {
    delete (rest.origin as Record<string, unknown>).force;
    delete (rest.origin as Record<string, unknown>).torque;
  }
  const payload: Record<string, unknown> = {
    design: rest,
    history: design.history.map(packEntry),
  };
  if (byPreset) payload.originPreset = { name: preset.name, fingerprint: preset.fingerprint };
  if (cursor !== design.history.length) payload.cursor = cursor;
  checkStrings(payload, 'link', 0);
  return packLink(payload);
}

/**
 * The container of every link, a design's or a scene's (scene-link.ts): `h1.` and the
 * base64url of the deflate-raw of the payload's JSON.
 */
export function packLink(payload: unknown): string {
  const bytes = deflateSync(new TextEncoder().encode(JSON.stringify(payload)), { level: 9 });
  return LINK_PREFIX + toBase64Url(bytes);
}

/**
 * `base` (a page URL, its fragment replaced) with the link in its fragment: `…#d=h1.…`
 * (`#s=…` for a scene link's key).
 */
export function linkUrl(base: string, link: string, key = FRAGMENT_KEY): string {
  const hash = base.indexOf('#');
  return `${hash < 0 ? base : base.slice(0, hash)}#${key}=${link}`;
}

/** The link in a URL fragment (`#d=h1.…`, other `&`-separated keys ignored), or null. */
export function linkFromFragment(fragment: string, key = FRAGMENT_KEY): string | null {
  const text = fragment.startsWith('#') ? fragment.slice(1) : fragment;
  for (const part of text.split('&')) {
    if (part.startsWith(`${key}=`)) return part.slice(key.length + 1);
  }
  return null;
}

/**
 * What a link holds, or a message saying why it cannot be opened. Accepts the link text
 * (`h1.…`), a fragment (`#d=h1.…`) or a whole URL. Never throws; refuses an unknown
 * version, a corrupt or truncated payload, sizes beyond the limits above, non-finite
 * numbers, nesting beyond MAX_NESTING, markup or control characters in strings, a mesh that
 * is neither a preset nor a local file name, and anything parseDesign refuses.
 */
export function decodeLink(input: unknown): LinkResult {
  try {
    return { ok: true, content: decodeOrThrow(input) };
  } catch (error) {
    const reason = error instanceof InputError ? error.message : 'the link is corrupt';
    return { ok: false, message: `This link cannot be opened: ${reason}.` };
  }
}

function decodeOrThrow(input: unknown): LinkContent {
  const payload = unpackLink(input, FRAGMENT_KEY, 'design');
  checkStrings(payload, 'link', 0);
  return readPayload(payload);
}

/**
 * The JSON payload of a link (packLink's container), from untrusted text: the link text
 * (`h1.…`), `KEY=h1.…`, a fragment (`#KEY=h1.…`) or a whole URL, `key` the fragment key of
 * the link's kind (`what`: "design", "scene"). Throws InputError: not text, too long, no
 * such fragment, another version or prefix, corrupt or cut-short data, beyond
 * MAX_PAYLOAD_BYTES unpacked, not UTF-8, not JSON.
 */
export function unpackLink(input: unknown, key: string, what: string): unknown {
  if (typeof input !== 'string') throw new InputError('expected the text of a link');
  if (input.length > MAX_LINK_LENGTH) {
    throw new InputError(`it is too long (${input.length} characters, at most ${MAX_LINK_LENGTH})`);
  }
  let text = input.trim();
  const hash = text.indexOf('#');
  if (hash >= 0) {
    const fromFragment = linkFromFragment(text.slice(hash), key);
    if (fromFragment === null) throw new InputError(`the URL holds no ${what} (#${key}=…)`);
    text = fromFragment;
  } else if (text.startsWith(`${key}=`)) {
    text = text.slice(key.length + 1);
  }
  if (!text.startsWith(LINK_PREFIX)) {
    const version = /^h(\d{1,6})\./.exec(text);
    if (version) {
      throw new InputError(
        `it is not a Hedgehog ${what} link of version 1 (it is of link version ${version[1]}, ` +
          'and this Hedgehog reads version 1 only)',
      );
    }
    throw new InputError(`it is not a Hedgehog ${what} link (it should start with "h1.")`);
  }
  const bytes = fromBase64Url(text.slice(LINK_PREFIX.length));
  if (bytes === null || bytes.length === 0) {
    throw new InputError('it is corrupt (not base64url text; was it cut or changed?)');
  }
  return parseJsonText(utf8(inflateBounded(bytes)), 'the link');
}

/** Inflates deflate-raw bytes, giving up as soon as the output would pass MAX_PAYLOAD_BYTES. */
function inflateBounded(bytes: Uint8Array): Uint8Array {
  const chunks: Uint8Array[] = [];
  let total = 0;
  let ended = false;
  const inflater = new Inflate((data, final) => {
    total += data.length;
    if (total > MAX_PAYLOAD_BYTES) {
      throw new InputError(`it unpacks to more than ${MAX_PAYLOAD_BYTES} bytes`);
    }
    chunks.push(data);
    if (final) ended = true;
  });
  const CHUNK = 4096;
  try {
    for (let i = 0; i < bytes.length; i += CHUNK) {
      inflater.push(bytes.subarray(i, i + CHUNK), i + CHUNK >= bytes.length);
    }
  } catch (error) {
    if (error instanceof InputError) throw error;
    throw new InputError('it is corrupt (the compressed data is damaged or cut short)');
  }
  if (!ended) throw new InputError('it is cut short (the compressed data does not end)');
  const out = new Uint8Array(total);
  let o = 0;
  for (const chunk of chunks) {
    out.set(chunk, o);
    o += chunk.length;
  }
  return out;
}

function utf8(bytes: Uint8Array): string {
  try {
    return new TextDecoder('utf-8', { fatal: true }).decode(bytes);
  } catch {
    throw new InputError('it is corrupt (not UTF-8 text)');
  }
}

/**
 * Every string (and key) of a link: at most MAX_LINK_STRING long, no markup (`<`, `>`) and
 * no control characters, so that nothing from a link can read as HTML or script anywhere.
 */
function checkStrings(value: unknown, path: string, depth: number): void {
  if (depth > MAX_NESTING) throw InputError.at(path, `nested more than ${MAX_NESTING} levels`);
  if (typeof value === 'string') {
    checkString(value, path);
  } else if (Array.isArray(value)) {
    // Coefficient rows are long arrays of numbers: only look into arrays holding non-numbers.
    for (let i = 0; i < value.length; i++) {
      const item: unknown = value[i];
      if (typeof item !== 'number') checkStrings(item, `${path}[${i}]`, depth + 1);
    }
  } else if (value !== null && typeof value === 'object') {
    for (const [key, item] of Object.entries(value)) {
      checkString(key, `${path} key`);
      checkStrings(item, `${path}.${key}`, depth + 1);
    }
  }
}

function checkString(text: string, path: string): void {
  if (text.length > MAX_LINK_STRING) {
    throw InputError.at(path, `a string of ${text.length} characters (at most ${MAX_LINK_STRING})`);
  }
  // eslint-disable-next-line no-control-regex
  if (/[<>\u0000-\u001f\u007f]/.test(text)) {
    throw InputError.at(path, 'a string holds markup or control characters, refused in links');
  }
}

/**
 * Keys added to format version 1 after links were first made (body.addedMass,
 * body.meshScale, air.rotationalLift, air.gust, sim.start, fit): left out of a link where
 * they hold their default, so that a design without them gives the link it always gave (and
 * links stay short). Not where absence means something else: a preset design's added mass
 * and rotational lift, which a reader would otherwise take from the preset.
 */
const NEW_KEYS: readonly string[] = [
  'body.addedMass',
  'body.meshScale',
  'air.rotationalLift',
  'air.gust',
  'air.rotationalLiftArm',
  'air.surface',
  'sim.start',
  'fit',
];

function omitNewDefaults(design: Record<string, unknown>, namesPreset: boolean): void {
  for (const key of NEW_KEYS) {
    const presetDefaulted = PRESET_DEFAULT_KEYS.some((k) => k === key || k.startsWith(`${key}.`));
    if (namesPreset && presetDefaulted) continue;
    const dot = key.lastIndexOf('.');
    const holder = dot < 0 ? design : valueAt(design, key.slice(0, dot));
    const name = key.slice(dot + 1);
    if (!isJsonObject(holder) || !Object.hasOwn(holder, name)) continue;
    if (JSON.stringify(holder[name]) === JSON.stringify(valueAt(DEFAULTS, key))) {
      delete holder[name];
    }
  }
}

/**
 * A history entry as a link writes it: a field edit as [the rest, index deltas, weights?,
 * weight scale?]; a params entry as [the entry] (it has no indices).
 */
function packEntry(entry: HistoryEntry): unknown[] {
  if (isParamsEntry(entry)) return [structuredClone(entry)];
  return packFieldEdit(entry);
}

function packFieldEdit(entry: FieldEdit): unknown[] {
  const rest: Record<string, unknown> = { ...entry };
  delete rest.indices;
  delete rest.weights;
  const deltas = entry.indices.map((index, i) => (i === 0 ? index : index - entry.indices[i - 1]));
  const weights = entry.weights;
  if (weights === undefined) return [rest, deltas];
  const parts = weights.map((w) => Math.round(w * WEIGHT_SCALE));
  const exact = parts.every((k, i) => k / WEIGHT_SCALE === weights[i]);
  return exact ? [rest, deltas, parts, WEIGHT_SCALE] : [rest, deltas, [...weights]];
}

function unpackEntry(value: unknown, path: string): Record<string, unknown> {
  if (Array.isArray(value) && value.length === 1) {
    const [entry] = value as unknown[];
    if (!isJsonObject(entry) || entry.op !== 'params') {
      throw InputError.at(`${path}[0]`, 'expected a params entry');
    }
    return entry;
  }
  if (!Array.isArray(value) || value.length < 2 || value.length > 4) {
    throw InputError.at(path, 'expected [edit, index deltas, weights?, scale?]');
  }
  const [rest, deltas, weights, scale] = value as unknown[];
  if (!isJsonObject(rest)) throw InputError.at(`${path}[0]`, 'expected an object');
  if (Object.hasOwn(rest, 'indices') || Object.hasOwn(rest, 'weights')) {
    throw InputError.at(`${path}[0]`, 'indices and weights belong in the tuple');
  }
  if (!Array.isArray(deltas)) throw InputError.at(`${path}[1]`, 'expected an array');
  const indices: number[] = [];
  let at = 0;
  deltas.forEach((d: unknown, i) => {
    if (typeof d !== 'number' || !Number.isSafeInteger(d)) {
      throw InputError.at(`${path}[1][${i}]`, 'expected an integer');
    }
    at = i === 0 ? d : at + d;
    indices.push(at);
  });
  const entry: Record<string, unknown> = { ...rest, indices };
  if (value.length >= 3) {
    if (!Array.isArray(weights)) throw InputError.at(`${path}[2]`, 'expected an array');
    if (value.length === 4) {
      if (scale !== WEIGHT_SCALE) throw InputError.at(`${path}[3]`, `expected ${WEIGHT_SCALE}`);
      entry.weights = weights.map((k: unknown, i) => {
        if (typeof k !== 'number' || !Number.isInteger(k)) {
          throw InputError.at(`${path}[2][${i}]`, 'expected an integer');
        }
        return k / WEIGHT_SCALE;
      });
    } else {
      entry.weights = weights;
    }
  }
  return entry;
}

function readPayload(payload: unknown): LinkContent {
  if (!isJsonObject(payload)) throw new InputError('it holds no design object');
  const known = new Set(['design', 'history', 'originPreset', 'cursor']);
  for (const key of Object.keys(payload)) {
    if (!known.has(key)) throw new InputError(`unknown key "${key}" in the link`);
  }
  const source = payload.design;
  if (!isJsonObject(source)) throw InputError.at('design', 'expected an object');
  if (!Array.isArray(payload.history)) throw InputError.at('history', 'expected an array');
  const history = payload.history.map((e: unknown, i) => unpackEntry(e, `history[${i}]`));

  let presetOrigin: PresetOrigin | null = null;
  const named = payload.originPreset;
  if (named !== undefined) {
    if (
      !isJsonObject(named) ||
      typeof named.name !== 'string' ||
      !isPresetName(named.name) ||
      typeof named.fingerprint !== 'string' ||
      !/^[0-9a-f]{16}$/.test(named.fingerprint)
    ) {
      throw InputError.at('originPreset', 'expected a shipped preset and its fingerprint');
    }
    presetOrigin = { name: named.name, fingerprint: named.fingerprint };
  }

  const body = source.body;
  if (isJsonObject(body) && typeof body.mesh === 'string') checkMeshName(body.mesh);
  if (isJsonObject(body) && Object.hasOwn(body, 'meshData')) {
    throw InputError.at('design.body.meshData', 'a link holds no mesh (it stays local)');
  }
  if (presetOrigin && (!isJsonObject(body) || body.mesh !== `preset:${presetOrigin.name}`)) {
    throw InputError.at('originPreset', 'names a preset the design’s mesh does not');
  }

  // The coefficients are not in the link: placeholders (the origin, or zeros) that pass the
  // validator; the reader replays the history from the real origin.
  const draft: Record<string, unknown> = { ...source, history };
  const degree = typeof source.degree === 'number' ? source.degree : 30;
  const originSource = isJsonObject(source.origin) ? { ...source.origin } : {};
  if (source.origin !== undefined && !isJsonObject(source.origin)) {
    throw InputError.at('design.origin', 'expected an object');
  }
  if (presetOrigin) {
    if (Object.hasOwn(originSource, 'force') || Object.hasOwn(originSource, 'torque')) {
      throw InputError.at('design.origin', 'a preset origin holds no coefficients');
    }
    const zeros = zeroRows(degree);
    originSource.force = zeros;
    originSource.torque = zeros;
  }
  draft.origin = originSource;
  for (const field of ['force', 'torque'] as const) {
    const section = source[field];
    if (section !== undefined && !isJsonObject(section)) {
      throw InputError.at(`design.${field}`, 'expected an object');
    }
    if (isJsonObject(section) && Object.hasOwn(section, 'coefficients')) {
      throw InputError.at(`design.${field}.coefficients`, 'not part of a link');
    }
    draft[field] = { ...(section ?? {}), coefficients: originSource[field] ?? zeroRows(degree) };
  }
  const presetDefaulted = presetDefaultedKeys(draft);
  const design = parseDesign(draft);

  let cursor = design.history.length;
  if (payload.cursor !== undefined) {
    const c = payload.cursor;
    if (typeof c !== 'number' || !Number.isInteger(c) || c < 0 || c > design.history.length) {
      throw InputError.at('cursor', `expected an integer in 0..${design.history.length}`);
    }
    cursor = c;
  }
  return { design, presetOrigin, cursor, presetDefaulted };
}

/** A link's mesh is a shipped preset or a local file name, never a URL to fetch. */
function checkMeshName(mesh: string): void {
  if (mesh.startsWith('preset:')) {
    if (!isPresetName(mesh.slice('preset:'.length))) {
      throw InputError.at('design.body.mesh', `unknown preset "${mesh}"`);
    }
    return;
  }
  if (!/^[\w][\w .()-]{0,199}$/u.test(mesh)) {
    throw InputError.at('design.body.mesh', 'a link names a preset or a local file name only');
  }
}

function zeroRows(degree: number): number[][] {
  const k = Number.isInteger(degree) && degree >= 0 && degree <= 60 ? (degree + 1) ** 2 : 1;
  return Array.from({ length: k }, () => [0, 0, 0]);
}
