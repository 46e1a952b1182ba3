// Learning-from-all weights and the merge of q (and optionally pi) vectors.
#include "learning/wss.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace fuzzball::learning {

namespace {

std::string activityList(const AgentVectors& v) {
    std::string s;
    for (const auto& kv : v.activities) s += (s.empty() ? "" : ", ") + kv.first;
    return s.empty() ? "(none)" : s;
}

void checkCompatible(const std::vector<WssInput>& inputs) {
    const WssInput& first = inputs.front();
    for (std::size_t j = 1; j < inputs.size(); ++j) {
        const WssInput& other = inputs[j];
        if (activityList(other.vectors) != activityList(first.vectors)) {
            throw WssError("inputs disagree on activities: " + first.file + " has " +
                           activityList(first.vectors) + ", " + other.file + " has " +
                           activityList(other.vectors));
        }
        for (const auto& [name, a] : first.vectors.activities) {
            const ActivityVectors& b = other.vectors.activities.at(name);
            const auto describe = [](const ActivityVectors& x) {
                return x.algorithm + " with " + std::to_string(x.labels) + " labels and " +
                       std::to_string(x.variables) + " variables";
            };
            if (a.algorithm != b.algorithm || a.labels != b.labels || a.variables != b.variables) {
                throw WssError("inputs disagree on activity '" + name + "': " + first.file +
                               " has " + describe(a) + ", " + other.file + " has " + describe(b));
            }
        }
    }
}

// sum_j W_j v_j, each v_j scaled to unit sum first; result scaled to sum_j W_j |v_j|.
std::vector<double> mergeShape(const std::vector<const std::vector<double>*>& vs,
                               const std::vector<double>& w) {
    const std::size_t k = vs.front()->size();
    std::vector<double> out(k, 0.0);
    double scale = 0.0;
    for (std::size_t j = 0; j < vs.size(); ++j) {
        const double sum = std::accumulate(vs[j]->begin(), vs[j]->end(), 0.0);
        if (!(sum > 0.0)) continue;  // an all-zero policy carries no shape
        scale += w[j] * sum;
        for (std::size_t i = 0; i < k; ++i) out[i] += w[j] * (*vs[j])[i] / sum;
    }
    const double total = std::accumulate(out.begin(), out.end(), 0.0);
    if (total > 0.0) {
        for (double& x : out) x *= scale / total;
    }
    return out;
}

}  // namespace

std::vector<double> learningFromAllWeights(const std::vector<double>& expertness,
                                           bool* equalFallback) {
    const double total = std::accumulate(expertness.begin(), expertness.end(), 0.0);
    std::vector<double> w(expertness.size());
    const bool equal = !(total > 0.0);
    for (std::size_t j = 0; j < w.size(); ++j) {
        w[j] = equal ? 1.0 / static_cast<double>(w.size()) : expertness[j] / total;
    }
    if (equalFallback) *equalFallback = equal;
    return w;
}

WssResult mergeStrategies(const std::vector<WssInput>& inputs, WssWeighting weighting,
                          bool mergePi) {
    if (inputs.empty()) throw WssError("no input vector files");
    checkCompatible(inputs);
    WssResult result;
    for (const auto& in : inputs) result.merged.push_back(in.vectors);

    for (const auto& [name, proto] : inputs.front().vectors.activities) {
        WssActivityWeights aw;
        aw.activity = name;
        for (const auto& in : inputs) {
            aw.expertness.push_back(std::fabs(in.vectors.activities.at(name).totalReward));
        }
        if (weighting == WssWeighting::Equal) {
            aw.weights.assign(inputs.size(), 1.0 / static_cast<double>(inputs.size()));
        } else {
            aw.weights = learningFromAllWeights(aw.expertness, &aw.equalFallback);
            if (aw.equalFallback) {
                result.notes.push_back("activity '" + name +
                                       "': every expertness |total_reward| is 0, using equal "
                                       "weights");
            }
        }

        const std::size_t k = proto.q.size();
        std::vector<double> q(k, 0.0);
        for (std::size_t j = 0; j < inputs.size(); ++j) {
            const auto& qj = inputs[j].vectors.activities.at(name).q;
            for (std::size_t i = 0; i < k; ++i) q[i] += aw.weights[j] * qj[i];
        }
        std::vector<double> pi, pibar;
        if (mergePi && algorithmHasPi(proto.algorithm)) {
            std::vector<const std::vector<double>*> pis, pibars;
            for (const auto& in : inputs) {
                pis.push_back(&in.vectors.activities.at(name).pi);
                pibars.push_back(&in.vectors.activities.at(name).pibar);
            }
            pi = mergeShape(pis, aw.weights);
            if (algorithmHasPibar(proto.algorithm)) pibar = mergeShape(pibars, aw.weights);
        }
        for (auto& agent : result.merged) {
            ActivityVectors& a = agent.activities.at(name);
            a.q = q;
            a.totalReward = 0.0;
            if (!pi.empty()) a.pi = pi;
            if (!pibar.empty()) a.pibar = pibar;
            // The slopes record how this agent's own pi moved; a merged pi has no
            // such history, so it starts afresh as a new policy does (3.11).
            if (!pi.empty()) {
                std::fill(a.slope.begin(), a.slope.end(), 0.0);
                std::fill(a.slope2.begin(), a.slope2.end(), 0.0);
            }
        }
        result.activities.push_back(std::move(aw));
    }
    return result;
}

}  // namespace fuzzball::learning
