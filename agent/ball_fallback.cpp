// See ball_fallback.hpp.
#include "agent/ball_fallback.hpp"

namespace fuzzball::agent {

bool isPressed(const skills::WorldView& w, double pressed_m) {
    const wm::PlayerState* near = w.nearestOpponent(w.ball.pos);
    return near && (near->pos - w.ball.pos).norm() < pressed_m;
}

BallDecision clearDecision(const skills::WorldView& w) {
    BallDecision d;
    d.activity = Activity::Clear;
    d.target = w.ball.pos + core::Vec2(30.0, 0.0);
    return d;
}

BallDecision nothingSafeDecision(const skills::WorldView& w) {
    if (w.ball.pos.x() < 0.0) return clearDecision(w);
    BallDecision d;
    d.activity = Activity::Hold;
    d.target = skills::WorldView::theirGoal();
    return d;
}

}  // namespace fuzzball::agent
