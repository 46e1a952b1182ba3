// The physical state of the ball and of one player, as rcssserver keeps it. Plain data:
// the physics functions (physics.hpp) change it; the server's world owns it.
#pragma once

#include <cstdint>

#include "core/geometry.hpp"
#include "core/messages/common.hpp"
#include "core/params.hpp"

namespace fuzzball::server {

using core::Vec2;
// Sides are core's: Left, Right, and Neutral for "neither" (sign() and opposite() beside it).
using Side = core::msg::Side;

struct BallBody {
    Vec2 pos{0.0, 0.0};
    Vec2 vel{0.0, 0.0};
    Vec2 accel{0.0, 0.0};  // accumulated this cycle (several kickers add up), cleared by move
};

// A dash command waiting for the next simulation step (bipedal model, reference 3.3).
struct LegCommand {
    bool active = false;
    double power = 0.0;    // already clamped to [min_dash_power, max_dash_power]
    double dir_deg = 0.0;  // already clamped to [-180, 180] and rounded to dash_angle_step
};

struct PlayerBody {
    const core::PlayerType* type = nullptr;  // never null once the player is on the field
    Side side = Side::Left;

    Vec2 pos{0.0, 0.0};
    Vec2 vel{0.0, 0.0};
    Vec2 accel{0.0, 0.0};

    // Committed angles (radians); the neck is relative to the body, in [-pi/2, pi/2].
    double body = 0.0;
    double neck = 0.0;
    // Pending angles written by turn / turn_neck, committed in the movement step.
    double body_pending = 0.0;
    double neck_pending = 0.0;

    double stamina = 8000.0;
    double effort = 1.0;
    double recovery = 1.0;
    double capacity = 130600.0;

    LegCommand left_leg;
    LegCommand right_leg;
};

}  // namespace fuzzball::server
