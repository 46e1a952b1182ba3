// See catch_rule.hpp.
#include "server/referee/catch_rule.hpp"

#include <cmath>

#include "core/field.hpp"
#include "server/referee/modes.hpp"
#include "server/referee/penalty_rule.hpp"

namespace fuzzball::server {

using core::PlayMode;
namespace f = core::field;

namespace {

bool gameOver(PlayMode m) {
    return m == PlayMode::AfterGoal_L || m == PlayMode::AfterGoal_R || m == PlayMode::TimeOver;
}

// The indirect free kick after a back pass is taken from outside the goal area.
core::Vec2 outOfGoalArea(Side side, core::Vec2 pos) {
    const double gx = f::kHalfLength - f::kGoalAreaLength;
    if (std::abs(pos.y()) > f::kGoalAreaHalfWidth) return pos;
    if (side == Side::Left && pos.x() <= -gx) pos.x() = -gx + core::kEps;
    if (side == Side::Right && pos.x() >= gx) pos.x() = gx - core::kEps;
    return pos;
}

}  // namespace

void CatchRule::forgetKickers() {
    last_ = Kicker{};
    before_last_ = Kicker{};
}

void CatchRule::teamTouched(const Player& p) {
    (p.side == Side::Left ? left_touched_ : right_touched_) = true;
    if (left_touched_ && right_touched_) forgetKickers();
}

void CatchRule::analyse(GameControl& g, RefereeMemory&) {
    left_touched_ = right_touched_ = false;
    // A goalie who took the held ball out of his area (by a move or a dash) commits a fault.
    const World& w = g.world();
    if (w.ball_holder < 0 || isPenaltyMode(w.mode) || gameOver(w.mode)) return;
    const Player& goalie = w.players[w.ball_holder];
    if (!inPenaltyArea(goalie.side, w.ball.pos, w.sp.ball_size)) callCatchFault(g, goalie.side);
}

void CatchRule::ballKicked(GameControl& g, RefereeMemory&, const Player& p) {
    teamTouched(p);
    if (left_touched_ && right_touched_) return;
    const int index = World::index(p.side, p.unum);
    if (last_.index != index) {
        before_last_ = last_;
        last_ = Kicker{index, p.side};
    }
    last_kick_time_ = g.world().time;
}

void CatchRule::ballTouched(GameControl&, RefereeMemory&, const Player& p) { teamTouched(p); }

bool CatchRule::backPass(const World& w, const Player& goalie, bool punch) const {
    if (!w.sp.back_passes || gameOver(w.mode) || last_.index < 0 || last_.side != goalie.side) return false;
    // The goalie played it himself after an opponent.
    const bool own_after_opponent = last_.index == World::index(goalie.side, goalie.unum) &&
                                    before_last_.index >= 0 && before_last_.side != goalie.side;
    if (own_after_opponent) return false;
    const bool same_cycle = w.time == last_kick_time_;
    if (punch) return !same_cycle;
    // A teammate's kick and the catch in one cycle, with no teammate before him.
    return !(same_cycle && (before_last_.index < 0 || before_last_.side != goalie.side));
}

void CatchRule::ballCaught(GameControl& g, RefereeMemory& m, const Player& goalie) {
    const World& w = g.world();
    if (isPenaltyMode(w.mode)) return;  // PenaltyRule judges catches in the shoot-out
    g.refereeSay(goalie.side == Side::Left ? "goalie_catch_ball_l" : "goalie_catch_ball_r");
    ballTouched(g, m, goalie);  // rcssserver's referees hear a catch as a touch first
    if (!gameOver(w.mode) && !inPenaltyArea(goalie.side, w.ball.pos, w.sp.ball_size)) {
        callCatchFault(g, goalie.side);
        return;
    }
    if (backPass(w, goalie, false)) {
        callBackPass(g, goalie.side);
        return;
    }
    forgetKickers();
    g.changePlayMode(sided(PlayMode::FreeKick_L, goalie.side));
}

void CatchRule::ballPunched(GameControl& g, RefereeMemory& m, const Player& goalie) {
    const World& w = g.world();
    if (isPenaltyMode(w.mode)) return;
    ballTouched(g, m, goalie);
    if (!gameOver(w.mode) && !inPenaltyArea(goalie.side, w.ball.pos, w.sp.ball_size)) {
        callCatchFault(g, goalie.side);
        return;
    }
    // A teammate's pass from an earlier cycle is judged (and then remembered if exempt).
    const bool judged = w.sp.back_passes && !gameOver(w.mode) && last_.index >= 0 &&
                        last_.side == goalie.side && w.time != last_kick_time_;
    if (!judged) {
        forgetKickers();
        return;
    }
    if (backPass(w, goalie, true)) callBackPass(g, goalie.side);
}

void CatchRule::callBackPass(GameControl& g, Side side) {
    g.placeLooseBall(opposite(side), outOfGoalArea(side, truncateToPitch(g.world().ball.pos)));
    g.changePlayMode(sided(PlayMode::BackPass_L, side));
}

void CatchRule::callCatchFault(GameControl& g, Side side) {
    g.placeLooseBall(opposite(side), moveOutOfPenaltyArea(side, truncateToPitch(g.world().ball.pos)));
    g.changePlayMode(sided(PlayMode::CatchFault_L, side));
}

void CatchRule::playModeChanged(GameControl&, RefereeMemory&, PlayMode mode) {
    if (mode != PlayMode::PlayOn) forgetKickers();
}

}  // namespace fuzzball::server
