// PHC, WoLF-PHC and PD-WoLF steps over the candidates of one decision.
#include "learning/phc_learner.hpp"

#include <algorithm>

#include "learning/fsa_math.hpp"

namespace fuzzball::learning {

PhcLearner::PhcLearner(std::string algorithm, int labels, int variables, std::size_t actions,
                       const LearnerParams& params)
    : Learner(std::move(algorithm), labels, variables, actions, params), mu_sum_(k_, 0.0) {}

void PhcLearner::values(const CandidateSet& set, double* out) const {
    const double* pi = vectors_.pi.data();
    const double* q = vectors_.q.data();
    for (std::size_t a = 0; a < set.size(); ++a) out[a] = fsa::piValue(pi, q, set.mu(a), k_);
}

std::size_t PhcLearner::choose(const CandidateSet& set, std::mt19937_64& rng) const {
    if (params_.selection == Selection::Argmax || set.size() < 2) return Learner::choose(set, rng);
    // Probability of a is its policy mass sum_k pi(k) mu_k(s,a); after normalisation
    // these sum to 1 over the candidates, but divide by the total to be safe.
    double total = 0.0;
    for (std::size_t a = 0; a < set.size(); ++a) {
        total += std::max(0.0, fsa::dot(vectors_.pi.data(), set.mu(a), k_));
    }
    if (!(total > 0.0)) return Learner::choose(set, rng);
    double u = std::uniform_real_distribution<double>(0.0, total)(rng);
    for (std::size_t a = 0; a < set.size(); ++a) {
        u -= std::max(0.0, fsa::dot(vectors_.pi.data(), set.mu(a), k_));
        if (u < 0.0) return a;
    }
    return set.size() - 1;
}

double PhcLearner::selectRate(const CandidateSet&, std::size_t, const double*) const {
    return params_.delta;
}

void PhcLearner::update(const CandidateSet& set, std::size_t chosen, double reward,
                        double maxNextQ) {
    checkSet(set, chosen);
    const std::size_t n = set.size();
    double* q = vectors_.q.data();
    double* pi = vectors_.pi.data();
    const double* mu = set.mu(chosen);

    const double err = fsa::tdError(reward, params_.gamma, maxNextQ, fsa::qValue(q, mu, k_));
    fsa::qUpdate(q, mu, k_, params_.alpha, err);
    vectors_.totalReward += reward;
    ++vectors_.updates;

    if (small_deltas_.size() < n) small_deltas_.resize(n);
    double* muSum = mu_sum_.data();
    std::fill(muSum, muSum + k_, 0.0);
    std::size_t greedy = 0;
    double greedyQ = 0.0;
    for (std::size_t a = 0; a < n; ++a) {
        const double* m = set.mu(a);
        for (std::size_t i = 0; i < k_; ++i) muSum[i] += m[i];
        const double qa = fsa::qValue(q, m, k_);
        if (a == 0 || qa > greedyQ) {
            greedy = a;
            greedyQ = qa;
        }
    }

    const double rate = selectRate(set, chosen, muSum);
    last_rate_ = rate;
    for (std::size_t a = 0; a < n; ++a) {
        small_deltas_[a] = fsa::smallDelta(fsa::dot(pi, set.mu(a), k_), rate, n);
    }
    const double bigDeltaSa = fsa::bigDelta(small_deltas_.data(), n, chosen, greedy);
    fsa::policyStep(pi, mu, k_, bigDeltaSa);
    for (std::size_t i = 0; i < k_; ++i) pi[i] = std::max(pi[i], 0.0);
    fsa::normalisePolicy(pi, muSum, k_);
    afterPolicyStep(set, chosen, bigDeltaSa);
}

double WolfLearner::selectRate(const CandidateSet&, std::size_t, const double* muSum) const {
    const double* q = vectors_.q.data();
    const double current = fsa::dot3(vectors_.pi.data(), q, muSum, k_);
    const double average = fsa::dot3(vectors_.pibar.data(), q, muSum, k_);
    return current > average ? params_.deltaWin : params_.deltaLose;
}

void WolfLearner::afterPolicyStep(const CandidateSet&, std::size_t, double) {
    // C counts the loops of the algorithm (thesis 3.2), i.e. the updates so far.
    fsa::averagePolicyStep(vectors_.pibar.data(), vectors_.pi.data(), k_,
                           static_cast<double>(vectors_.updates));
}

void PdWolfLearner::reset() {
    PhcLearner::reset();
    resetSlopes();
}

double PdWolfLearner::policyChange(std::size_t action) const {
    return action < change_.size() ? change_[action] : 0.0;
}

double PdWolfLearner::policyChangeDelta(std::size_t action) const {
    return action < change2_.size() ? change2_[action] : 0.0;
}

double PdWolfLearner::selectRate(const CandidateSet&, std::size_t chosen, const double*) const {
    return policyChange(chosen) * policyChangeDelta(chosen) < 0.0 ? params_.deltaWin
                                                                   : params_.deltaLose;
}

void PdWolfLearner::afterPolicyStep(const CandidateSet& set, std::size_t chosen,
                                    double bigDeltaSa) {
    if (change_.size() <= chosen) {
        change_.resize(chosen + 1, 0.0);
        change2_.resize(chosen + 1, 0.0);
    }
    // d = sum_k (Delta_sa / K) mu_k(s,a)                                (3.12)
    double muTotal = 0.0;
    const double* mu = set.mu(chosen);
    for (std::size_t i = 0; i < k_; ++i) muTotal += mu[i];
    const double d = bigDeltaSa / static_cast<double>(k_) * muTotal;
    change2_[chosen] = d - change_[chosen];
    change_[chosen] = d;
}

}  // namespace fuzzball::learning
