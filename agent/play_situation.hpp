// The play mode seen from our side: which kind of set play (or open play) it is and whether
// it is ours. Suffixes mean the awarded team for set pieces and the offending team for
// infringements (reference 5.1); after an infringement the other team gets the free kick.
#pragma once

#include "core/messages/common.hpp"
#include "core/play_mode.hpp"

namespace fuzzball::agent {

enum class Situation {
    BeforeKickOff,  // also after a goal (moves allowed)
    PlayOn,         // play_on, drop_ball
    KickOff,
    KickIn,
    FreeKick,       // free_kick and indirect_free_kick (a goalie catch too: see GameEvents)
    CornerKick,
    GoalKick,
    Infringement,   // offside / foul / back pass / fault: 30 cycles, then a free kick
    Penalty,
    TimeOver,
    Other,
};

struct PlaySituation {
    Situation kind = Situation::Other;
    bool ours = false;  // our set play (for Infringement: the free kick that follows is ours)
    bool indirect = false;
    bool isSetPlay() const {
        return kind == Situation::KickOff || kind == Situation::KickIn ||
               kind == Situation::FreeKick || kind == Situation::CornerKick ||
               kind == Situation::GoalKick;
    }
};

PlaySituation classifyPlayMode(core::PlayMode mode, core::msg::Side our_side);

}  // namespace fuzzball::agent
