// Learners by name, as chosen in config: q, phc, wolf, pdwolf.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "learning/learner.hpp"

namespace fuzzball::learning {

// Every name makeLearner accepts, in a fixed order.
const std::vector<std::string>& learnerNames();

// Throws std::invalid_argument listing the known names if `name` is not one of them.
std::unique_ptr<Learner> makeLearner(const std::string& name, int labels, int variables,
                                     std::size_t actions, const LearnerParams& params = {});

}  // namespace fuzzball::learning
