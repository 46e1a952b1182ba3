// The explicit table of learners (no self-registration, so none can go missing).
#include "learning/learner_factory.hpp"

#include <stdexcept>

#include "learning/phc_learner.hpp"
#include "learning/q_learner.hpp"

namespace fuzzball::learning {

const std::vector<std::string>& learnerNames() {
    static const std::vector<std::string> names{"q", "phc", "wolf", "pdwolf"};
    return names;
}

std::unique_ptr<Learner> makeLearner(const std::string& name, int labels, int variables,
                                     std::size_t actions, const LearnerParams& params) {
    if (name == "q") return std::make_unique<QLearner>(labels, variables, actions, params);
    if (name == "phc") return std::make_unique<PhcLearner>(labels, variables, actions, params);
    if (name == "wolf") return std::make_unique<WolfLearner>(labels, variables, actions, params);
    if (name == "pdwolf") {
        return std::make_unique<PdWolfLearner>(labels, variables, actions, params);
    }
    std::string known;
    for (const auto& n : learnerNames()) known += (known.empty() ? "" : ", ") + n;
    throw std::invalid_argument("unknown learner '" + name + "' (known: " + known + ")");
}

}  // namespace fuzzball::learning
