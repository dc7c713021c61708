// Types of layers.mjs for the TypeScript tests.
export declare const ROOT: string;
export interface Layer {
  name: string;
  folders: string[];
}
export declare const LAYERS: Layer[];
export declare function placeOf(
  relative: string,
): { rank: number; layer: string; folder: string } | null;
export declare function layerViolation(fromRelative: string, specifier: string): string | null;
export declare const layersPlugin: { rules: Record<string, unknown> };
