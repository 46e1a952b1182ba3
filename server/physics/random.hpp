// The server's uniform draw, with rcssserver's rules: bounds may come in either order and a
// range narrower than 1e-10 returns its midpoint without touching the generator (so noise
// parameters of 0 consume no random numbers there).
#pragma once

#include <random>
#include <utility>

namespace fuzzball::server::physics {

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
