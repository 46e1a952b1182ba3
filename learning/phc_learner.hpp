// Policy hill climbing with fuzzy state aggregation (thesis 3.1) and its two
// variable-rate variants, WoLF-PHC (3.2) and PD-WoLF (3.3). They differ only in how
// the policy step delta is picked, so the variants override the rate hook (and
// PD-WoLF a hook after the step, to record its slopes).
#pragma once

#include <vector>

#include "learning/learner.hpp"

namespace fuzzball::learning {

class PhcLearner : public Learner {
public:
    PhcLearner(int labels, int variables, std::size_t actions, const LearnerParams& params)
        : PhcLearner("phc", labels, variables, actions, params) {}

    void values(const CandidateSet& set, double* out) const override;
    std::size_t choose(const CandidateSet& set, std::mt19937_64& rng) const override;

    // Order of one step: q update (2.6); greedy action by the updated Q; rate delta
    // (selectRate; WoLF first moves pibar, Table 2); delta_sa of every candidate with
    // the current pi and the domain's |A| (3.6); Delta_sa (3.5); pi step for the
    // chosen row (3.4); pi clamped at 0 (the thesis leaves a negative pi(k)
    // undefined; it is a probability weight); linear normalisation over the
    // candidates (3.3); then afterPolicyStep (PD-WoLF's slopes).
    void update(const CandidateSet& set, std::size_t chosen, double reward,
                double maxNextQ) override;

protected:
    PhcLearner(std::string algorithm, int labels, int variables, std::size_t actions,
               const LearnerParams& params);

    // delta for this step; muSum(k) = sum_a mu_k(s,a) over the candidates. Not
    // const: WoLF updates its average policy here, before comparing with it.
    virtual double selectRate(const CandidateSet& set, std::size_t chosen, const double* muSum);
    virtual void afterPolicyStep(const CandidateSet& set, std::size_t chosen, double bigDeltaSa) {
        (void)set;
        (void)chosen;
        (void)bigDeltaSa;
    }

private:
    // Fills mu_sum_ and returns the candidate with the highest Q (lowest on ties).
    std::size_t sumAndGreedy(const CandidateSet& set);

    // Per-step scratch, grown on demand, so update() does not allocate after warm-up.
    std::vector<double> mu_sum_;
    std::vector<double> small_deltas_;
};

// WoLF-PHC in the order of Table 2: pibar first takes a step toward the current pi
// (3.9), then delta_w if the current policy's expected value over the candidates
// beats the average policy's (3.10), else delta_l.
class WolfLearner : public PhcLearner {
public:
    WolfLearner(int labels, int variables, std::size_t actions, const LearnerParams& params)
        : PhcLearner("wolf", labels, variables, actions, params) {}

protected:
    double selectRate(const CandidateSet& set, std::size_t chosen, const double* muSum) override;
};

// PD-WoLF with the slopes Delta(k,a), Delta^2(k,a) kept per fuzzy state k and domain
// action a (the candidate's action id), saved with the vectors. How the thesis's
// per-(s,a) equations are read for a spread mu:
//  - update (3.12), for the chosen a only: the thesis's new slope
//    d = sum_k (Delta_sa / K) mu_k(s,a) is taken by every fuzzy state in proportion
//    to its membership, as q is in (2.6) with rate 1:
//      Delta^2(k,a) += mu_k(s,a) ((d - Delta(k,a)) - Delta^2(k,a))
//      Delta(k,a)   += mu_k(s,a) (d - Delta(k,a))
//    so a state with mu_k = 1 gets exactly (3.12) and one with mu_k = 0 keeps its
//    values (mu_k <= 1, so each is a convex blend).
//  - rate (3.13) for the chosen a: the slopes at s are read as Q is in (2.5),
//    Delta(s,a) = sum_k Delta(k,a) mu_k(s,a) and likewise Delta^2(s,a); delta_w if
//    their product is negative, else delta_l. The rate thus uses the values left by
//    earlier steps of the same action in the states it is in now.
class PdWolfLearner : public PhcLearner {
public:
    PdWolfLearner(int labels, int variables, std::size_t actions, const LearnerParams& params)
        : PhcLearner("pdwolf", labels, variables, actions, params) {}

    // Delta(k,a) and Delta^2(k,a); std::out_of_range unless k < K and a < |A|.
    double slope(std::size_t k, std::size_t action) const;
    double slope2(std::size_t k, std::size_t action) const;

protected:
    double selectRate(const CandidateSet& set, std::size_t chosen, const double* muSum) override;
    void afterPolicyStep(const CandidateSet& set, std::size_t chosen, double bigDeltaSa) override;

private:
    std::size_t slopeIndex(std::size_t k, std::size_t action) const;
};

}  // namespace fuzzball::learning
