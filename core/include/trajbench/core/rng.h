#pragma once

#include <cassert>
#include <cstdint>
#include <string_view>

namespace trajbench {

// SplitMix64 (Steele, Lea, Flood 2014): expands one 64-bit seed into a well-mixed stream.
// Used to seed Rng and to derive per-trial seeds.
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
  std::uint64_t Next();

 private:
  std::uint64_t state_;
};

// The random engine every algorithm draws from: xoshiro256** 1.0 (Blackman, Vigna 2018) with
// distributions written here, so a seed gives the same stream on every platform and standard
// library (std::uniform_real_distribution and friends are implementation-defined).
// Randomness is always passed in; nothing in trajbench owns a global engine.
class Rng {
 public:
  explicit Rng(std::uint64_t seed);

  // Defined here so that the algorithms' inner loops inline them (GWO draws 6 numbers per
  // coordinate); the stream is the same wherever the code lives.
  std::uint64_t NextU64() {
    const std::uint64_t result = RotateLeft(s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = RotateLeft(s_[3], 45);
    return result;
  }
  // The integer k in [0, 2^53) that Uniform() scales by 2^-53, as a double (exact), for
  // callers that fold the scaling into a constant of their own.
  double UniformBits53() { return static_cast<double>(NextU64() >> 11); }
  // Uniform in [0, 1) with 53 random bits.
  double Uniform() { return UniformBits53() * 0x1.0p-53; }
  // Uniform in [lo, hi).
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform(); }
  // Uniform integer in [0, n), unbiased (Lemire 2019). n must be > 0. Inline too: the GA's
  // tournaments and GWO's choice of wolf draw one per parent or candidate.
  std::uint64_t UniformInt(std::uint64_t n) {
    assert(n > 0);
    // Lemire's multiply-and-reject: the high word of x * n is uniform on [0, n) once the
    // few low words that would bias it are rejected.
    Uint128 product = static_cast<Uint128>(NextU64()) * n;
    std::uint64_t low = static_cast<std::uint64_t>(product);
    if (low < n) {
      const std::uint64_t threshold = (0 - n) % n;
      while (low < threshold) {
        product = static_cast<Uint128>(NextU64()) * n;
        low = static_cast<std::uint64_t>(product);
      }
    }
    return static_cast<std::uint64_t>(product >> 64);
  }
  // Uniform integer in [lo, hi], inclusive.
  std::int64_t UniformInt(std::int64_t lo, std::int64_t hi);
  // Standard normal by Marsaglia's polar method. Bit-identical wherever std::log and std::sqrt
  // are correctly rounded (IEEE sqrt always is; glibc's log is).
  double Normal();
  double Normal(double mean, double stddev) { return mean + stddev * Normal(); }
  bool Bernoulli(double p) { return Uniform() < p; }

 private:
  // GCC and Clang's 128-bit integer, for the one wide multiply of UniformInt.
  __extension__ using Uint128 = unsigned __int128;

  static constexpr std::uint64_t RotateLeft(std::uint64_t x, int k) {
    return (x << k) | (x >> (64 - k));
  }

  std::uint64_t s_[4];
  double spare_normal_ = 0.0;
  bool has_spare_normal_ = false;
};

// Stable 64-bit FNV-1a hash of a string (used to fold names into seeds).
std::uint64_t StableHash(std::string_view text);

// The seed of one trial, from (master seed, problem label, algorithm label, trial index).
// It depends on these four only, so adding or removing other entries of an experiment never
// changes the seeds (and so the results) of the ones that stay.
std::uint64_t DeriveSeed(std::uint64_t master_seed, std::string_view problem,
                         std::string_view algorithm, std::uint64_t trial);

}  // namespace trajbench
