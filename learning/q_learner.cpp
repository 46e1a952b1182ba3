// FSA Q-learning step.
#include "learning/q_learner.hpp"

#include "learning/fsa_math.hpp"

namespace fuzzball::learning {

void QLearner::values(const CandidateSet& set, double* out) const {
    for (std::size_t a = 0; a < set.size(); ++a) out[a] = qValue(set.mu(a));
}

void QLearner::update(const CandidateSet& set, std::size_t chosen, double reward,
                      double maxNextQ) {
    checkSet(set, chosen);
    const double* mu = set.mu(chosen);
    const double err = fsa::tdError(reward, params_.gamma, maxNextQ, qValue(mu));
    fsa::qUpdate(vectors_.q.data(), mu, k_, params_.alpha, err);
    vectors_.totalReward += reward;
    ++vectors_.updates;
}

}  // namespace fuzzball::learning
