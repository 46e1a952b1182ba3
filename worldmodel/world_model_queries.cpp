// WorldModel's derived quantities: offside lines, ball control, intercept table.
#include <algorithm>
#include <cmath>
#include <functional>

#include "worldmodel/world_model.hpp"

namespace fuzzball::wm {

namespace {

// Second-largest of xs (our frame) with a goalie on the goal line if none of them is one.
double secondLast(std::vector<double> xs, bool goalie_known) {
    if (!goalie_known) xs.push_back(core::field::kHalfLength);
    std::sort(xs.begin(), xs.end(), std::greater<double>());
    return xs.size() >= 2 ? xs[1] : 0.0;
}

}  // namespace

double WorldModel::offsideLineX(int max_age) const {
    std::vector<double> xs;
    bool goalie = false;
    for (const PlayerState* p : opponents(max_age)) {
        xs.push_back(toOurFrame(p->pos).x());
        goalie = goalie || p->goalie;
    }
    double line = secondLast(std::move(xs), goalie);
    if (ball_.state().known) line = std::max(line, toOurFrame(ball_.state().pos).x());
    return attackSign() * std::max(line, 0.0);
}

double WorldModel::defenseLineX(int max_age) const {
    // The opponents attack toward -x in our frame: mirror once more.
    std::vector<double> xs;
    bool goalie = self_.state().goalie;
    xs.push_back(-toOurFrame(self().pos).x());
    for (const PlayerState* p : teammates(max_age)) {
        xs.push_back(-toOurFrame(p->pos).x());
        goalie = goalie || p->goalie;
    }
    double line = secondLast(std::move(xs), goalie);
    if (ball_.state().known) line = std::max(line, -toOurFrame(ball_.state().pos).x());
    return -attackSign() * std::max(line, 0.0);
}

BallControl WorldModel::ballControl(int max_age) const {
    BallControl c;
    if (!ball_.state().known) return c;
    const Vec2 ball = ball_.state().pos;
    c.who = BallControl::Who::Self;
    c.dist_m = (ball - self().pos).norm();
    c.kickable = ballKickable();
    for (const auto& p : players_.players()) {
        if (p.age_cycles > max_age || !p.side || !side_) continue;
        const double d = (ball - p.pos).norm();
        if (d >= c.dist_m) continue;
        c.dist_m = d;
        c.player = &p;
        c.who = *p.side == *side_ ? BallControl::Who::Teammate : BallControl::Who::Opponent;
        c.kickable = d <= playerType(std::max(p.type_id, 0)).kickableArea(sp_);
    }
    return c;
}

InterceptTable WorldModel::intercepts(int max_cycles, int max_age) const {
    if (!ball_.state().known || !side_) return {};
    std::vector<PlayerState> mates, opps;
    for (const auto& p : players_.players()) {
        if (p.age_cycles > max_age || !p.side) continue;
        (*p.side == *side_ ? mates : opps).push_back(p);
    }
    InterceptInputs in;
    in.sp = &sp_;
    in.ball_pos = ball_.state().pos;
    in.ball_vel = ball_.state().vel;
    in.self = &self();
    in.self_type = &self_.type();
    in.teammates = &mates;
    in.opponents = &opps;
    in.type_of = [this](int id) -> const core::PlayerType& { return playerType(std::max(id, 0)); };
    in.own_reach_margin_m = 0.0;
    in.max_cycles = max_cycles;
    return buildInterceptTable(in);
}

}  // namespace fuzzball::wm
