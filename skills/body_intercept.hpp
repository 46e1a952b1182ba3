// Body_Intercept: the earliest point on the ball's predicted path the player can reach (the
// view's intercept table, which ranks teammates and opponents with the same model), and the
// command that goes there.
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

// Self, from the view's intercept table.
InterceptPlan selfIntercept(const WorldView& w);

// The command for this cycle: go to the interception point (turn or dash), or, once the ball
// will be kickable next cycle without moving, face it (wait). The dash power keeps the
// stamina above `stamina_reserve` (the default: just above the recovery threshold, 2400).
constexpr double kChaseStaminaReserve = 2600.0;
std::optional<BodyCommand> interceptCommand(const WorldView& w,
                                            double stamina_reserve = kChaseStaminaReserve);

}  // namespace fuzzball::skills
