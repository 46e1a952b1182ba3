// Body_Intercept: the earliest point on the ball's predicted path the player can reach, and
// the command that goes there. The same estimate ranks teammates and opponents (who gets to
// the ball first), with a simpler reach model for players whose body direction is unknown.
#pragma once

#include <optional>

#include "skills/commands.hpp"
#include "skills/world_view.hpp"

namespace fuzzball::skills {

struct InterceptPlan {
    int cycles = 1000;  // cycles until the ball is within reach (1000: not within the horizon)
    Vec2 point{0.0, 0.0};  // ball position then
    bool reachable = false;
};

constexpr int kInterceptHorizon = 60;

// Self: the full model (turns, dash acceleration, current velocity and body direction).
InterceptPlan selfIntercept(const WorldView& w, int horizon = kInterceptHorizon);
// Another player at pos (default type): the simple reach model.
InterceptPlan playerIntercept(const WorldView& w, const Vec2& pos, int horizon = kInterceptHorizon);

// The command for this cycle: go to the interception point (turn or dash), or, once the ball
// will be kickable next cycle without moving, nothing (wait).
std::optional<BodyCommand> interceptCommand(const WorldView& w, int horizon = kInterceptHorizon);

}  // namespace fuzzball::skills
