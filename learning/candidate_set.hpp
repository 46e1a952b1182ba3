// The mu vectors of all candidate actions of one decision, stored contiguously.
// PHC normalises pi and computes Delta_sa over the actions of the current decision
// (thesis 3.3, 3.5), so learners take the whole set, not just the chosen row.
#pragma once

#include <cassert>
#include <cstddef>
#include <utility>
#include <vector>

namespace fuzzball::learning {

class CandidateSet {
public:
    explicit CandidateSet(std::size_t stateCount = 0, std::size_t actions = 0)
        : state_count_(stateCount), actions_(actions), mu_(stateCount * actions, 0.0) {}

    std::size_t stateCount() const { return state_count_; }  // K
    std::size_t size() const { return actions_; }             // number of candidates
    bool empty() const { return actions_ == 0; }

    // Changes the number of candidates; keeps capacity, so reusing one set per
    // decision allocates only the first time. New rows are zero.
    void resize(std::size_t actions) {
        mu_.resize(state_count_ * actions, 0.0);
        actions_ = actions;
    }

    double* mu(std::size_t action) {
        assert(action < actions_);
        return mu_.data() + action * state_count_;
    }
    const double* mu(std::size_t action) const {
        assert(action < actions_);
        return mu_.data() + action * state_count_;
    }

    void swap(CandidateSet& other) noexcept {
        std::swap(state_count_, other.state_count_);
        std::swap(actions_, other.actions_);
        mu_.swap(other.mu_);
    }

private:
    std::size_t state_count_;
    std::size_t actions_;
    std::vector<double> mu_;
};

}  // namespace fuzzball::learning
