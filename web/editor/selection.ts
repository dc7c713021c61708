// The arrows selected on one hedgehog, each with a weight in (0, 1] (the brush falloff):
// shift-painting adds (keeping the larger weight), ctrl/cmd-painting removes.
export interface WeightedIndices {
  indices: number[];
  weights: number[];
}

/** Weights below this are dropped: the edit would not move those arrows visibly. */
const SMALLEST_WEIGHT = 0.02;

export class Selection {
  private readonly weights = new Map<number, number>();

  get size(): number {
    return this.weights.size;
  }

  weightOf(index: number): number {
    return this.weights.get(index) ?? 0;
  }

  add(brush: WeightedIndices): void {
    brush.indices.forEach((i, k) => {
      this.weights.set(i, Math.max(this.weightOf(i), brush.weights[k]));
    });
  }

  remove(brush: WeightedIndices): void {
    brush.indices.forEach((i, k) => {
      const w = this.weightOf(i) * (1 - brush.weights[k]);
      if (w < SMALLEST_WEIGHT) this.weights.delete(i);
      else this.weights.set(i, w);
    });
  }

  clear(): void {
    this.weights.clear();
  }

  /** Sorted indices with their weights, as an edit entry takes them. */
  toEntry(): WeightedIndices {
    const indices = [...this.weights.keys()].sort((a, b) => a - b);
    return { indices, weights: indices.map((i) => this.weights.get(i) as number) };
  }
}

export { SMALLEST_WEIGHT };
