// Shared parts of the FSA learners: vectors, initial values, Q values, choosing.
#include "learning/learner.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

#include "learning/fsa_math.hpp"

namespace fuzzball::learning {

double initialPolicy(int labels, std::size_t actions, std::size_t k) {
    return static_cast<double>(labels) / (static_cast<double>(actions) * static_cast<double>(k));
}

Learner::Learner(std::string algorithm, int labels, int variables, std::size_t actions,
                 const LearnerParams& params)
    : params_(params), k_(fuzzyStateCount(labels, variables)), actions_(actions) {
    validate(params_);
    if (!isKnownAlgorithm(algorithm)) {
        throw std::invalid_argument("learner: unknown algorithm '" + algorithm + "'");
    }
    if (labels < 2 || k_ == 0) {
        throw std::invalid_argument("learner: need labels >= 2, variables >= 1 and K <= 2^24");
    }
    if (actions < 1) throw std::invalid_argument("learner: need at least one action");
    vectors_.algorithm = std::move(algorithm);
    vectors_.labels = labels;
    vectors_.variables = variables;
    Learner::reset();
}

void Learner::reset() {
    vectors_.totalReward = 0.0;
    vectors_.updates = 0;
    vectors_.q.assign(k_, params_.initialQ);
    const double pi0 = initialPolicy(vectors_.labels, actions_, k_);
    vectors_.pi.assign(algorithmHasPi(vectors_.algorithm) ? k_ : 0, pi0);
    vectors_.pibar.assign(algorithmHasPibar(vectors_.algorithm) ? k_ : 0, pi0);
    const bool slopes = algorithmHasSlopes(vectors_.algorithm);
    vectors_.actions = slopes ? actions_ : 0;
    vectors_.slope.assign(slopes ? k_ * actions_ : 0, 0.0);  // (3.11)
    vectors_.slope2.assign(vectors_.slope.size(), 0.0);
    last_rate_ = 0.0;
}

void Learner::setVectors(ActivityVectors v) {
    if (v.algorithm != vectors_.algorithm || v.labels != vectors_.labels ||
        v.variables != vectors_.variables) {
        throw std::invalid_argument("learner: vectors are " + v.algorithm + " with " +
                                    std::to_string(v.labels) + " labels and " +
                                    std::to_string(v.variables) + " variables, learner is " +
                                    vectors_.algorithm + " with " +
                                    std::to_string(vectors_.labels) + " and " +
                                    std::to_string(vectors_.variables));
    }
    if (v.q.size() != k_ || v.pi.size() != vectors_.pi.size() ||
        v.pibar.size() != vectors_.pibar.size()) {
        throw std::invalid_argument("learner: vector lengths do not match K = " +
                                    std::to_string(k_));
    }
    checkSlopes(v);
    vectors_ = std::move(v);
}

// Slopes not recorded (a version-1 file) start at 0 (3.11); recorded ones must be
// for this learner's |A|.
void Learner::checkSlopes(ActivityVectors& v) const {
    if (!algorithmHasSlopes(v.algorithm)) {
        if (v.actions != 0 || !v.slope.empty() || !v.slope2.empty()) {
            throw std::invalid_argument("learner: " + v.algorithm + " vectors carry slopes");
        }
        return;
    }
    if (v.actions == 0 && v.slope.empty() && v.slope2.empty()) {
        v.actions = actions_;
        v.slope.assign(k_ * actions_, 0.0);
        v.slope2.assign(k_ * actions_, 0.0);
    }
    if (v.actions != actions_) {
        throw std::invalid_argument("learner: slopes are for " + std::to_string(v.actions) +
                                    " actions, learner has |A| = " + std::to_string(actions_));
    }
    if (v.slope.size() != k_ * actions_ || v.slope2.size() != k_ * actions_) {
        throw std::invalid_argument("learner: slope lengths do not match K x |A| = " +
                                    std::to_string(k_ * actions_));
    }
}

void Learner::checkSet(const CandidateSet& set, std::size_t chosen) const {
    if (set.stateCount() != k_) {
        throw std::invalid_argument("learner: candidate set has K = " +
                                    std::to_string(set.stateCount()) + ", learner K = " +
                                    std::to_string(k_));
    }
    if (chosen >= set.size()) throw std::out_of_range("learner: chosen candidate out of range");
    for (std::size_t row = 0; row < set.size(); ++row) {
        if (set.action(row) >= actions_) {
            throw std::out_of_range("learner: candidate " + std::to_string(row) + " has action id " +
                                    std::to_string(set.action(row)) + ", the domain has |A| = " +
                                    std::to_string(actions_) + " actions (ids 0.." +
                                    std::to_string(actions_ - 1) + ")");
        }
    }
}

double Learner::qValue(const double* mu) const { return fsa::qValue(vectors_.q.data(), mu, k_); }

double Learner::maxQ(const CandidateSet& set) const {
    if (set.empty()) return 0.0;
    double best = -std::numeric_limits<double>::infinity();
    for (std::size_t a = 0; a < set.size(); ++a) best = std::max(best, qValue(set.mu(a)));
    return best;
}

std::size_t Learner::choose(const CandidateSet& set, std::mt19937_64& /*rng*/) const {
    if (set.empty()) throw std::invalid_argument("learner: no candidates to choose from");
    // Decisions rarely have more than a handful of candidates; keep them off the heap.
    constexpr std::size_t kStack = 32;
    double stackValues[kStack];
    std::vector<double> heapValues;
    double* v = stackValues;
    if (set.size() > kStack) {
        heapValues.resize(set.size());
        v = heapValues.data();
    }
    values(set, v);
    std::size_t best = 0;
    for (std::size_t a = 1; a < set.size(); ++a) {
        if (v[a] > v[best]) best = a;
    }
    return best;
}

}  // namespace fuzzball::learning
