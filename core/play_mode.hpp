// Play modes of rcssserver 19 (reference section 5.1); the enum value is the monitor's (pm N).
#pragma once

#include <optional>
#include <string_view>

namespace fuzzball::core {

enum class PlayMode : int {
    Null = 0, BeforeKickOff, TimeOver, PlayOn, KickOff_L, KickOff_R, KickIn_L, KickIn_R,
    FreeKick_L, FreeKick_R, CornerKick_L, CornerKick_R, GoalKick_L, GoalKick_R, AfterGoal_L,
    AfterGoal_R, DropBall, OffSide_L, OffSide_R, PK_L, PK_R, FirstHalfOver, Pause, Human,
    FoulCharge_L, FoulCharge_R, FoulPush_L, FoulPush_R, FoulMultipleAttack_L,
    FoulMultipleAttack_R, FoulBallOut_L, FoulBallOut_R, BackPass_L, BackPass_R,
    FreeKickFault_L, FreeKickFault_R, CatchFault_L, CatchFault_R, IndFreeKick_L, IndFreeKick_R,
    PenaltySetup_L, PenaltySetup_R, PenaltyReady_L, PenaltyReady_R, PenaltyTaken_L,
    PenaltyTaken_R, PenaltyMiss_L, PenaltyMiss_R, PenaltyScore_L, PenaltyScore_R,
    IllegalDefense_L, IllegalDefense_R,
    MAX
};

// The protocol name ("play_on", "goal_l" for AfterGoal_L, ...).
std::string_view playModeName(PlayMode m);
std::optional<PlayMode> playModeFromName(std::string_view name);

}  // namespace fuzzball::core
