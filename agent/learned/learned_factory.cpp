// See learned_factory.hpp.
#include "agent/learned/learned_factory.hpp"

#include <filesystem>

#include "agent/learned/learned_decision.hpp"
#include "agent/learned/learning_config.hpp"
#include "agent/log.hpp"
#include "agent/team_config.hpp"

namespace fuzzball::agent {

core::Result<std::unique_ptr<Decision>> makeLearnedDecision(const TeamConfig& config, int unum) {
    const std::string path = learned::learningConfigPath(config.file);
    auto c = learned::loadLearningConfig(path);
    if (!c) return c.error();
    auto e = learned::applyEnvironment(*c);
    if (!e) return e.error();
    if (!config.learning_mode.empty()) e->learning = config.learning_mode == "on";
    if (!config.vectors_dir.empty()) {
        e->vectors_dir = std::filesystem::absolute(config.vectors_dir).lexically_normal().string();
    }
    e->team = config.baseline;
    auto d = learned::LearnedDecision::create(*e, unum);
    if (!d) return d.error();
    logger("agent")->debug("learned decision for {}: {} ({}), vectors {}", unum, e->algorithm,
                           e->learning ? "learning" : "frozen",
                           (*d)->vectorPath().empty() ? "not saved" : (*d)->vectorPath());
    std::unique_ptr<Decision> out = std::move(*d);
    return out;
}

}  // namespace fuzzball::agent
