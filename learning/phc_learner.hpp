// Policy hill climbing with fuzzy state aggregation (thesis 3.1) and its two
// variable-rate variants, WoLF-PHC (3.2) and PD-WoLF (3.3). They differ only in how
// the policy step delta is picked, so the variants override one hook.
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
    // (selectRate); delta_sa of every candidate with the current pi (3.6); Delta_sa
    // (3.5); pi step for the chosen row (3.4); pi clamped at 0 (the thesis leaves a
    // negative pi(k) undefined; it is a probability weight); linear normalisation
    // over the candidates (3.3); then afterPolicyStep (WoLF / PD-WoLF bookkeeping).
    void update(const CandidateSet& set, std::size_t chosen, double reward,
                double maxNextQ) override;

protected:
    PhcLearner(std::string algorithm, int labels, int variables, std::size_t actions,
               const LearnerParams& params);

    // delta for this step; muSum(k) = sum_a mu_k(s,a) over the candidates.
    virtual double selectRate(const CandidateSet& set, std::size_t chosen,
                              const double* muSum) const;
    virtual void afterPolicyStep(const CandidateSet& set, std::size_t chosen, double bigDeltaSa) {
        (void)set;
        (void)chosen;
        (void)bigDeltaSa;
    }

private:
    // Per-step scratch, grown on demand, so update() does not allocate after warm-up.
    std::vector<double> mu_sum_;
    std::vector<double> small_deltas_;
};

// WoLF-PHC: delta_w while the current policy's expected value over the candidates
// beats the average policy's (3.10), else delta_l; pibar tracks pi (3.9).
class WolfLearner : public PhcLearner {
public:
    WolfLearner(int labels, int variables, std::size_t actions, const LearnerParams& params)
        : PhcLearner("wolf", labels, variables, actions, params) {}

protected:
    double selectRate(const CandidateSet& set, std::size_t chosen,
                      const double* muSum) const override;
    void afterPolicyStep(const CandidateSet& set, std::size_t chosen, double bigDeltaSa) override;
};

// PD-WoLF: per action, Delta = last policy change of that action and Delta2 its
// change; delta_w when Delta * Delta2 < 0 (3.13), else delta_l. The rate of a step
// uses the values left by the previous step of the same action. Delta and Delta2
// are transient (not saved; they restart at 0).
class PdWolfLearner : public PhcLearner {
public:
    PdWolfLearner(int labels, int variables, std::size_t actions, const LearnerParams& params)
        : PhcLearner("pdwolf", labels, variables, actions, params) {}

    void reset() override;
    double policyChange(std::size_t action) const;        // Delta(s,a)
    double policyChangeDelta(std::size_t action) const;   // Delta2(s,a)

protected:
    double selectRate(const CandidateSet& set, std::size_t chosen,
                      const double* muSum) const override;
    void afterPolicyStep(const CandidateSet& set, std::size_t chosen, double bigDeltaSa) override;
    void onVectorsReplaced() override { resetSlopes(); }

private:
    void resetSlopes() {
        change_.clear();
        change2_.clear();
    }
    std::vector<double> change_;
    std::vector<double> change2_;
};

}  // namespace fuzzball::learning
