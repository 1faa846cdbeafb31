#pragma once
// Seeded random numbers and space-filling samples for ensembles (docs/ensembles.md). Everything
// here is defined bit for bit by this code (no std::*_distribution, whose output the C++
// standard leaves to the library): the same seed gives the same numbers on every machine, in
// every process, whatever the MPI rank count or the order cases finish in.
#include <cstdint>
#include <vector>

namespace oristudio::studio {

/// SplitMix64 (Steele, Lea, Flood 2014): a 64-bit generator with a one-word state.
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next();
  /// Uniform in [0, 1): the top 53 bits of next().
  double uniform();
  /// Standard normal (Box-Muller on two uniform() draws; the second value is not kept).
  double gaussian();

 private:
  std::uint64_t state_;
};

/// The seed of case `id` of an ensemble seeded `seed`: a hash of both, in [0, 2^31) (so that it
/// is a valid `imperfection.seed`). Never depends on the rank or the time.
int case_seed(long seed, long id);

/// A Latin hypercube of `n` points in [0, 1)^dim: in each dimension, one point in each of the n
/// strata, at a random place inside it, strata permuted at random (Fisher-Yates). Returns n rows
/// of dim values.
std::vector<std::vector<double>> latin_hypercube(int n, int dim, std::uint64_t seed);

/// The first `n` points of the Halton sequence in [0, 1)^dim (radical inverses in the first dim
/// primes, dim <= 16), skipping the point 0, each dimension shifted by a seeded random offset
/// modulo 1 (a Cranley-Patterson rotation: the seed chooses among equally uniform point sets).
std::vector<std::vector<double>> halton(int n, int dim, std::uint64_t seed);
/// The largest dimension halton() accepts.
constexpr int kHaltonMaxDim = 16;

/// The first `n` points of the Sobol sequence in [0, 1)^dim (dim <= 21; Joe and Kuo's direction
/// numbers new-joe-kuo-6.21201, 32-bit, points in Gray-code order, starting at the point 0),
/// each dimension XOR-ed with a seeded random 32-bit word (a digital shift: every block of 2^m
/// consecutive points keeps its one-point-per-interval structure). Returns n rows of dim values,
/// each a multiple of 2^-32.
std::vector<std::vector<double>> sobol(int n, int dim, std::uint64_t seed);
/// The largest dimension sobol() accepts.
constexpr int kSobolMaxDim = 21;

}  // namespace oristudio::studio
