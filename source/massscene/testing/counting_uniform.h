// A seeded uniform source that counts how many values were drawn.
#ifndef MASSSCENE_TESTING_COUNTING_UNIFORM_H
#define MASSSCENE_TESTING_COUNTING_UNIFORM_H

#include "massscene/uniform_source.h"

namespace massscene::testing {

class CountingUniform : public UniformSource {
  public:
    explicit CountingUniform(std::uint64_t seed) : source_(seed) {}
    double next() override {
        ++drawn_;
        return source_.next();
    }
    long drawn() const { return drawn_; }

  private:
    SplitMix64Uniform source_;
    long drawn_ = 0;
};

}  // namespace massscene::testing

#endif  // MASSSCENE_TESTING_COUNTING_UNIFORM_H
