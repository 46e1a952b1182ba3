// Shape rules of the vectors of each algorithm.
#include "learning/activity_vectors.hpp"

namespace fuzzball::learning {

bool isKnownAlgorithm(const std::string& a) {
    return a == "q" || a == "phc" || a == "wolf" || a == "pdwolf";
}

bool algorithmHasPi(const std::string& a) { return a == "phc" || a == "wolf" || a == "pdwolf"; }

bool algorithmHasPibar(const std::string& a) { return a == "wolf"; }

bool algorithmHasSlopes(const std::string& a) { return a == "pdwolf"; }

std::size_t fuzzyStateCount(int labels, int variables) {
    if (labels < 1 || variables < 1) return 0;
    std::size_t k = 1;
    for (int i = 0; i < variables; ++i) {
        k *= static_cast<std::size_t>(labels);
        if (k > (std::size_t{1} << 24)) return 0;
    }
    return k;
}

}  // namespace fuzzball::learning
