// Validation and YAML loading of learner parameters.
#include "learning/learner_params.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <stdexcept>

namespace fuzzball::learning {

namespace {

void requireIn(const char* name, double v, double lo, bool loOpen, double hi, bool hiOpen) {
    const bool ok = std::isfinite(v) && (loOpen ? v > lo : v >= lo) && (hiOpen ? v < hi : v <= hi);
    if (!ok) {
        throw std::invalid_argument(std::string("learner parameter ") + name + " = " +
                                    std::to_string(v) + " is out of range " + (loOpen ? "(" : "[") +
                                    std::to_string(lo) + ", " + std::to_string(hi) +
                                    (hiOpen ? ")" : "]"));
    }
}

}  // namespace

void validate(const LearnerParams& p) {
    requireIn("alpha", p.alpha, 0.0, true, 1.0, false);
    requireIn("gamma", p.gamma, 0.0, false, 1.0, true);
    requireIn("delta", p.delta, 0.0, true, 1.0, false);
    requireIn("delta_w", p.deltaWin, 0.0, true, 1.0, false);
    requireIn("delta_l", p.deltaLose, 0.0, true, 1.0, false);
    if (!(p.deltaLose > p.deltaWin)) {
        throw std::invalid_argument("learner parameter delta_l must be greater than delta_w");
    }
    if (!std::isfinite(p.initialQ)) {
        throw std::invalid_argument("learner parameter initial_q must be finite");
    }
}

const char* selectionName(Selection s) { return s == Selection::Argmax ? "argmax" : "sample"; }

LearnerParams learnerParamsFromYaml(const YAML::Node& node, const std::string& source) {
    LearnerParams p;
    if (!node || node.IsNull()) return p;
    if (!node.IsMap()) throw std::runtime_error(source + ": learner parameters must be a map");
    for (const auto& kv : node) {
        const auto key = kv.first.as<std::string>();
        try {
            if (key == "alpha") p.alpha = kv.second.as<double>();
            else if (key == "gamma") p.gamma = kv.second.as<double>();
            else if (key == "delta") p.delta = kv.second.as<double>();
            else if (key == "delta_w") p.deltaWin = kv.second.as<double>();
            else if (key == "delta_l") p.deltaLose = kv.second.as<double>();
            else if (key == "initial_q") p.initialQ = kv.second.as<double>();
            else if (key == "selection") {
                const auto s = kv.second.as<std::string>();
                if (s == "argmax") p.selection = Selection::Argmax;
                else if (s == "sample") p.selection = Selection::Sample;
                else throw std::runtime_error("must be argmax or sample, not '" + s + "'");
            } else {
                throw std::runtime_error("unknown key");
            }
        } catch (const YAML::Exception& e) {
            throw std::runtime_error(source + ": field '" + key + "': " + e.what());
        } catch (const std::runtime_error& e) {
            throw std::runtime_error(source + ": field '" + key + "': " + e.what());
        }
    }
    try {
        validate(p);
    } catch (const std::invalid_argument& e) {
        throw std::runtime_error(source + ": " + e.what());
    }
    return p;
}

LearnerParams loadLearnerParams(const std::string& path) {
    YAML::Node root;
    try {
        root = YAML::LoadFile(path);
    } catch (const YAML::Exception& e) {
        throw std::runtime_error(path + ": " + e.what());
    }
    return learnerParamsFromYaml(root["learner"], path);
}

}  // namespace fuzzball::learning
