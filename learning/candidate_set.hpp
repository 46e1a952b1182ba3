// The mu vectors of all candidate actions of one decision, stored contiguously, and
// the domain action each candidate is. PHC normalises pi and computes Delta_sa over
// the actions of the current decision (thesis 3.3, 3.5), so learners take the whole
// set, not just the chosen row.
#pragma once

#include <cassert>
#include <cstddef>
#include <numeric>
#include <utility>
#include <vector>

namespace fuzzball::learning {

class CandidateSet {
public:
    explicit CandidateSet(std::size_t stateCount = 0, std::size_t rows = 0)
        : state_count_(stateCount), rows_(rows), mu_(stateCount * rows, 0.0) {
        resetActions();
    }

    std::size_t stateCount() const { return state_count_; }  // K
    std::size_t size() const { return rows_; }                // number of candidates
    bool empty() const { return rows_ == 0; }

    // Changes the number of candidates; keeps capacity, so reusing one set per
    // decision allocates only the first time. New rows are zero. Every row's action
    // id returns to its row index, so a reused set never carries the previous
    // decision's ids.
    void resize(std::size_t rows) {
        mu_.resize(state_count_ * rows, 0.0);
        rows_ = rows;
        resetActions();
    }

    double* mu(std::size_t row) {
        assert(row < rows_);
        return mu_.data() + row * state_count_;
    }
    const double* mu(std::size_t row) const {
        assert(row < rows_);
        return mu_.data() + row * state_count_;
    }

    // Which of the domain's |A| actions a row is (the a of mu_k(s,a)); the row index
    // unless set. PD-WoLF keys its slopes by it (3.11-3.13), so a candidate keeps its
    // slopes when the rows come in another order. Learners check id < |A|.
    std::size_t action(std::size_t row) const {
        assert(row < rows_);
        return actions_[row];
    }
    void setAction(std::size_t row, std::size_t id) {
        assert(row < rows_);
        actions_[row] = id;
    }

    void swap(CandidateSet& other) noexcept {
        std::swap(state_count_, other.state_count_);
        std::swap(rows_, other.rows_);
        mu_.swap(other.mu_);
        actions_.swap(other.actions_);
    }

private:
    void resetActions() {
        actions_.resize(rows_);
        std::iota(actions_.begin(), actions_.end(), std::size_t{0});
    }

    std::size_t state_count_;
    std::size_t rows_;
    std::vector<double> mu_;
    std::vector<std::size_t> actions_;
};

}  // namespace fuzzball::learning
