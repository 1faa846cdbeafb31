#include "sampling.h"

#include <cmath>
#include <stdexcept>
#include <utility>

namespace oristudio::studio {

std::uint64_t Rng::next() {
  std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

double Rng::uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

double Rng::gaussian() {
  // 1 - u is in (0, 1]: the logarithm is finite.
  const double u1 = 1.0 - uniform(), u2 = uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

int case_seed(long seed, long id) {
  Rng a(static_cast<std::uint64_t>(seed));
  Rng b(a.next() ^ static_cast<std::uint64_t>(id));
  return static_cast<int>(b.next() >> 33);
}

std::vector<std::vector<double>> latin_hypercube(int n, int dim, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<std::vector<double>> pts(n, std::vector<double>(dim));
  std::vector<int> perm(n);
  for (int d = 0; d < dim; ++d) {
    for (int i = 0; i < n; ++i) perm[i] = i;
    for (int i = n - 1; i > 0; --i) std::swap(perm[i], perm[static_cast<int>(rng.next() % (i + 1))]);
    for (int i = 0; i < n; ++i) pts[i][d] = (perm[i] + rng.uniform()) / n;
  }
  return pts;
}

std::vector<std::vector<double>> halton(int n, int dim, std::uint64_t seed) {
  static const int primes[kHaltonMaxDim] = {2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37, 41, 43, 47, 53};
  if (dim > kHaltonMaxDim) throw std::invalid_argument("halton: at most 16 dimensions");
  Rng rng(seed);
  std::vector<double> shift(dim);
  for (auto& s : shift) s = rng.uniform();
  std::vector<std::vector<double>> pts(n, std::vector<double>(dim));
  for (int i = 0; i < n; ++i)
    for (int d = 0; d < dim; ++d) {
      double f = 1, r = 0;
      for (long k = i + 1; k > 0; k /= primes[d]) {
        f /= primes[d];
        r += f * (k % primes[d]);
      }
      r += shift[d];
      pts[i][d] = r >= 1 ? r - 1 : r;
    }
  return pts;
}

}  // namespace oristudio::studio
