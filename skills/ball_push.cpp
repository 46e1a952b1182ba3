// See ball_push.hpp.
#include "skills/ball_push.hpp"

#include <cmath>

#include "core/field.hpp"

namespace fuzzball::skills {

PushJudgement judgePush(const WorldView& w, const Vec2& ball_vel) {
    PushJudgement j;
    j.rest = w.ball.pos + ball_vel / (1.0 - w.params().ball_decay);
    double x = j.rest.x();
    if (std::abs(j.rest.y()) > core::field::kHalfWidth) x -= 0.5 * std::abs(j.rest.x() - w.ball.pos.x());
    // The table starts after the push: the ball has left the feet it was at.
    const wm::InterceptTable t =
        w.interceptsFor(w.ball.pos + ball_vel, ball_vel * w.params().ball_decay, false);
    j.ours = t.teammateCycles() + 1 < t.opponentCycles();
    j.value = (j.ours ? 1000.0 : 0.0) + x;
    return j;
}

}  // namespace fuzzball::skills
