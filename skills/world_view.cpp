// See world_view.hpp.
#include "skills/world_view.hpp"

namespace fuzzball::skills {

namespace {
const wm::PlayerState* nearest(const std::vector<wm::PlayerState>& ps, const Vec2& p) {
    const wm::PlayerState* best = nullptr;
    double best_d = 1e9;
    for (const auto& q : ps) {
        const double d = (q.pos - p).squaredNorm();
        if (d < best_d) {
            best_d = d;
            best = &q;
        }
    }
    return best;
}
}  // namespace

const wm::PlayerState* WorldView::nearestOpponent(const Vec2& p) const {
    return nearest(opponents, p);
}
const wm::PlayerState* WorldView::nearestTeammate(const Vec2& p) const {
    return nearest(teammates, p);
}
const wm::PlayerState* WorldView::opponentGoalie() const {
    for (const auto& q : opponents)
        if (q.goalie) return &q;
    return nullptr;
}

}  // namespace fuzzball::skills
