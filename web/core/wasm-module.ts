// The shape of the Emscripten module built from wasm-core/ (see hedgehog_api.h): the raw
// exported C functions and the heap views. Only core.ts talks to it directly.

/** A byte offset into the WebAssembly heap. */
export type Ptr = number;

/** hh_edit and hh_edit_dense (hedgehog_api.h): one edit applied to a field. */
type EditFunction = (
  fitter: number,
  A: Ptr,
  C: Ptr,
  origin: Ptr,
  op: number,
  params: Ptr,
  indices: Ptr,
  weights: Ptr,
  selected: number,
  aOut: Ptr,
  cOut: Ptr,
) => number;

export interface HedgehogWasm {
  HEAPF64: Float64Array;
  HEAP32: Int32Array;
  _malloc(bytes: number): Ptr;
  _free(ptr: Ptr): void;
  UTF8ToString(ptr: Ptr): string;

  _hh_last_error(): Ptr;
  _hh_sh_count(degree: number): number;
  _hh_sh_eval(degree: number, dirs: Ptr, n: number, out: Ptr): number;
  _hh_sh_eval_definition(degree: number, dirs: Ptr, n: number, out: Ptr): number;
  _hh_field_eval(degree: number, coeffs: Ptr, dirs: Ptr, n: number, out: Ptr): number;
  _hh_samples(count: number, out: Ptr): number;

  _hh_fitter_create(samples: number, degree: number, lambda: number, prior: number): number;
  _hh_fitter_destroy(fitter: number): void;
  _hh_fitter_prepare(fitter: number): number;
  _hh_edit: EditFunction;
  _hh_edit_dense: EditFunction;
  _hh_fitter_drop_dense_factor(fitter: number): number;
  _hh_fit_arrows(fitter: number, target: Ptr, aOut: Ptr, cOut: Ptr): number;
  _hh_arrows(fitter: number, A: Ptr, cOut: Ptr): number;

  _hh_last_run_note(): Ptr;
  _hh_sim_max_frames(duration: number, fps: number): number;
  _hh_simulate(
    params: Ptr,
    degree: number,
    force: Ptr,
    torque: Ptr,
    vertices: Ptr,
    nVertices: number,
    mode: number,
    frames: Ptr,
    maxFrames: number,
    frameCount: Ptr,
    end: Ptr,
  ): number;

  _hh_simulate_on_set(
    params: Ptr,
    degree: number,
    force: Ptr,
    torque: Ptr,
    vertices: Ptr,
    nVertices: number,
    mode: number,
    set: number,
    frames: Ptr,
    maxFrames: number,
    frameCount: Ptr,
    end: Ptr,
  ): number;
  _hh_set_create(vertices: Ptr, nVertices: number, triangles: Ptr, nTris: number): number;
  _hh_set_destroy(set: number): void;
  _hh_contact_hull(vertices: Ptr, nVertices: number, maxPoints: number, out: Ptr): number;

  _hh_mass_properties(
    vertices: Ptr,
    nVertices: number,
    triangles: Ptr,
    nTris: number,
    thin: number,
    density: number,
    mass: Ptr,
    com: Ptr,
    inertia: Ptr,
  ): number;
  _hh_added_mass(
    vertices: Ptr,
    nVertices: number,
    triangles: Ptr,
    nTris: number,
    thin: number,
    density: number,
    aOut: Ptr,
    bOut: Ptr,
  ): number;
  _hh_rotational_lift(
    vertices: Ptr,
    nVertices: number,
    triangles: Ptr,
    nTris: number,
    cOut: Ptr,
  ): number;
  _hh_body_rotational_lift(
    vertices: Ptr,
    nVertices: number,
    triangles: Ptr,
    nTris: number,
    thin: number,
    cOut: Ptr,
    armOut: Ptr,
  ): number;
  _hh_surface_panels(
    vertices: Ptr,
    nVertices: number,
    triangles: Ptr,
    nTris: number,
    closed: number,
    rowsOut: Ptr,
    countOut: Ptr,
  ): number;
  _hh_sample_mesh_fields(
    vertices: Ptr,
    nVertices: number,
    triangles: Ptr,
    nTris: number,
    closed: number,
    samples: number,
    force: Ptr,
    torque: Ptr,
    rotationalDrag: Ptr,
  ): number;
}

export type CreateHedgehogWasm = (options: {
  wasmBinary?: ArrayBuffer | Uint8Array;
  locateFile?: (path: string) => string;
}) => Promise<HedgehogWasm>;
