// Triangular label memberships for one state variable.
#include "learning/fuzzy_variable.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fuzzball::learning {

FuzzyVariable::FuzzyVariable(std::string name, double min, double max, int labels)
    : name_(std::move(name)), min_(min), max_(max), labels_(labels) {
    if (labels < 2) {
        throw std::invalid_argument("fuzzy variable '" + name_ + "': needs at least 2 labels");
    }
    if (!std::isfinite(min) || !std::isfinite(max) || !(min < max)) {
        throw std::invalid_argument("fuzzy variable '" + name_ + "': range must be finite, min < max");
    }
    width_ = (max_ - min_) / (labels_ - 1);
    inv_width_ = 1.0 / width_;
}

double FuzzyVariable::membership(double x, int label) const {
    if (std::isnan(x)) {
        throw std::invalid_argument("fuzzy variable '" + name_ + "': value is NaN");
    }
    const double clamped = std::clamp(x, min_, max_);
    const double d = std::fabs(clamped - labelCentre(label)) * inv_width_;
    return d >= 1.0 ? 0.0 : 1.0 - d;
}

void FuzzyVariable::memberships(double x, double* out) const {
    if (std::isnan(x)) {
        throw std::invalid_argument("fuzzy variable '" + name_ + "': value is NaN");
    }
    std::fill(out, out + labels_, 0.0);
    // Position in label units; the two neighbouring labels share the unit interval,
    // which is what makes the memberships a partition of unity.
    const double u = (std::clamp(x, min_, max_) - min_) * inv_width_;
    int lo = static_cast<int>(u);
    if (lo >= labels_ - 1) lo = labels_ - 2;
    const double frac = std::clamp(u - lo, 0.0, 1.0);
    out[lo] = 1.0 - frac;
    out[lo + 1] = frac;
}

}  // namespace fuzzball::learning
