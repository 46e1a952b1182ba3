// Parameters shared by the FSA learners, with the thesis's values as defaults
// (section 4.1) and loading from YAML (config/learning_defaults.yaml).
#pragma once

#include <string>

namespace YAML {
class Node;
}

namespace fuzzball::learning {

// How a PHC learner turns decision values into an action.
enum class Selection {
    Argmax,  // highest Pi(s,a) (the thesis)
    Sample,  // sample in proportion to sum_k pi(k) mu_k(s,a) (as in the thesis's Table 1)
};

struct LearnerParams {
    double alpha = 0.1;       // q learning rate (2.6)
    double gamma = 0.3;       // discount (2.4)
    double delta = 0.5;       // PHC policy step (3.6)
    double deltaWin = 0.2;    // WoLF / PD-WoLF step when winning (3.10, 3.13)
    double deltaLose = 0.8;   // ... when losing; must exceed deltaWin
    double initialQ = 20.0;   // q(k) at the start (3.2)
    Selection selection = Selection::Argmax;
};

// Throws std::invalid_argument naming the parameter if a value is out of range.
void validate(const LearnerParams& params);

// Reads the keys alpha, gamma, delta, delta_w, delta_l, initial_q, selection (each
// optional; missing keys keep the defaults). Throws std::runtime_error naming
// `source` and the key on a bad value or an unknown key.
LearnerParams learnerParamsFromYaml(const YAML::Node& node, const std::string& source);
LearnerParams loadLearnerParams(const std::string& path);

const char* selectionName(Selection s);

}  // namespace fuzzball::learning
