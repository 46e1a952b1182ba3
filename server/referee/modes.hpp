// Play-mode questions the referee rules share: which modes are set plays, which side a
// sided mode names, and the sided mode for a side.
#pragma once

#include "core/play_mode.hpp"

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

// +1 if the mode's suffix is _l, -1 for _r (modes come in l/r pairs from KickOff_L on).
inline int modeSide(core::PlayMode m) {
    using core::PlayMode;
    if (m == PlayMode::OffSide_L || m == PlayMode::PK_L) return 1;
    if (m == PlayMode::OffSide_R || m == PlayMode::PK_R) return -1;
    const int v = static_cast<int>(m);
    return (v % 2 == 0) ? 1 : -1;
}

// The _l mode `left` for side +1, its _r partner for side -1.
inline core::PlayMode sided(core::PlayMode left, int side) {
    return side > 0 ? left : static_cast<core::PlayMode>(static_cast<int>(left) + 1);
}

}  // namespace fuzzball::server
