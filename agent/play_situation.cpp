// See play_situation.hpp.
#include "agent/play_situation.hpp"

namespace fuzzball::agent {

PlaySituation classifyPlayMode(core::PlayMode m, core::msg::Side side) {
    using core::PlayMode;
    const bool left = side == core::msg::Side::Left;
    PlaySituation s;
    auto award = [&](Situation k, bool is_left) {
        s.kind = k;
        s.ours = is_left == left;
    };
    switch (m) {
        case PlayMode::BeforeKickOff:
        case PlayMode::AfterGoal_L:
        case PlayMode::AfterGoal_R:
        case PlayMode::FirstHalfOver: s.kind = Situation::BeforeKickOff; break;
        case PlayMode::PlayOn:
        case PlayMode::DropBall: s.kind = Situation::PlayOn; break;
        case PlayMode::TimeOver: s.kind = Situation::TimeOver; break;
        case PlayMode::KickOff_L: award(Situation::KickOff, true); break;
        case PlayMode::KickOff_R: award(Situation::KickOff, false); break;
        case PlayMode::KickIn_L: award(Situation::KickIn, true); break;
        case PlayMode::KickIn_R: award(Situation::KickIn, false); break;
        case PlayMode::FreeKick_L: award(Situation::FreeKick, true); break;
        case PlayMode::FreeKick_R: award(Situation::FreeKick, false); break;
        case PlayMode::IndFreeKick_L: award(Situation::FreeKick, true); s.indirect = true; break;
        case PlayMode::IndFreeKick_R: award(Situation::FreeKick, false); s.indirect = true; break;
        case PlayMode::CornerKick_L: award(Situation::CornerKick, true); break;
        case PlayMode::CornerKick_R: award(Situation::CornerKick, false); break;
        case PlayMode::GoalKick_L: award(Situation::GoalKick, true); break;
        case PlayMode::GoalKick_R: award(Situation::GoalKick, false); break;
        // Infringements: the suffix is the offender; the free kick goes to the other team.
        case PlayMode::OffSide_L: case PlayMode::FoulCharge_L: case PlayMode::FoulPush_L:
        case PlayMode::BackPass_L: case PlayMode::FreeKickFault_L: case PlayMode::CatchFault_L:
        case PlayMode::IllegalDefense_L: case PlayMode::FoulMultipleAttack_L:
        case PlayMode::FoulBallOut_L:
            award(Situation::Infringement, false);
            break;
        case PlayMode::OffSide_R: case PlayMode::FoulCharge_R: case PlayMode::FoulPush_R:
        case PlayMode::BackPass_R: case PlayMode::FreeKickFault_R: case PlayMode::CatchFault_R:
        case PlayMode::IllegalDefense_R: case PlayMode::FoulMultipleAttack_R:
        case PlayMode::FoulBallOut_R:
            award(Situation::Infringement, true);
            break;
        case PlayMode::PK_L: case PlayMode::PenaltySetup_L: case PlayMode::PenaltyReady_L:
        case PlayMode::PenaltyTaken_L: case PlayMode::PenaltyMiss_L: case PlayMode::PenaltyScore_L:
            award(Situation::Penalty, true);
            break;
        case PlayMode::PK_R: case PlayMode::PenaltySetup_R: case PlayMode::PenaltyReady_R:
        case PlayMode::PenaltyTaken_R: case PlayMode::PenaltyMiss_R: case PlayMode::PenaltyScore_R:
            award(Situation::Penalty, false);
            break;
        default: s.kind = Situation::Other; break;
    }
    return s;
}

}  // namespace fuzzball::agent
