// 3×3 matrices as design files write them (rows of numbers), written on one line in a test.

/** The 3×3 matrix of nine numbers given row by row. */
export function matrix(...values: number[]): number[][] {
  if (values.length !== 9) throw new Error(`matrix: 9 numbers, got ${values.length}`);
  return [values.slice(0, 3), values.slice(3, 6), values.slice(6, 9)];
}

/** The diagonal matrix of a, b and c. */
export const diag = (a: number, b: number, c: number): number[][] =>
  matrix(a, 0, 0, 0, b, 0, 0, 0, c);
