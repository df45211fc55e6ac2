// Random streams. std::uniform_real_distribution and friends are
// implementation-defined, so results would differ between standard
// libraries; we map the raw 64-bit engine output ourselves.
#pragma once
#include <cstdint>
#include <random>
#include <sstream>
#include <string>

namespace grist {

class RandomStream {
 public:
  explicit RandomStream(std::uint64_t seed) : engine_(seed) {}
  /// Uniform in [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// Uniform in (0, 1): safe as an argument of log or an inverse CDF.
  double open01() {
    double u;
    do u = uniform(); while (u <= 0.0);
    return u;
  }
  std::uint64_t next() { return engine_(); }
  /// The full engine state as text (the standard's portable form), for checkpoints.
  std::string state() const {
    std::ostringstream s;
    s << engine_;
    return s.str();
  }
  /// False (the stream unchanged) where `text` is not a state() of this engine.
  bool setState(const std::string& text) {
    std::istringstream s(text);
    std::mt19937_64 e;
    s >> e;
    if (s.fail()) return false;
    engine_ = e;
    return true;
  }

 private:
  std::mt19937_64 engine_;
};

/// Derive an independent stream seed from a master seed and a stream index
/// (splitmix64 finaliser), so streams do not depend on the order of use.
inline std::uint64_t streamSeed(std::uint64_t master, std::uint64_t index) {
  std::uint64_t z = master + 0x9E3779B97F4A7C15ull * (index + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

/// SplitMix64 (Steele, Lea and Flood 2014; Vigna's reference splitmix64.c):
/// a Weyl sequence state += 0x9E3779B97F4A7C15, each output the state passed
/// through the variant-13 finaliser. Used to derive seeds, not for sampling.
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t state) : state_(state) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }

 private:
  std::uint64_t state_;
};

/// Seed of run k (from 0) of `grist run --repeat`: the top 53 bits of output
/// k+1 of SplitMix64 started from the scenario's seed (the finaliser of
/// seed + (k+1) * 0x9E3779B97F4A7C15 mod 2^64, shifted right by 11). 53 bits
/// so that every JSON reader (JavaScript, jq: doubles) reads the seed back
/// exactly and it fits simulation.seed. Documented in docs/output.md.
inline std::uint64_t repeatSeed(std::uint64_t scenarioSeed, std::uint64_t k) {
  SplitMix64 g(scenarioSeed + 0x9E3779B97F4A7C15ull * k);
  return g.next() >> 11;
}

}  // namespace grist
