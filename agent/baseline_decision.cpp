// See baseline_decision.hpp.
#include "agent/baseline_decision.hpp"

#include <cmath>

#include "skills/body_ball.hpp"
#include "skills/body_model.hpp"

namespace fuzzball::agent {

BallDecision BaselineDecision::decide(const DecisionContext& ctx) {
    const skills::WorldView& w = ctx.view;
    const core::Vec2 me = w.self.pos;
    const core::Vec2 goal = skills::WorldView::theirGoal();
    BallDecision d;

    const wm::PlayerState* near_opp = w.nearestOpponent(w.ball.pos);
    const double opp_dist = near_opp ? (near_opp->pos - w.ball.pos).norm() : 1e9;
    const bool pressed = opp_dist < p_.pressed_m;

    // 1. Shoot: close to the goal and a clear line to the best goal point.
    if ((goal - me).norm() < p_.shoot_distance_m) {
        const core::Vec2 point = skills::bestShootPoint(w);
        if (skills::lineIsClear(w, w.ball.pos, point, w.params().ball_speed_max)) {
            d.activity = Activity::Shoot;
            d.target = point;
            d.candidate = static_cast<int>(std::lround(point.y()));
            return d;
        }
    }

    // 2. Pass to the most forward open teammate.
    const wm::PlayerState* best = nullptr;
    for (const auto& t : w.teammates) {
        if (t.goalie || t.age_cycles > p_.max_teammate_age) continue;
        const double dist = (t.pos - me).norm();
        if (dist < p_.pass_min_m || dist > p_.pass_max_m) continue;
        if (t.pos.x() < me.x() - p_.pass_back_m) continue;
        const double v0 = std::min(w.params().ball_speed_max,
                                   skills::firstSpeedFor(dist, skills::kPassEndSpeed,
                                                         w.params().ball_decay));
        if (!skills::lineIsClear(w, w.ball.pos, t.pos, v0)) continue;
        if (!best || t.pos.x() > best->pos.x()) best = &t;
    }
    // Forward passes only win over a free dribble; a pressed player passes backward too.
    if (best && (best->pos.x() > me.x() || pressed)) {
        d.activity = Activity::Pass;
        d.target = best->pos;
        d.candidate = best->unum;
        return d;
    }

    // Guard: pressed in our own penalty area: clear.
    if (pressed && me.x() < p_.own_area_clear_x) {
        d.activity = Activity::Clear;
        d.target = me + core::Vec2(30.0, 0.0);
        return d;
    }

    // 3. Dribble toward the goal; when an opponent blocks the way, 45 degrees to the side
    // with more room.
    d.activity = Activity::Dribble;
    double dir = core::angleOf(goal - me);
    if (pressed && near_opp &&
        std::abs(core::normalizeAngle(core::angleOf(near_opp->pos - me) - dir)) < 0.6) {
        const double left = dir - core::kPi / 4, right = dir + core::kPi / 4;
        const int n_left = skills::opponentsInCone(w, me, me + core::polar(10.0, left), 0.4);
        const int n_right = skills::opponentsInCone(w, me, me + core::polar(10.0, right), 0.4);
        const bool room_left = std::abs((me + core::polar(10.0, left)).y()) < core::field::kHalfWidth - 2;
        const bool room_right = std::abs((me + core::polar(10.0, right)).y()) < core::field::kHalfWidth - 2;
        if (room_left && (!room_right || n_left <= n_right)) dir = left;
        else if (room_right) dir = right;
    }
    d.target = me + core::polar(10.0, dir);
    d.candidate = -1;
    return d;
}

}  // namespace fuzzball::agent
