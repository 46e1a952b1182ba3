// Builders of body and neck commands from internal units (radians) to the protocol's
// (degrees). Skills never send anything; the agent's ActionEffector queues what they return.
#pragma once

#include <optional>

#include "core/commands/player_command.hpp"
#include "core/geometry.hpp"

namespace fuzzball::skills {

using BodyCommand = core::PlayerCommand;  // dash, turn, kick, catch, move or tackle

inline BodyCommand turnCommand(double moment_rad) {
    return core::cmd::Turn{core::rad2deg(moment_rad)};
}
inline BodyCommand dashCommand(double power, double dir_rad = 0.0) {
    core::cmd::Dash d;
    d.power = power;
    if (std::abs(dir_rad) > 1e-9) d.dir = core::rad2deg(dir_rad);
    return d;
}
inline BodyCommand kickCommand(double power, double dir_rad) {
    return core::cmd::Kick{power, core::rad2deg(core::normalizeAngle(dir_rad))};
}
inline BodyCommand catchCommand(double dir_rad) {
    return core::cmd::Catch{core::rad2deg(core::normalizeAngle(dir_rad))};
}
inline BodyCommand moveCommand(const core::Vec2& p) { return core::cmd::Move{p.x(), p.y()}; }
inline core::cmd::TurnNeck neckCommand(double moment_rad) {
    return core::cmd::TurnNeck{core::rad2deg(moment_rad)};
}

}  // namespace fuzzball::skills
