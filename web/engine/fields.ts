// Coefficient and arrow fields between the design file's rows ([[x, y, z], ...]) and the
// flat Float64Arrays the core works on.

export function flat(rows: ArrayLike<ArrayLike<number>>): Float64Array {
  const out = new Float64Array(rows.length * 3);
  for (let i = 0; i < rows.length; i++) {
    out[3 * i] = rows[i][0];
    out[3 * i + 1] = rows[i][1];
    out[3 * i + 2] = rows[i][2];
  }
  return out;
}

export function rows(values: ArrayLike<number>): [number, number, number][] {
  const out: [number, number, number][] = [];
  for (let i = 0; i < values.length; i += 3) out.push([values[i], values[i + 1], values[i + 2]]);
  return out;
}

/** Largest |a - b| over the largest |b| (1 where b is all zero): the tests' relative error. */
export function relativeError(a: ArrayLike<number>, b: ArrayLike<number>): number {
  let diff = 0;
  let scale = 0;
  for (let i = 0; i < b.length; i++) {
    diff = Math.max(diff, Math.abs(a[i] - b[i]));
    scale = Math.max(scale, Math.abs(b[i]));
  }
  return diff / (scale || 1);
}
