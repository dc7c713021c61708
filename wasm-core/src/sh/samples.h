// The hedgehog's M sample directions (Fibonacci sphere of model.md) and their neighbours.
#pragma once

#include <vector>

namespace hedgehog {

// d_i = (r_i cos phi_i, r_i sin phi_i, z_i), z_i = 1 - (2i+1)/M, r_i = sqrt(1 - z_i^2),
// phi_i = i pi (3 - sqrt 5), written as M rows of 3 into out.
void fibonacci_samples(int count, double* out);

// For each sample, the indices of its k nearest other samples (by chord length), k per row,
// nearest first; ties broken by the lower index.
std::vector<int> nearest_neighbours(const double* dirs, int count, int k);

}  // namespace hedgehog
