// Per-candidate random streams for `stable` layouts (contract section 5):
// candidate k takes all its uniforms from a stream of its own, made from the
// layout's seed and k alone, so where candidate k lands does not depend on
// what became of candidates 0..k-1.
//
// The hash is SplitMix64 (Steele, Lea and Flood, "Fast splittable
// pseudorandom number generators", OOPSLA 2014): a Weyl sequence
// s_j = s_0 + j * 0x9e3779b97f4a7c15 passed through a finaliser (Stafford's
// "Mix13" variant of MurmurHash3's fmix64). Why this one:
//   - the finaliser is a bijection of 64-bit words with full avalanche (each
//     input bit flips each output bit with probability close to 1/2), so
//     neighbouring k and neighbouring seeds give unrelated keys;
//   - its output sequence passes TestU01's BigCrush; it is the generator
//     the engine's tests already use (SplitMix64Uniform) and that Java's
//     SplittableRandom uses to split streams the same way;
//   - it is stateless from (seed, k): a few multiplications, no table.
// Candidate k's key is the finaliser of a Weyl step away from the seed's
// own hash: key_k = mix(mix(seed) + (k + 1) * gamma), distinct for distinct
// k (a bijection of distinct words); its stream is SplitMix64 started at
// key_k. Two candidates' streams could only share values if their keys lay
// within a few Weyl steps of each other: with 10^7 candidates drawing under
// 10^3 values each, the chance of that is below 10^-5 (N^2 L / 2^64).
#ifndef MASSSCENE_STABLE_STREAM_H
#define MASSSCENE_STABLE_STREAM_H

#include <cstdint>

#include "massscene/uniform_source.h"

namespace massscene {

// SplitMix64's finaliser.
constexpr std::uint64_t splitmix64_mix(std::uint64_t z) {
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

class StableStream : public UniformSource {
  public:
    // Draws from candidate 0's stream until start_candidate() is called.
    explicit StableStream(std::uint64_t seed);

    // From now on next() draws from candidate k's stream, from its start.
    void start_candidate(std::uint64_t k);
    // LayoutRun calls this before its try number k.
    void begin_candidate(std::uint64_t k) override { start_candidate(k); }

    // A value in [0, 1) with 53 random bits.
    double next() override;

    // The key of candidate k's stream (for tests).
    std::uint64_t key(std::uint64_t k) const;

  private:
    std::uint64_t seed_hash_;
    std::uint64_t state_;
};

}  // namespace massscene

#endif  // MASSSCENE_STABLE_STREAM_H
