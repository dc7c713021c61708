// Fibonacci sphere samples and a brute-force k-nearest-neighbour table (M = 500 is small:
// M^2 distance evaluations, computed once per M and cached by the caller).
#include "sh/samples.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace hedgehog {

void fibonacci_samples(int count, double* out) {
  // phi_i = (i pi)(3 - sqrt 5), evaluated in this order to match the reference vectors bit for bit.
  const double pi = 3.14159265358979323846, factor = 3.0 - std::sqrt(5.0);
  for (int i = 0; i < count; ++i) {
    const double z = 1.0 - (2.0 * i + 1.0) / count;
    const double r = std::sqrt(1.0 - z * z);
    const double phi = (i * pi) * factor;
    out[3 * i] = r * std::cos(phi);
    out[3 * i + 1] = r * std::sin(phi);
    out[3 * i + 2] = z;
  }
}

std::vector<int> nearest_neighbours(const double* dirs, int count, int k) {
  k = std::min(k, count - 1);
  std::vector<int> table(std::size_t(count) * std::max(k, 0));
  std::vector<int> order(count);
  std::vector<double> dist(count);
  for (int i = 0; i < count; ++i) {
    for (int j = 0; j < count; ++j) {
      const double dx = dirs[3 * i] - dirs[3 * j], dy = dirs[3 * i + 1] - dirs[3 * j + 1],
                   dz = dirs[3 * i + 2] - dirs[3 * j + 2];
      dist[j] = dx * dx + dy * dy + dz * dz;
    }
    std::iota(order.begin(), order.end(), 0);
    order.erase(order.begin() + i);
    std::partial_sort(order.begin(), order.begin() + k, order.end(), [&](int a, int b) {
      return dist[a] < dist[b] || (dist[a] == dist[b] && a < b);
    });
    std::copy(order.begin(), order.begin() + k, table.begin() + std::size_t(i) * k);
    order.resize(count);
  }
  return table;
}

}  // namespace hedgehog
