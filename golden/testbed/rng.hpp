#pragma once
// The simulator's own random numbers: a fixed generator (xoshiro256**, seeded by splitmix64) and a
// fixed normal sampler, so that the same seed gives the same numbers on every machine and standard
// library (std::normal_distribution is implementation-defined).
#include <cstdint>
#include <string_view>

namespace wf::golden {

/// splitmix64 step: mixes a 64-bit state into a well-distributed output (used for seeding).
std::uint64_t splitmix64(std::uint64_t& state);

/// A seed for an independent stream named `name`, derived from the run seed (FNV-1a of the name).
std::uint64_t derive_seed(std::uint64_t run_seed, std::string_view name);

/// xoshiro256** generator with uniform and standard-normal draws.
class Rng {
 public:
  /// Seeds the four state words from `seed` through splitmix64.
  explicit Rng(std::uint64_t seed = 0);
  /// Next raw 64-bit output.
  std::uint64_t next();
  /// Uniform in [0, 1) with 53 random bits.
  double uniform();
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi);
  /// Standard normal N(0, 1) (Marsaglia polar method; uses only sqrt and log).
  double normal();
  /// Normal with the given standard deviation.
  double normal(double sigma) { return sigma * normal(); }
  /// Exponential with the given mean.
  double exponential(double mean);

 private:
  std::uint64_t s_[4]{};
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace wf::golden
