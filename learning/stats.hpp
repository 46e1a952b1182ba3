// Mean and 95% confidence half-width of a sample (normal approximation, 1.96 s/sqrt(n)).
#pragma once

#include <cmath>
#include <cstddef>

namespace fuzzball::learning {

// Welford's running mean and variance; adding in a fixed order gives bit-identical
// results, which keeps the experiment output independent of the thread count.
class RunningStats {
public:
    void add(double x) {
        ++n_;
        const double d = x - mean_;
        mean_ += d / static_cast<double>(n_);
        m2_ += d * (x - mean_);
    }
    std::size_t count() const { return n_; }
    double mean() const { return mean_; }
    double variance() const { return n_ > 1 ? m2_ / static_cast<double>(n_ - 1) : 0.0; }
    double ci95() const {
        return n_ > 1 ? 1.96 * std::sqrt(variance() / static_cast<double>(n_)) : 0.0;
    }

private:
    std::size_t n_ = 0;
    double mean_ = 0.0;
    double m2_ = 0.0;
};

}  // namespace fuzzball::learning
