#include "common/sampling.h"

#include <algorithm>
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

namespace {

// Joe and Kuo (2008), new-joe-kuo-6.21201, dimensions 2..21: degree s of the primitive
// polynomial, its coefficients a (bits of the middle terms), initial direction numbers m_1..m_s.
struct SobolDirection {
  int s, a;
  std::uint32_t m[7];
};
constexpr SobolDirection kJoeKuo[kSobolMaxDim - 1] = {
    {1, 0, {1}},
    {2, 1, {1, 3}},
    {3, 1, {1, 3, 1}},
    {3, 2, {1, 1, 1}},
    {4, 1, {1, 1, 3, 3}},
    {4, 4, {1, 3, 5, 13}},
    {5, 2, {1, 1, 5, 5, 17}},
    {5, 4, {1, 1, 5, 5, 5}},
    {5, 7, {1, 1, 7, 11, 19}},
    {5, 11, {1, 1, 5, 1, 1}},
    {5, 13, {1, 1, 1, 3, 11}},
    {5, 14, {1, 3, 5, 5, 31}},
    {6, 1, {1, 3, 3, 9, 7, 49}},
    {6, 13, {1, 1, 1, 15, 21, 21}},
    {6, 16, {1, 3, 1, 13, 27, 49}},
    {6, 19, {1, 1, 1, 15, 7, 5}},
    {6, 22, {1, 3, 1, 15, 13, 25}},
    {6, 25, {1, 1, 5, 5, 19, 61}},
    {7, 1, {1, 3, 7, 11, 23, 15, 103}},
    {7, 4, {1, 3, 7, 13, 13, 15, 69}},
};

// The 32 direction numbers V_1..V_32 of dimension d (0-based), scaled to 32 bits.
std::vector<std::uint32_t> sobol_directions(int d) {
  std::vector<std::uint32_t> v(33);
  if (d == 0) {
    for (int i = 1; i <= 32; ++i) v[i] = 1u << (32 - i);
    return v;
  }
  const SobolDirection& dir = kJoeKuo[d - 1];
  const int s = dir.s;
  for (int i = 1; i <= std::min(s, 32); ++i) v[i] = dir.m[i - 1] << (32 - i);
  for (int i = s + 1; i <= 32; ++i) {
    v[i] = v[i - s] ^ (v[i - s] >> s);
    for (int k = 1; k < s; ++k) v[i] ^= ((dir.a >> (s - 1 - k)) & 1u) * v[i - k];
  }
  return v;
}

}  // namespace

std::vector<std::vector<double>> sobol(int n, int dim, std::uint64_t seed) {
  if (dim > kSobolMaxDim) throw std::invalid_argument("sobol: at most 21 dimensions");
  if (n > (1 << 30)) throw std::invalid_argument("sobol: at most 2^30 points");
  Rng rng(seed);
  std::vector<std::uint32_t> x(dim);
  for (auto& w : x) w = static_cast<std::uint32_t>(rng.next() >> 32);
  std::vector<std::vector<std::uint32_t>> v(dim);
  for (int d = 0; d < dim; ++d) v[d] = sobol_directions(d);
  std::vector<std::vector<double>> pts(n, std::vector<double>(dim));
  for (int i = 0; i < n; ++i) {
    for (int d = 0; d < dim; ++d) pts[i][d] = x[d] * 0x1.0p-32;
    // Gray-code order: point i+1 differs from point i by the direction of i's lowest zero bit.
    int c = 1;
    for (unsigned k = static_cast<unsigned>(i); k & 1u; k >>= 1) ++c;
    for (int d = 0; d < dim; ++d) x[d] ^= v[d][c];
  }
  return pts;
}

}  // namespace oristudio::studio
