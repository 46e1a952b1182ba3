// Play-mode questions the referee rules share: which modes are set plays, which side a
// sided mode names, and the sided mode for a side.
#pragma once

#include "core/play_mode.hpp"
#include "server/physics/bodies.hpp"

namespace fuzzball::server {

inline bool isSetPlay(core::PlayMode m) {
    using core::PlayMode;
    switch (m) {
        case PlayMode::KickOff_L: case PlayMode::KickOff_R:
        case PlayMode::KickIn_L: case PlayMode::KickIn_R:
        case PlayMode::FreeKick_L: case PlayMode::FreeKick_R:
        case PlayMode::CornerKick_L: case PlayMode::CornerKick_R:
        case PlayMode::GoalKick_L: case PlayMode::GoalKick_R:
        case PlayMode::IndFreeKick_L: case PlayMode::IndFreeKick_R:
            return true;
        default:
            return false;
    }
}

inline bool isGoalKick(core::PlayMode m) {
    return m == core::PlayMode::GoalKick_L || m == core::PlayMode::GoalKick_R;
}

// Left if the mode's suffix is _l, Right for _r (modes come in l/r pairs from KickOff_L on).
inline Side modeSide(core::PlayMode m) {
    using core::PlayMode;
    if (m == PlayMode::OffSide_L || m == PlayMode::PK_L) return Side::Left;
    if (m == PlayMode::OffSide_R || m == PlayMode::PK_R) return Side::Right;
    const int v = static_cast<int>(m);
    return (v % 2 == 0) ? Side::Left : Side::Right;
}

// The _l mode `left` for Left, its _r partner for Right.
inline core::PlayMode sided(core::PlayMode left, Side side) {
    return side == Side::Left ? left : static_cast<core::PlayMode>(static_cast<int>(left) + 1);
}

}  // namespace fuzzball::server
