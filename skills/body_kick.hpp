// Body_KickToPoint: sends the ball toward a point with a wanted first speed, in one kick when
// the kick power rate allows it and otherwise in two or three kicks that first move the ball
// inside the kickable area to where the rate is better. Every intermediate position keeps the
// ball clear of the kicker's own body (no self-collision) and inside the kickable area.
// Replanned every cycle, so kick noise is corrected on the way.
#pragma once

#include <optional>

#include "skills/commands.hpp"
#include "skills/world_view.hpp"

namespace fuzzball::skills {

struct KickPlan {
    BodyCommand command;          // this cycle's kick
    int steps = 1;                // kicks in the plan (1: this kick sends the ball)
    double first_speed = 0.0;     // speed of the ball after the last kick of the plan
    bool full_speed = false;      // the wanted first speed is reached
    Vec2 next_ball{0.0, 0.0};     // predicted ball position after this kick's step
};

struct KickOptions {
    int max_steps = 3;
    // Accept a plan that reaches this fraction of the wanted speed when no plan reaches it all.
    double min_speed_fraction = 0.0;
};

// Plans a kick giving the ball `first_speed` (capped at ball_speed_max) toward `target`.
// Nothing if the ball is not kickable.
std::optional<KickPlan> planKick(const WorldView& w, const Vec2& target, double first_speed,
                                 const KickOptions& opt = {});

// Kick so the ball arrives at `target` with `end_speed`: first speed dist (1 - decay) + end.
std::optional<KickPlan> kickToPoint(const WorldView& w, const Vec2& target, double end_speed,
                                    const KickOptions& opt = {});

// The largest first speed one kick can give toward `target` right now.
double oneKickMaxSpeed(const WorldView& w, const Vec2& target);

}  // namespace fuzzball::skills
