// See baseline_decision.hpp.
#include "agent/baseline_decision.hpp"

#include "agent/ball_fallback.hpp"

#include <cmath>

namespace fuzzball::agent {

namespace {

BallDecision passDecision(const skills::PassOption& p) {
    BallDecision d;
    d.activity = Activity::Pass;
    d.target = p.target;
    d.candidate = p.unum;
    d.end_speed = p.end_speed;
    return d;
}

}  // namespace

BallDecision BaselineDecision::decide(const DecisionContext& ctx) {
    const skills::WorldView& w = ctx.view;
    const core::Vec2 me = w.self.pos;
    const skills::OptionParams& o = p_.options;
    BallDecision d;
    const bool pressed = isPressed(w, p_.pressed_m);

    // 1. Shoot at the goal point the opponents (their goalie above all) reach last.
    if ((skills::WorldView::theirGoal() - me).norm() < p_.shoot_distance_m) {
        if (const auto shot = skills::bestShot(w, o)) {
            d.activity = Activity::Shoot;
            d.target = shot->point;
            d.candidate = static_cast<int>(std::lround(shot->point.y()));
            return d;
        }
    }
    // 2. A safe forward pass that gains ground (any safe pass when pressed).
    if (const auto pass = skills::bestPass(w, o, !pressed)) {
        if (pressed || pass->target.x() > me.x() + p_.pass_gain_m) return passDecision(*pass);
    }
    // 3. Pressed in our third with no safe pass: clear.
    if (pressed && me.x() < p_.own_area_clear_x) return clearDecision(w);
    // 4. Dribble where the dribbler keeps the ball.
    if (const auto drib = skills::bestDribble(w, o)) {
        d.activity = Activity::Dribble;
        d.target = me + core::polar(10.0, drib->dir_rad);
        return d;
    }
    // 5. Nothing safe: clear from our half, else keep the ball away from the opponent.
    return nothingSafeDecision(w);
}

}  // namespace fuzzball::agent
