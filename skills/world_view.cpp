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

const core::PlayerType& WorldView::typeOf(int type_id) const {
    if (!player_types || player_types->empty()) return *self_type;
    if (type_id < 0 && unknown_type) return *unknown_type;
    const size_t id = type_id >= 0 ? static_cast<size_t>(type_id) : 0;
    return id < player_types->size() ? (*player_types)[id] : (*player_types)[0];
}

wm::InterceptTable WorldView::interceptsFor(const Vec2& pos, const Vec2& vel, bool with_self) const {
    wm::InterceptInputs in;
    in.sp = sp;
    in.ball_pos = pos;
    in.ball_vel = vel;
    if (with_self) {
        in.self = &self;
        in.self_type = self_type;
    }
    in.teammates = &teammates;
    in.opponents = &opponents;
    in.opponent_reach_per_age_m = opponent_reach_per_age_m;
    in.type_of = [this](int id) -> const core::PlayerType& { return typeOf(id); };
    return wm::buildInterceptTable(in);
}

const wm::InterceptTable& WorldView::intercepts() const {
    return intercept_cache.get([this] {
        if (!ball.known) return wm::InterceptTable{};
        return interceptsFor(ball.pos, ball.vel, true);
    });
}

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
