// Q-learning with fuzzy state aggregation (thesis 2.5.2): greedy on Q(s,a), no
// explicit exploration (q starts optimistic at 20).
#pragma once

#include "learning/learner.hpp"

namespace fuzzball::learning {

class QLearner : public Learner {
public:
    QLearner(int labels, int variables, std::size_t actions, const LearnerParams& params)
        : Learner("q", labels, variables, actions, params) {}

    void values(const CandidateSet& set, double* out) const override;
    void update(const CandidateSet& set, std::size_t chosen, double reward,
                double maxNextQ) override;
};

}  // namespace fuzzball::learning
