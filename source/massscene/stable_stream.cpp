#include "massscene/stable_stream.h"

namespace massscene {

namespace {
constexpr std::uint64_t kGamma = 0x9e3779b97f4a7c15ULL;  // 2^64 / golden ratio, odd
}

StableStream::StableStream(std::uint64_t seed) : seed_hash_(splitmix64_mix(seed)), state_(0) {
    start_candidate(0);
}

std::uint64_t StableStream::key(std::uint64_t k) const { return splitmix64_mix(seed_hash_ + (k + 1) * kGamma); }

void StableStream::start_candidate(std::uint64_t k) { state_ = key(k); }

double StableStream::next() {
    const std::uint64_t bits = splitmix64_mix(state_ += kGamma);
    return static_cast<double>(bits >> 11) * 0x1.0p-53;
}

}  // namespace massscene
