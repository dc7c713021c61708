// splitmix64 (Steele, Lea & Flood 2014): the generator of the gusts' phases (model.md "Gusty
// wind", in the core and in gust.ts) and of every random number of a scene, so that one
// documented algorithm makes them all. Exact 64-bit arithmetic with BigInt; a scene draws a few numbers per
// object and a gust 48 per design, so speed does not matter.
//   state += 0x9E3779B97F4A7C15; z = state;
//   z = (z ^ (z >> 30)) · 0xBF58476D1CE4E5B9; z = (z ^ (z >> 27)) · 0x94D049BB133111EB;
//   z ^= z >> 31; u = (z >> 11) · 2⁻⁵³ ∈ [0, 1)
// (all modulo 2⁶⁴), the state starting at the seed.

const MASK = (1n << 64n) - 1n;
const GAMMA = 0x9e3779b97f4a7c15n;
const M1 = 0xbf58476d1ce4e5b9n;
const M2 = 0x94d049bb133111ebn;

/** The next 64-bit output of a splitmix64 state, and the state after it. */
export function splitmix64(state: bigint): { state: bigint; value: bigint } {
  const next = (state + GAMMA) & MASK;
  let z = next;
  z = ((z ^ (z >> 30n)) * M1) & MASK;
  z = ((z ^ (z >> 27n)) * M2) & MASK;
  z ^= z >> 31n;
  return { state: next, value: z };
}

/** Uniform numbers in [0, 1) from splitmix64 seeded with `seed` (a non-negative integer). */
export function splitmixRandom(seed: number): () => number {
  if (!Number.isSafeInteger(seed) || seed < 0)
    throw new RangeError(`seed ${seed}: not an integer ≥ 0`);
  let state = BigInt(seed);
  return () => {
    const step = splitmix64(state);
    state = step.state;
    return Number(step.value >> 11n) / 2 ** 53;
  };
}
