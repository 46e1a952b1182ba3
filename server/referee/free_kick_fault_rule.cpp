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

void FreeKickFaultRule::callFault(GameControl& g, Side side) {
    const World& w = g.world();
    // Never from outside the pitch nor inside the offender's own penalty area.
    const core::Vec2 spot = moveOutOfPenaltyArea(side, truncateToPitch(w.ball.pos));
    g.placeLooseBall(opposite(side), spot);
    g.changePlayMode(sided(PlayMode::FreeKickFault_L, side));
}

void FreeKickFaultRule::retakeGoalKick(GameControl& g, Side side) {
    const World& w = g.world();
    // Back to the goal-area corner on the ball's side of the goal.
    const core::Vec2 spot((f::kHalfLength - f::kGoalAreaLength) * -sign(side),
                          w.ball.pos.y() > 0 ? f::kGoalAreaHalfWidth : -f::kGoalAreaHalfWidth);
    g.placeLooseBall(side, spot);
    g.changePlayMode(sided(PlayMode::GoalKick_L, side));
}

bool FreeKickFaultRule::goalKickRetaken(GameControl& g, const Player& p) {
    const World& w = g.world();
    if (!isGoalKick(w.mode) || p.side == modeSide(w.mode)) return false;
    retakeGoalKick(g, modeSide(w.mode));
    taker_ = -1;
    goal_kicks_ = -1;  // as rcssserver: the retake after an opponent's touch counts from 0
    return true;
}

void FreeKickFaultRule::analyse(GameControl& g, RefereeMemory&) {
    const World& w = g.world();
    // proper_goal_kicks: a goal kick that stops in the area is retaken, max_goal_kicks times.
    if (!isGoalKick(w.mode) || !w.sp.proper_goal_kicks || taker_ < 0) return;
    if (!inPenaltyArea(Side::Neutral, w.ball.pos, w.sp.ball_size) || w.ball.vel.norm() >= w.sp.stopped_ball_vel) return;
    const Side side = modeSide(w.mode);
    if (goal_kicks_ < w.sp.max_goal_kicks) {
        retakeGoalKick(g, side);
        return;
    }
    g.placeBall(opposite(side), moveOutOfPenaltyArea(side, truncateToPitch(w.ball.pos)));
    g.changePlayMode(sided(PlayMode::FreeKick_L, opposite(side)));
}

void FreeKickFaultRule::judgeTouch(GameControl& g, const Player& p) {
    if (taker_ < 0) return;
    const World& w = g.world();
    if (taker_ != World::index(p.side, p.unum) || !w.sp.free_kick_faults) {
        taker_ = -1;  // someone else played the ball: the set piece is over
        return;
    }
    if (p.count.dash > taker_dashes_) callFault(g, p.side);
}

void FreeKickFaultRule::ballKicked(GameControl& g, RefereeMemory&, const Player& p) {
    const World& w = g.world();
    if (isPenaltyMode(w.mode) || goalKickRetaken(g, p)) return;
    if (isGoalKick(w.mode)) {
        // The taker's second kick still inside the area; a teammate's becomes the taker's
        // (with proper_goal_kicks the goal kick is retaken).
        const int index = World::index(p.side, p.unum);
        const bool dashed = taker_ == index && p.count.dash != taker_dashes_;
        if (dashed && w.sp.free_kick_faults) {
            callFault(g, p.side);
        } else if (taker_ >= 0 && (taker_ != index || dashed) && w.sp.proper_goal_kicks) {
            retakeGoalKick(g, p.side);
        }
        watch(p);  // rcssserver goes on watching the new taker after a call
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
    if (isPenaltyMode(g.world().mode) || goalKickRetaken(g, p)) return;
    judgeTouch(g, p);
}

void FreeKickFaultRule::ballCaught(GameControl& g, RefereeMemory& m, const Player& goalie) {
    ballTouched(g, m, goalie);
}

void FreeKickFaultRule::playModeChanged(GameControl&, RefereeMemory&, PlayMode mode) {
    if (mode != PlayMode::PlayOn) taker_ = -1;
    goal_kicks_ = isGoalKick(mode) ? goal_kicks_ + 1 : 0;
}

}  // namespace fuzzball::server
