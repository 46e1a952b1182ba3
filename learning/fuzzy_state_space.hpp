// Fuzzy state aggregation (thesis 2.5.1, 3.4): a fuzzy state is one label per state
// variable, K = labels^variables, and the degree mu_k(s,a) of a crisp state in fuzzy
// state k is the mean of the variables' memberships in k's labels.
#pragma once

#include <cstddef>
#include <vector>

#include "learning/candidate_set.hpp"
#include "learning/fuzzy_variable.hpp"

namespace fuzzball::learning {

class FuzzyStateSpace {
public:
    // All variables must have the same label count (the saved vector format stores a
    // single `labels` value). Throws std::invalid_argument otherwise or if empty.
    explicit FuzzyStateSpace(std::vector<FuzzyVariable> variables);

    int labels() const { return labels_; }
    int variables() const { return static_cast<int>(variables_.size()); }
    std::size_t size() const { return size_; }  // K
    const FuzzyVariable& variable(int i) const { return variables_[static_cast<std::size_t>(i)]; }

    // Label of variable v in fuzzy state k. Fuzzy states are numbered with variable 0
    // as the least significant digit: k = sum_v label_v * labels^v.
    int labelOf(std::size_t k, int v) const;

    // mu_k for every k, written to mu[0..K). crisp holds one value per variable.
    // No allocation: safe on the decision hot path.
    void membership(const double* crisp, double* mu) const;
    void membership(const std::vector<double>& crisp, double* mu) const;

    // Fills candidate row `action` of the set from crisp values.
    void fill(CandidateSet& set, std::size_t action, const double* crisp) const;
    void fill(CandidateSet& set, std::size_t action, const std::vector<double>& crisp) const;

private:
    std::vector<FuzzyVariable> variables_;
    int labels_;
    std::size_t size_;
    double inv_variables_;
};

// Largest sum_k mu_k(s,a)^2 over crisp states (every variable at a label centre):
// L^(N-2) (L + N - 1) / N. The q update (2.6) changes Q(s,a) by alpha delta_t times
// this sum, so it is stable only while alpha * maxSquaredMembershipSum < 2
// (13.5 for 3 labels and 4 variables, 50 for 5 labels: alpha = 0.1 then diverges).
double maxSquaredMembershipSum(int labels, int variables);

}  // namespace fuzzball::learning
