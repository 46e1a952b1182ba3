// makeDecision: the one place that maps config/team.yaml's `decision:` to an implementation.
// Every name listed by decisionNames() resolves here.
#include "agent/baseline_decision.hpp"
#include "agent/decision.hpp"
#include "agent/learned/learned_factory.hpp"
#include "agent/team_config.hpp"

namespace fuzzball::agent {

std::string_view activityName(Activity a) {
    switch (a) {
        case Activity::Pass: return "pass";
        case Activity::Dribble: return "dribble";
        case Activity::Shoot: return "shoot";
        case Activity::Hold: return "hold";
        case Activity::Clear: return "clear";
    }
    return "?";
}

std::vector<std::string> decisionNames() { return {"baseline", "learned"}; }

core::Result<std::unique_ptr<Decision>> makeDecision(const std::string& name,
                                                     const TeamConfig& config, int unum) {
    (void)unum;
    if (name == "baseline") {
        std::unique_ptr<Decision> d = std::make_unique<BaselineDecision>(config.baseline);
        return d;
    }
    if (name == "learned") return makeLearnedDecision(config, unum);
    return core::makeError("unknown decision '" + name + "' (known: baseline, learned)");
}

}  // namespace fuzzball::agent
