// What one learner knows about one activity: the q-vector, the policy vectors and
// the bookkeeping saved with them (the `activities.<name>` record of a vector file).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace fuzzball::learning {

struct ActivityVectors {
    std::string algorithm;       // q | phc | wolf | pdwolf
    int labels = 0;
    int variables = 0;
    double totalReward = 0.0;    // algebraic sum of reinforcement signals (WSS expertness)
    std::int64_t updates = 0;    // learning steps taken (C of eq. 3.9 for WoLF)
    std::vector<double> q;
    std::vector<double> pi;      // empty for q
    std::vector<double> pibar;   // wolf only
    // PD-WoLF only: the slopes Delta(k,a) and Delta^2(k,a) (3.11-3.13), |A| rows of K,
    // row a at [a K, (a + 1) K). actions is that |A|; 0 with both empty means "not
    // recorded" (a version-1 file): the learner then starts them at 0 (3.11).
    std::size_t actions = 0;
    std::vector<double> slope;
    std::vector<double> slope2;

    bool operator==(const ActivityVectors& o) const {
        return algorithm == o.algorithm && labels == o.labels && variables == o.variables &&
               totalReward == o.totalReward && updates == o.updates && q == o.q && pi == o.pi &&
               pibar == o.pibar && actions == o.actions && slope == o.slope &&
               slope2 == o.slope2;
    }
    bool operator!=(const ActivityVectors& o) const { return !(*this == o); }
};

// Which vectors an algorithm carries; false for unknown names.
bool algorithmHasPi(const std::string& algorithm);
bool algorithmHasPibar(const std::string& algorithm);
bool algorithmHasSlopes(const std::string& algorithm);
bool isKnownAlgorithm(const std::string& algorithm);

// labels^variables, or 0 if it would exceed 2^24 or the inputs are not positive.
std::size_t fuzzyStateCount(int labels, int variables);

}  // namespace fuzzball::learning
