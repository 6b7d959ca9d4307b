// Where the engine's randomness comes from. The parser wraps POV-Ray's
// rand(stream) so that layouts and makevalue advance the user's stream.
#ifndef MASSSCENE_UNIFORM_SOURCE_H
#define MASSSCENE_UNIFORM_SOURCE_H

#include <cstdint>

namespace massscene {

class UniformSource {
  public:
    virtual ~UniformSource() = default;
    // A value in [0, 1]; both ends may occur (POV-Ray's rand() can return them).
    virtual double next() = 0;
    // The layout starts its try number k (0, 1, 2, ...): a stable layout's
    // source switches to that candidate's own stream (stable_stream.h);
    // every other source goes on as it was.
    virtual void begin_candidate(std::uint64_t /*k*/) {}
};

// Deterministic, seeded source for tests and tools (SplitMix64, Steele et al. 2014).
class SplitMix64Uniform : public UniformSource {
  public:
    explicit SplitMix64Uniform(std::uint64_t seed) : state_(seed) {}

    double next() override { return static_cast<double>(next_bits() >> 11) * 0x1.0p-53; }

    std::uint64_t next_bits() {
        std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
        return z ^ (z >> 31);
    }

  private:
    std::uint64_t state_;
};

}  // namespace massscene

#endif  // MASSSCENE_UNIFORM_SOURCE_H
