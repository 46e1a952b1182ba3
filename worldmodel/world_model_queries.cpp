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
    InterceptTable table;
    if (!ball_.state().known) return table;
    const Vec2 bpos = ball_.state().pos, bvel = ball_.state().vel;
    auto radius = [&](const core::PlayerType& t, bool goalie) {
        const double kick = t.kickableArea(sp_);
        return goalie ? std::max(kick, sp_.catchable_area_l * t.catchable_area_l_stretch) : kick;
    };
    {
        InterceptQuery q;
        q.pos = self().pos;
        q.vel = self().vel;
        q.body_rad = self().body_rad;
        q.effort = self().effort;
        q.control_radius = radius(self_.type(), self().goalie);
        const InterceptResult r = interceptCycles(q, self_.type(), sp_, bpos, bvel, max_cycles);
        table.self_cycles = r.cycles;
        table.self_point = r.point;
    }
    for (const auto& p : players_.players()) {
        if (p.age_cycles > max_age || !p.side || !side_) continue;
        const core::PlayerType& t = playerType(std::max(p.type_id, 0));
        InterceptQuery q;
        q.pos = p.pos;
        q.vel = p.vel_known ? p.vel : Vec2::Zero();
        if (p.age_cycles <= 2) q.body_rad = p.body_rad;
        q.effort = t.effort_max;
        q.control_radius = radius(t, p.goalie);
        const int cycles = interceptCycles(q, t, sp_, bpos, bvel, max_cycles).cycles;
        const bool mate = *p.side == *side_;
        (mate ? table.teammates : table.opponents).push_back({&p, cycles});
        int& best = mate ? table.fastest_teammate_cycles : table.fastest_opponent_cycles;
        const PlayerState*& who = mate ? table.fastest_teammate : table.fastest_opponent;
        if (cycles >= 0 && (best < 0 || cycles < best)) {
            best = cycles;
            who = &p;
        }
    }
    return table;
}

}  // namespace fuzzball::wm
