// The server's random numbers: a small counter-based generator and the uniform / Bernoulli
// draws with rcssserver's rules. Bounds may come in either order and a range narrower than
// 1e-10 returns its midpoint without touching the generator (so noise parameters of 0 consume
// no random numbers there).
//
// Rng is SplitMix64: its whole state is one 64-bit counter, so a generator is made in a few
// nanoseconds from a key. The server makes one per (seed, step, purpose, object) instead of
// drawing everything from one sequence, so which draw a command or a sensor gets does not
// depend on the order in which things happen inside a cycle (server/world/noise.hpp).
#pragma once

#include <cstdint>
#include <random>
#include <utility>

namespace fuzzball::server::physics {

class Rng {
public:
    using result_type = std::uint64_t;
    Rng() = default;
    explicit Rng(std::uint64_t seed) : state_(seed) {}
    void seed(std::uint64_t s) { state_ = s; }
    static constexpr result_type min() { return 0; }
    static constexpr result_type max() { return ~result_type{0}; }
    result_type operator()() { return mix(state_ += kGamma); }
    bool operator==(const Rng& o) const { return state_ == o.state_; }
    bool operator!=(const Rng& o) const { return state_ != o.state_; }

    // SplitMix64's finaliser: a bijection of 64-bit words that mixes every input bit into
    // every output bit; also used to combine key parts.
    static constexpr std::uint64_t mix(std::uint64_t z) {
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
        return z ^ (z >> 31);
    }

private:
    static constexpr std::uint64_t kGamma = 0x9e3779b97f4a7c15ull;
    std::uint64_t state_ = 0;
};

template <class Engine>
double uniform(Engine& rng, double low, double high) {
    if (low > high) std::swap(low, high);
    if (high - low < 1.0e-10) return (low + high) * 0.5;
    std::uniform_real_distribution<double> dist(low, high);
    return dist(rng);
}

// A Bernoulli trial drawn the way the server draws it (one generate_canonical call).
template <class Engine>
bool bernoulli(Engine& rng, double p) {
    std::bernoulli_distribution dist(p < 0.0 ? 0.0 : (p > 1.0 ? 1.0 : p));
    return dist(rng);
}

}  // namespace fuzzball::server::physics
