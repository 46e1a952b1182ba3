// makeLearnedDecision: the "learned" entry of makeDecision (agent/decision_factory.cpp).
// Finds learning.yaml (FUZZBALL_LEARNING_CONFIG, else next to the team configuration),
// applies the environment overrides (fuzzball-player --learning / --vectors set them) and
// loads the player's vectors.
#pragma once

#include <memory>

#include "agent/decision.hpp"
#include "core/result.hpp"

namespace fuzzball::agent {

struct TeamConfig;

core::Result<std::unique_ptr<Decision>> makeLearnedDecision(const TeamConfig& config, int unum);

}  // namespace fuzzball::agent
