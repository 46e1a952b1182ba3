// Degrees of membership of a crisp state in all K fuzzy states.
#include "learning/fuzzy_state_space.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace fuzzball::learning {

namespace {
// Enough for 9 labels: the per-variable scratch lives on the stack.
constexpr int kMaxLabels = 64;
}  // namespace

FuzzyStateSpace::FuzzyStateSpace(std::vector<FuzzyVariable> variables)
    : variables_(std::move(variables)) {
    if (variables_.empty()) throw std::invalid_argument("fuzzy state space: no variables");
    labels_ = variables_.front().labels();
    if (labels_ > kMaxLabels) throw std::invalid_argument("fuzzy state space: too many labels");
    size_ = 1;
    for (const auto& v : variables_) {
        if (v.labels() != labels_) {
            throw std::invalid_argument("fuzzy state space: variable '" + v.name() + "' has " +
                                        std::to_string(v.labels()) + " labels, expected " +
                                        std::to_string(labels_));
        }
        size_ *= static_cast<std::size_t>(labels_);
        if (size_ > (std::size_t{1} << 24)) {
            throw std::invalid_argument("fuzzy state space: more than 2^24 fuzzy states");
        }
    }
    inv_variables_ = 1.0 / static_cast<double>(variables_.size());
}

int FuzzyStateSpace::labelOf(std::size_t k, int v) const {
    for (int i = 0; i < v; ++i) k /= static_cast<std::size_t>(labels_);
    return static_cast<int>(k % static_cast<std::size_t>(labels_));
}

void FuzzyStateSpace::membership(const double* crisp, double* mu) const {
    // Built digit by digit: after variable v the first labels^(v+1) entries hold the
    // sums over variables 0..v. Higher blocks are written before block 0 is updated
    // in place, so one buffer suffices.
    double m[kMaxLabels];
    const auto labels = static_cast<std::size_t>(labels_);
    variables_[0].memberships(crisp[0], m);
    for (std::size_t l = 0; l < labels; ++l) mu[l] = m[l];
    std::size_t block = labels;
    for (std::size_t v = 1; v < variables_.size(); ++v) {
        variables_[v].memberships(crisp[v], m);
        for (std::size_t l = labels; l-- > 1;) {
            double* dst = mu + l * block;
            const double add = m[l];
            for (std::size_t j = 0; j < block; ++j) dst[j] = mu[j] + add;
        }
        const double add0 = m[0];
        for (std::size_t j = 0; j < block; ++j) mu[j] += add0;
        block *= labels;
    }
    for (std::size_t k = 0; k < size_; ++k) mu[k] *= inv_variables_;
}

void FuzzyStateSpace::membership(const std::vector<double>& crisp, double* mu) const {
    if (crisp.size() != variables_.size()) {
        throw std::invalid_argument("fuzzy state space: expected " +
                                    std::to_string(variables_.size()) + " crisp values, got " +
                                    std::to_string(crisp.size()));
    }
    membership(crisp.data(), mu);
}

void FuzzyStateSpace::fill(CandidateSet& set, std::size_t action, const double* crisp) const {
    if (set.stateCount() != size_) {
        throw std::invalid_argument("fuzzy state space: candidate set has K=" +
                                    std::to_string(set.stateCount()) + ", space has K=" +
                                    std::to_string(size_));
    }
    membership(crisp, set.mu(action));
}

void FuzzyStateSpace::fill(CandidateSet& set, std::size_t action,
                           const std::vector<double>& crisp) const {
    if (crisp.size() != variables_.size()) {
        throw std::invalid_argument("fuzzy state space: expected " +
                                    std::to_string(variables_.size()) + " crisp values, got " +
                                    std::to_string(crisp.size()));
    }
    fill(set, action, crisp.data());
}

double maxSquaredMembershipSum(int labels, int variables) {
    const double l = labels;
    const double n = variables;
    return std::pow(l, n - 2.0) * (l + n - 1.0) / n;
}

}  // namespace fuzzball::learning
