// See free_kick_fault_rule.hpp.
#include "server/referee/free_kick_fault_rule.hpp"

#include "core/field.hpp"
#include "server/referee/modes.hpp"
#include "server/referee/penalty_rule.hpp"

namespace fuzzball::server {

using core::PlayMode;
namespace f = core::field;

void FreeKickFaultRule::watch(const Player& taker) {
    taker_ = World::index(taker.side, taker.unum);
    taker_dashes_ = taker.count.dash;
}

void FreeKickFaultRule::callFault(GameControl& g, int side) {
    World& w = g.gameWorld();
    // Never from outside the pitch nor inside the offender's own penalty area.
    const core::Vec2 spot = moveOutOfPenaltyArea(side, truncateToPitch(w.ball.pos));
    w.ball_holder = -1;
    placeBall(w, -side, spot);
    g.changePlayMode(sided(PlayMode::FreeKickFault_L, side));
}

bool FreeKickFaultRule::goalKickRetaken(GameControl& g, const Player& p) {
    World& w = g.gameWorld();
    if (!isGoalKick(w.mode) || p.side == modeSide(w.mode)) return false;
    // Back to the goal-area corner on the ball's side of the goal.
    const int side = modeSide(w.mode);
    const core::Vec2 spot((f::kHalfLength - f::kGoalAreaLength) * -side,
                          w.ball.pos.y() > 0 ? f::kGoalAreaHalfWidth : -f::kGoalAreaHalfWidth);
    taker_ = -1;
    w.ball_holder = -1;
    placeBall(w, side, spot);
    g.changePlayMode(w.mode);
    return true;
}

void FreeKickFaultRule::judgeTouch(GameControl& g, const Player& p) {
    if (taker_ < 0) return;
    const World& w = g.gameWorld();
    if (taker_ != World::index(p.side, p.unum) || !w.sp.free_kick_faults) {
        taker_ = -1;  // someone else played the ball: the set piece is over
        return;
    }
    if (p.count.dash > taker_dashes_) callFault(g, p.side);
}

void FreeKickFaultRule::ballKicked(GameControl& g, RefereeMemory&, const Player& p) {
    const World& w = g.gameWorld();
    if (isPenaltyMode(w.mode) || goalKickRetaken(g, p)) return;
    if (isGoalKick(w.mode)) {
        // The taker's second kick still inside the area; a teammate's becomes the taker's.
        const bool fault = taker_ == World::index(p.side, p.unum) && p.count.dash != taker_dashes_ &&
                           w.sp.free_kick_faults;
        if (fault) callFault(g, p.side);
        watch(p);  // rcssserver goes on watching the goalie even after the fault
        return;
    }
    if (w.mode == PlayMode::OffSide_L || w.mode == PlayMode::OffSide_R) return;
    // Runs before SetPlayRule: the mode is still the set piece when it is taken.
    if (w.mode != PlayMode::PlayOn) {
        watch(p);
        return;
    }
    judgeTouch(g, p);
}

void FreeKickFaultRule::ballTouched(GameControl& g, RefereeMemory&, const Player& p) {
    if (isPenaltyMode(g.gameWorld().mode) || goalKickRetaken(g, p)) return;
    judgeTouch(g, p);
}

void FreeKickFaultRule::ballCaught(GameControl& g, RefereeMemory& m, const Player& goalie) {
    ballTouched(g, m, goalie);
}

void FreeKickFaultRule::playModeChanged(GameControl&, RefereeMemory&, PlayMode mode) {
    if (mode != PlayMode::PlayOn) taker_ = -1;
}

}  // namespace fuzzball::server
