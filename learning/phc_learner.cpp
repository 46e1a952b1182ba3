// PHC, WoLF-PHC and PD-WoLF steps over the candidates of one decision.
#include "learning/phc_learner.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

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

double PhcLearner::selectRate(const CandidateSet&, std::size_t, const double*) {
    return params_.delta;
}

std::size_t PhcLearner::sumAndGreedy(const CandidateSet& set) {
    double* muSum = mu_sum_.data();
    std::fill(muSum, muSum + k_, 0.0);
    std::size_t greedy = 0;
    double greedyQ = 0.0;
    for (std::size_t a = 0; a < set.size(); ++a) {
        const double* m = set.mu(a);
        for (std::size_t i = 0; i < k_; ++i) muSum[i] += m[i];
        const double qa = qValue(m);
        if (a == 0 || qa > greedyQ) {
            greedy = a;
            greedyQ = qa;
        }
    }
    return greedy;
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

    const std::size_t greedy = sumAndGreedy(set);
    const double rate = selectRate(set, chosen, mu_sum_.data());
    last_rate_ = rate;
    // delta / (|A| - 1) with the domain's |A|, the same |A| as the initial pi (3.2):
    // a decision offering fewer candidates does not take bigger steps.
    if (small_deltas_.size() < n) small_deltas_.resize(n);
    for (std::size_t a = 0; a < n; ++a) {
        small_deltas_[a] = fsa::smallDelta(fsa::dot(pi, set.mu(a), k_), rate, actions_);
    }
    const double bigDeltaSa = fsa::bigDelta(small_deltas_.data(), n, chosen, greedy);
    fsa::policyStep(pi, mu, k_, bigDeltaSa);
    for (std::size_t i = 0; i < k_; ++i) pi[i] = std::max(pi[i], 0.0);
    fsa::normalisePolicy(pi, mu_sum_.data(), k_);
    afterPolicyStep(set, chosen, bigDeltaSa);
}

double WolfLearner::selectRate(const CandidateSet&, std::size_t, const double* muSum) {
    // C counts the loops of the algorithm (thesis 3.2), this one included.
    fsa::averagePolicyStep(vectors_.pibar.data(), vectors_.pi.data(), k_,
                           static_cast<double>(vectors_.updates));
    const double* q = vectors_.q.data();
    const double current = fsa::dot3(vectors_.pi.data(), q, muSum, k_);
    const double average = fsa::dot3(vectors_.pibar.data(), q, muSum, k_);
    return current > average ? params_.deltaWin : params_.deltaLose;
}

std::size_t PdWolfLearner::slopeIndex(std::size_t k, std::size_t action) const {
    if (k >= k_ || action >= actions_) {
        throw std::out_of_range("pdwolf: no slope for fuzzy state " + std::to_string(k) +
                                " and action " + std::to_string(action));
    }
    return action * k_ + k;
}

double PdWolfLearner::slope(std::size_t k, std::size_t action) const {
    return vectors_.slope[slopeIndex(k, action)];
}

double PdWolfLearner::slope2(std::size_t k, std::size_t action) const {
    return vectors_.slope2[slopeIndex(k, action)];
}

double PdWolfLearner::selectRate(const CandidateSet& set, std::size_t chosen, const double*) {
    const double* mu = set.mu(chosen);
    const std::size_t row = set.action(chosen) * k_;
    const double change = fsa::dot(vectors_.slope.data() + row, mu, k_);    // Delta(s,a)
    const double change2 = fsa::dot(vectors_.slope2.data() + row, mu, k_);  // Delta^2(s,a)
    return change * change2 < 0.0 ? params_.deltaWin : params_.deltaLose;  // (3.13)
}

void PdWolfLearner::afterPolicyStep(const CandidateSet& set, std::size_t chosen,
                                    double bigDeltaSa) {
    const double* mu = set.mu(chosen);
    double muTotal = 0.0;
    for (std::size_t i = 0; i < k_; ++i) muTotal += mu[i];
    const double d = bigDeltaSa / static_cast<double>(k_) * muTotal;  // (3.12)
    const std::size_t row = set.action(chosen) * k_;
    fsa::slopeStep(vectors_.slope.data() + row, vectors_.slope2.data() + row, mu, k_, d);
}

}  // namespace fuzzball::learning
