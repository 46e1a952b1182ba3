// Intercept estimates: the fewest cycles in which a player can have the ball within its
// kickable (or, for a goalie, catchable) distance, for a ball rolling with ball_decay and a
// player dashing at full power with its type's acceleration, speed limit and decay after
// turning toward the meeting point (one turn when its body is known to point elsewhere).
#pragma once

#include <optional>

#include "core/params.hpp"
#include "worldmodel/world_state.hpp"

namespace fuzzball::wm {

struct InterceptQuery {
    Vec2 pos = Vec2::Zero();
    Vec2 vel = Vec2::Zero();
    std::optional<double> body_rad;  // unknown for most other players: no turn counted
    double effort = 1.0;
    double control_radius = 1.085;   // kickable area (or catchable area for a goalie)
};

struct InterceptResult {
    int cycles = -1;  // -1: not within max_cycles
    Vec2 point = Vec2::Zero();
};

// Cycles for a player of `type` to reach the ball starting at (ball_pos, ball_vel).
InterceptResult interceptCycles(const InterceptQuery& q, const core::PlayerType& type,
                                const core::ServerParams& sp, const Vec2& ball_pos,
                                const Vec2& ball_vel, int max_cycles = 100);

// Cycles for a player to meet something moving from `start` by `vel` every cycle, without
// decay: a dribbler running with the ball. The point is where the two meet.
InterceptResult interceptPath(const InterceptQuery& q, const core::PlayerType& type,
                              const core::ServerParams& sp, const Vec2& start, const Vec2& vel,
                              int max_cycles);

// Distance a player covers in n cycles of full dashes from `speed0` along its direction.
double dashDistance(const core::PlayerType& type, const core::ServerParams& sp, double effort,
                    double speed0, int n);

}  // namespace fuzzball::wm
