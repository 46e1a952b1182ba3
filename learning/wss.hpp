// Weighted strategy sharing, "learning from all" (thesis 3.6): every agent's q-vector
// of an activity is replaced by the expertness-weighted mean of all agents' vectors.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "learning/vector_file.hpp"

namespace fuzzball::learning {

enum class WssWeighting {
    LearningFromAll,  // W_ij = e_j / sum_k e_k, e = |total_reward|   (3.16, 3.17)
    Equal,            // W_ij = 1 / n
};

struct WssInput {
    std::string file;  // for messages
    AgentVectors vectors;
};

struct WssActivityWeights {
    std::string activity;
    std::vector<double> expertness;  // per input, in input order
    std::vector<double> weights;     // per input; the same for every receiving agent i
    bool equalFallback = false;      // all expertness 0, so equal weights were used
};

struct WssResult {
    std::vector<AgentVectors> merged;  // per input, in input order
    std::vector<WssActivityWeights> activities;
    std::vector<std::string> notes;    // things the user should be told
};

// Inputs that cannot be merged (different activities, algorithm, labels, variables).
class WssError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// W_j = e_j / sum e (3.16); equal weights if the sum is 0 (sets *equalFallback).
std::vector<double> learningFromAllWeights(const std::vector<double>& expertness,
                                           bool* equalFallback);

// q_i_new = sum_j W_ij q_j (3.18) for every activity; with mergePi also pi (and pibar)
// by the same weights, each input first scaled to unit sum so no agent's policy
// dominates by its scale, the result scaled back to the weighted mean of the input
// sums (the learner's own normalisation over the next decision fixes the scale).
// total_reward is reset to 0; games, updates, team and unum are kept per agent.
// PD-WoLF's slopes describe the dynamics of the agent's own pi: they are kept when
// only q is merged and set to 0 (3.11) with mergePi, as the merged pi is a new
// policy. They are never averaged.
// Throws WssError naming the files that disagree.
WssResult mergeStrategies(const std::vector<WssInput>& inputs, WssWeighting weighting,
                          bool mergePi);

}  // namespace fuzzball::learning
