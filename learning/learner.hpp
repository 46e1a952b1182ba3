// The one interface every FSA learner (q, phc, wolf, pdwolf) offers to a decision
// module: decision values over the candidates of a decision, a choice, and a
// learning step after the chosen action's reward is known.
//
// Typical use, one decision per cycle:
//   space.fill(now, row, crisp) and now.setAction(row, id) for each candidate row
//   (id: which of the domain's |A| actions it is; the row index if not set)
//   a = learner.choose(now, rng);   ... act, observe reward ...
//   space.fill(next, ...);           learner.update(now, a, reward, learner.maxQ(next));
//   now.swap(next);
// At the end of an episode pass maxNextQ = 0.
#pragma once

#include <cstddef>
#include <random>
#include <string>
#include <vector>

#include "learning/activity_vectors.hpp"
#include "learning/candidate_set.hpp"
#include "learning/learner_params.hpp"

namespace fuzzball::learning {

class Learner {
public:
    // actions is |A| of the domain: the initial pi (3.2), delta / (|A| - 1) (3.6) and
    // the PD-WoLF slopes (K x |A|) use it; candidates' action ids must be below it.
    Learner(std::string algorithm, int labels, int variables, std::size_t actions,
            const LearnerParams& params);
    virtual ~Learner() = default;
    Learner(const Learner&) = default;
    Learner& operator=(const Learner&) = default;

    const std::string& algorithm() const { return vectors_.algorithm; }
    std::size_t stateCount() const { return k_; }
    const LearnerParams& params() const { return params_; }

    // Decision value of each candidate: Q(s,a) for q, Pi(s,a) (3.1) for the PHC
    // family. out must hold set.size() values.
    virtual void values(const CandidateSet& set, double* out) const = 0;

    // Index of the candidate to take: the highest decision value (lowest index on
    // ties), or for PHC with Selection::Sample a draw in proportion to
    // sum_k pi(k) mu_k(s,a). rng is used only when sampling.
    virtual std::size_t choose(const CandidateSet& set, std::mt19937_64& rng) const;

    // Q(s,a) (2.5) of one mu row, and max over the candidates (0 for an empty set).
    double qValue(const double* mu) const;
    double maxQ(const CandidateSet& set) const;

    // One learning step for candidate `chosen` of `set`: q update (2.4, 2.6) and, for
    // the PHC family, the policy step over the same candidates (3.3-3.13). Throws
    // std::out_of_range if chosen is not a row or a row's action id is not below |A|.
    // reward is added to totalReward. maxNextQ is max_a' Q(s',a') (0 if terminal).
    virtual void update(const CandidateSet& set, std::size_t chosen, double reward,
                        double maxNextQ) = 0;

    // The policy step delta used by the last update (delta for phc, delta_w or
    // delta_l for wolf / pdwolf); 0 for q and before the first update.
    double lastRate() const { return last_rate_; }

    const ActivityVectors& vectors() const { return vectors_; }
    // Replaces the vectors (e.g. loaded from a file). Throws std::invalid_argument if
    // the algorithm, labels, variables, lengths or PD-WoLF's |A| do not match this
    // learner. PD-WoLF vectors without slopes (a version-1 file) get zero slopes.
    void setVectors(ActivityVectors vectors);
    void resetTotalReward() { vectors_.totalReward = 0.0; }
    // Back to the initial values (3.2, 3.8), zero counters.
    virtual void reset();

protected:
    void checkSet(const CandidateSet& set, std::size_t chosen) const;
    void checkSlopes(ActivityVectors& v) const;

    ActivityVectors vectors_;
    LearnerParams params_;
    std::size_t k_;
    std::size_t actions_;
    double last_rate_ = 0.0;
};

// Initial pi(k) = labels / (|A| K)                                     (3.2)
double initialPolicy(int labels, std::size_t actions, std::size_t k);

}  // namespace fuzzball::learning
