// See type_assignment.hpp.
#include "coach/type_assignment.hpp"

#include <algorithm>

#include "coach/type_metrics.hpp"

namespace fuzzball::coach {

std::string_view coachRoleName(CoachRole r) {
    switch (r) {
        case CoachRole::Goalie: return "goalie";
        case CoachRole::Forward: return "forward";
        case CoachRole::Wide: return "wide";
        case CoachRole::Midfielder: return "midfielder";
        case CoachRole::Defender: return "defender";
    }
    return "?";
}

namespace {

// value rescaled to 0..1 over [lo, hi]; all types equal: 0 (the metric decides nothing).
double rescale(double value, double lo, double hi) { return hi - lo < 1e-12 ? 0.0 : (value - lo) / (hi - lo); }

// Unums of the request ordered by pick order, then by number; the goalie first.
std::vector<int> pickSequence(const AssignmentRequest& req, const AssignmentParams& p) {
    std::vector<int> order;
    for (const auto& [unum, role] : req.players)
        if (role == CoachRole::Goalie) order.push_back(unum);
    for (CoachRole role : p.pick_order)
        for (const auto& [unum, r] : req.players)
            if (r == role) order.push_back(unum);
    return order;
}

}  // namespace

std::vector<double> rateTypes(const std::vector<core::PlayerType>& types, const RoleWeights& w,
                              const core::ServerParams& sp) {
    std::vector<TypeMetrics> m;
    for (const core::PlayerType& t : types) m.push_back(typeMetrics(t, sp));
    const auto range = [&](double TypeMetrics::*field) {
        double lo = 1e300, hi = -1e300;
        for (const TypeMetrics& x : m) lo = std::min(lo, x.*field), hi = std::max(hi, x.*field);
        return std::make_pair(lo, hi);
    };
    const auto [speed_lo, speed_hi] = range(&TypeMetrics::speed);
    const auto [stamina_lo, stamina_hi] = range(&TypeMetrics::stamina);
    const auto [kick_lo, kick_hi] = range(&TypeMetrics::kick);
    std::vector<double> score;
    for (const TypeMetrics& x : m) {
        score.push_back(w.speed * rescale(x.speed, speed_lo, speed_hi) +
                        w.stamina * rescale(x.stamina, stamina_lo, stamina_hi) +
                        w.kick * rescale(x.kick, kick_lo, kick_hi));
    }
    return score;
}

std::vector<TypeChange> assignTypes(const AssignmentRequest& req, const AssignmentParams& p,
                                    const core::ServerParams& sp) {
    const int n = static_cast<int>(req.types.size());
    std::vector<int> left(n, std::max(0, req.pt_max));
    for (const auto& [type, count] : req.taken)
        if (type >= 0 && type < n) left[type] = std::max(0, left[type] - count);
    const bool reserve_default = p.goalie_keeps_default && n > 0 &&
        std::any_of(req.players.begin(), req.players.end(),
                    [](const auto& e) { return e.second == CoachRole::Goalie; });
    std::map<CoachRole, std::vector<double>> ratings;
    for (const auto& [role, w] : p.weights) ratings[role] = rateTypes(req.types, w, sp);

    std::vector<TypeChange> changes;
    int budget = req.max_changes;
    for (int unum : pickSequence(req, p)) {
        const CoachRole role = req.players.at(unum);
        int best = -1;
        double best_score = 0.0;
        if (role == CoachRole::Goalie && p.goalie_keeps_default) {
            if (left[0] > 0) best = 0;
        } else if (ratings.count(role)) {
            for (int t = 0; t < n; ++t) {
                if (left[t] <= 0 || (t == 0 && reserve_default)) continue;
                if (best < 0 || ratings[role][t] > best_score) best = t, best_score = ratings[role][t];
            }
        }
        if (best < 0) continue;  // nothing left for him: he keeps his type
        const auto cur = req.current.find(unum);
        if (cur != req.current.end() && cur->second == best) {
            --left[best];  // his type already: no change needed, but the slot is his
            continue;
        }
        if (budget == 0) break;
        --left[best];
        if (budget > 0) --budget;
        changes.push_back({unum, best, role, best_score});
    }
    return changes;
}

}  // namespace fuzzball::coach
