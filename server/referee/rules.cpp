// The referee rules; see rules.hpp. Numbers follow reference section 5 and the recordings.
#include "server/referee/rules.hpp"

#include <algorithm>
#include <cmath>

#include "core/field.hpp"
#include "server/referee/modes.hpp"
#include "server/referee/penalty_rule.hpp"

namespace fuzzball::server {

using core::PlayMode;
namespace f = core::field;

namespace {

constexpr int kInfringementWait = 30;
constexpr int kAfterGoalWait = 50;

}  // namespace

void dropBall(GameControl& g) {
    g.placeLooseBall(Side::Neutral, dropBallPosition(g.world().ball.pos));
    g.changePlayMode(PlayMode::DropBall);
    placePlayersInField(g);
    g.changePlayMode(PlayMode::PlayOn);
}

// ---- BallStuckRule -------------------------------------------------------------------

void BallStuckRule::analyse(GameControl& g, RefereeMemory&) {
    const World& w = g.world();
    // A non-positive area or time turns the stuck-ball drop off (rcssserver's BallStuckRef).
    if (w.sp.ball_stuck_area <= 0.0 || w.sp.drop_ball_time <= 0) return;
    if (w.mode != PlayMode::PlayOn) {
        count_ = 0;
        anchor_ = w.ball.pos;
        return;
    }
    if ((w.ball.pos - anchor_).norm() > w.sp.ball_stuck_area) {
        anchor_ = w.ball.pos;
        count_ = 0;
        return;
    }
    if (++count_ >= w.sp.drop_ball_time) {
        count_ = 0;
        dropBall(g);
        anchor_ = w.ball.pos;
    }
}

void BallStuckRule::playModeChanged(GameControl& g, RefereeMemory&, PlayMode) {
    count_ = 0;
    anchor_ = g.world().ball.pos;
}

// ---- KickOffRule --------------------------------------------------------------------

void KickOffRule::analyse(GameControl& g, RefereeMemory&) {
    const World& w = g.world();
    if (!w.sp.use_offside || !w.sp.forbid_kick_off_offside) return;
    if (w.mode == PlayMode::BeforeKickOff || w.mode == PlayMode::KickOff_L || w.mode == PlayMode::KickOff_R)
        placePlayersInTheirField(g);
}

// ---- OffsideRule ---------------------------------------------------------------------

void OffsideRule::markCandidates(const World& w, const Player& kicker) {
    candidates_.clear();
    const int s = sign(kicker.side);  // attacks towards x = s * 52.5
    // Second-furthest opponent towards his goal, the ball, at least the halfway line.
    double first = 0.0, second = 0.0;
    for (const Player& o : w.players) {
        if (!o.enabled || o.side == kicker.side) continue;
        const double x = o.body.pos.x() * s;
        if (x > first) {
            second = first;
            first = x;
        } else if (x > second) {
            second = x;
        }
    }
    const double line = std::max({second, w.ball.pos.x() * s, 0.0});
    for (const Player& p : w.players) {
        if (!p.enabled || p.side != kicker.side || p.unum == kicker.unum) continue;
        if (p.body.pos.x() * s > line)
            candidates_.push_back({World::index(p.side, p.unum), core::Vec2(line * s, p.body.pos.y())});
    }
}

void OffsideRule::callOffside(GameControl& g, RefereeMemory& m, const Candidate& c) {
    const World& w = g.world();
    const Side offender = w.players[c.index].side;
    // The free kick spot: to the goal-area corner inside a goal area, else 1 m into the field.
    core::Vec2 spot = c.spot;
    const double gx = f::kHalfLength - f::kGoalAreaLength;
    if (std::abs(spot.x()) > gx && std::abs(spot.y()) < f::kGoalAreaHalfWidth) {
        spot = core::Vec2(gx * (spot.x() > 0 ? 1 : -1), f::kGoalAreaHalfWidth * (spot.y() > 0 ? 1 : -1));
    } else {
        spot.x() = std::clamp(spot.x(), -f::kHalfLength + 1.0, f::kHalfLength - 1.0);
        spot.y() = std::clamp(spot.y(), -f::kHalfWidth + 1.0, f::kHalfWidth - 1.0);
    }
    candidates_.clear();
    g.placeLooseBall(opposite(offender), spot);
    g.changePlayMode(sided(PlayMode::OffSide_L, offender));
    // The players are placed in every cycle of the wait (InfringementRule), around the
    // offender's own spot, not the free-kick spot.
    m.offside_pos = c.spot;
}

bool OffsideRule::judge(GameControl& g, RefereeMemory& m, const Player& p) {
    const World& w = g.world();
    if (!w.sp.use_offside || w.mode != PlayMode::PlayOn) return false;
    const int index = World::index(p.side, p.unum);
    for (const Candidate& c : candidates_) {
        if (c.index != index) continue;
        callOffside(g, m, c);
        return true;
    }
    return false;
}

void OffsideRule::ballKicked(GameControl& g, RefereeMemory& m, const Player& p) {
    if (judge(g, m, p)) return;
    const World& w = g.world();
    const int index = World::index(p.side, p.unum);
    // Two kicks in one cycle: nobody knows who played it, no candidates.
    const bool second_kick = last_kick_time_ == w.time && last_kicker_ != index;
    last_kick_time_ = w.time;
    last_kicker_ = index;
    const bool no_offside_restart = w.mode == PlayMode::GoalKick_L || w.mode == PlayMode::GoalKick_R ||
                                    w.mode == PlayMode::KickIn_L || w.mode == PlayMode::KickIn_R ||
                                    w.mode == PlayMode::CornerKick_L || w.mode == PlayMode::CornerKick_R;
    if (second_kick || no_offside_restart) {
        candidates_.clear();
        return;
    }
    markCandidates(w, p);
}

void OffsideRule::kickAttempted(GameControl& g, RefereeMemory& m, const Player& p) {
    const World& w = g.world();
    if ((w.ball.pos - p.body.pos).norm() <= w.sp.offside_active_area_size) judge(g, m, p);
}

void OffsideRule::ballTouched(GameControl& g, RefereeMemory& m, const Player& p) {
    if (judge(g, m, p)) return;
    const World& w = g.world();
    if (w.mode == PlayMode::PlayOn) markCandidates(w, p);
}

void OffsideRule::playModeChanged(GameControl&, RefereeMemory&, PlayMode mode) {
    if (mode != PlayMode::PlayOn) candidates_.clear();
}

// ---- SetPlayRule ---------------------------------------------------------------------

void SetPlayRule::analyse(GameControl& g, RefereeMemory& m) {
    const World& w = g.world();
    if (w.mode == PlayMode::BeforeKickOff || w.mode == PlayMode::AfterGoal_L ||
        w.mode == PlayMode::AfterGoal_R) {
        // Kick-off (or the kick-off after a goal) still to come: the other side stays away.
        clearPlayersFromBall(g, opposite(w.kick_off_side));
        return;
    }
    if (!isSetPlay(w.mode)) return;
    const Side side = modeSide(w.mode);
    const bool goal_kick = w.mode == PlayMode::GoalKick_L || w.mode == PlayMode::GoalKick_R;
    if (goal_kick) {
        placePlayersForGoalKick(g, side);
        if (!inPenaltyArea(Side::Neutral, w.ball.pos, w.sp.ball_size)) {
            g.changePlayMode(PlayMode::PlayOn);
            return;
        }
    } else if (w.ball_holder < 0 && w.ball.vel.squaredNorm() > 0.0) {
        g.changePlayMode(PlayMode::PlayOn);
        return;
    }
    // drop_ball_time <= 0: a set play is never dropped (rcssserver's timer then skips 0).
    if (w.sp.drop_ball_time > 0 && m.mode_cycles >= w.sp.drop_ball_time) {
        dropBall(g);
        return;
    }
    if (!goal_kick) clearPlayersFromBall(g, opposite(side));
}

void SetPlayRule::ballKicked(GameControl& g, RefereeMemory&, const Player&) {
    const World& w = g.world();
    if (isSetPlay(w.mode) && w.mode != PlayMode::GoalKick_L && w.mode != PlayMode::GoalKick_R)
        g.changePlayMode(PlayMode::PlayOn);
}

void SetPlayRule::playModeChanged(GameControl& g, RefereeMemory&, PlayMode mode) {
    if (mode == PlayMode::DropBall) {
        clearPlayersFromBall(g, Side::Neutral);
        return;
    }
    if (!isSetPlay(mode)) return;
    clearPlayersFromBall(g, opposite(modeSide(mode)));
}

// Opponents of the side taking a goal kick leave its penalty area (reference 5.4).
void placePlayersForGoalKick(GameControl& g, Side side) {
    const World& w = g.world();
    const double x_in = f::kHalfLength - f::kPenaltyAreaLength;
    const double hw = f::kPenaltyAreaHalfWidth;
    for (const Player& p : w.players) {
        if (!p.enabled || p.side == side) continue;
        const double size = p.body.type->player_size;
        // The area in the defending side's half, expanded by the player's size.
        const double x_lo = side == Side::Left ? -f::kHalfLength - size : x_in - size;
        const double x_hi = side == Side::Left ? -x_in + size : f::kHalfLength + size;
        const double y_lo = -hw - size, y_hi = hw + size;
        const core::Vec2& pos = p.body.pos;
        if (pos.x() <= x_lo || pos.x() >= x_hi || pos.y() <= y_lo || pos.y() >= y_hi) continue;
        // Nearest edge of the rectangle.
        const double dl = pos.x() - x_lo, dr = x_hi - pos.x(), dt = pos.y() - y_lo, db = y_hi - pos.y();
        core::Vec2 np = pos;
        const double mn = std::min({dl, dr, dt, db});
        if (mn == dl) np.x() = x_lo;
        else if (mn == dr) np.x() = x_hi;
        else if (mn == dt) np.y() = y_lo;
        else np.y() = y_hi;
        // Pushed behind the goal line: out through the front of the area instead.
        if (np.x() * -sign(side) >= f::kHalfLength) np.x() = (f::kHalfLength - f::kPenaltyAreaLength - size) * -sign(side);
        g.movePlayer(World::index(p.side, p.unum), np);
    }
}

// ---- InfringementRule ----------------------------------------------------------------

void InfringementRule::analyse(GameControl& g, RefereeMemory& m) {
    const World& w = g.world();
    const PlayMode mode = w.mode;
    // After a goal the TouchRule restarts the game.
    if (!isStoppedMode(mode) || mode == PlayMode::AfterGoal_L || mode == PlayMode::AfterGoal_R) return;
    const Side offender = modeSide(mode);
    const bool back_pass = mode == PlayMode::BackPass_L || mode == PlayMode::BackPass_R;
    // A foul in the offender's own penalty area gives an indirect free kick (FoulRef).
    const bool foul_in_area = (mode == PlayMode::FoulCharge_L || mode == PlayMode::FoulCharge_R) &&
                              inPenaltyArea(offender, w.ball.pos, w.sp.ball_size);
    // rcssserver's order in every wait: clear the ball's surroundings in the last cycles,
    // place the offside offenders, then the free kick.
    if (m.mode_cycles > kInfringementWait - 5) clearPlayersFromBall(g, offender);
    if (mode == PlayMode::OffSide_L || mode == PlayMode::OffSide_R) placePlayersAfterOffside(g, offender, m.offside_pos);
    if (m.mode_cycles > kInfringementWait)
        g.changePlayMode(sided(back_pass || foul_in_area ? PlayMode::IndFreeKick_L : PlayMode::FreeKick_L, opposite(offender)));
}

// ---- TouchRule -----------------------------------------------------------------------

void TouchRule::analyse(GameControl& g, RefereeMemory& m) {
    const World& w = g.world();
    const core::Vec2 b = w.ball.pos;
    const core::Vec2 prev = prev_ball_;
    prev_ball_ = b;
    if (w.mode == PlayMode::AfterGoal_L || w.mode == PlayMode::AfterGoal_R) {
        if (m.mode_cycles > kAfterGoalWait) {
            const Side conceding = opposite(modeSide(w.mode));
            g.placeBall(conceding, core::Vec2::Zero());
            g.changePlayMode(sided(PlayMode::KickOff_L, conceding));
            placePlayersInTheirField(g);
        }
        return;
    }
    if (w.mode != PlayMode::PlayOn || w.ball_holder >= 0) return;
    const double gx = f::kHalfLength + w.sp.ball_size;
    const double half_goal = w.sp.goal_width / 2.0 + f::kGoalPostRadius;
    if (std::abs(b.x()) > gx) {
        // Where the ball crossed the goal line.
        const double lx = b.x() > 0 ? gx : -gx;
        double cy = b.y();
        if (std::abs(b.x() - prev.x()) > core::kEps)
            cy = prev.y() + (b.y() - prev.y()) * (lx - prev.x()) / (b.x() - prev.x());
        const Side defending = b.x() > 0 ? Side::Right : Side::Left;
        if (std::abs(cy) <= half_goal && std::abs(prev.x()) <= gx && !indirect_) {
            const Side scorer = opposite(defending);
            g.addGoal(scorer);
            g.refereeSay(std::string(scorer == Side::Left ? "goal_l_" : "goal_r_") +
                         std::to_string(w.team(scorer).score));
            g.placeBall(defending, b);
            const bool golden = w.sp.half_time >= 0 && w.sp.golden_goal &&
                                w.time >= w.sp.halfTimeCycles() * w.sp.nr_normal_halfs;
            g.changePlayMode(golden ? PlayMode::TimeOver : sided(PlayMode::AfterGoal_L, scorer));
            return;
        }
        if (m.last_touch_side == defending) {
            g.placeBall(opposite(defending),
                      {(f::kHalfLength - w.sp.ckick_margin) * (b.x() > 0 ? 1 : -1),
                       (f::kHalfWidth - w.sp.ckick_margin) * (b.y() > 0 ? 1 : -1)});
            g.changePlayMode(sided(PlayMode::CornerKick_L, opposite(defending)));
        } else {
            g.placeBall(defending,
                        {(f::kHalfLength - f::kGoalAreaLength) * (b.x() > 0 ? 1 : -1),
                         f::kGoalAreaHalfWidth * (b.y() > 0 ? 1 : -1)});
            g.changePlayMode(sided(PlayMode::GoalKick_L, defending));
        }
        return;
    }
    if (std::abs(b.y()) > f::kHalfWidth + w.sp.ball_size) {
        // Nobody touched it: a drop ball (its spot is truncated to the pitch too).
        if (m.last_touch_side == Side::Neutral) {
            dropBall(g);
            return;
        }
        // rcssserver puts the ball where it is, truncated to the pitch (on the touch line).
        g.placeBall(opposite(m.last_touch_side), truncateToPitch(b));
        g.changePlayMode(sided(PlayMode::KickIn_L, opposite(m.last_touch_side)));
    }
}

void TouchRule::touched(const World& w, const Player& p) {
    if (std::abs(w.ball.pos.x()) > f::kHalfLength + w.sp.ball_size) return;
    // A touch by anyone but the indirect kick's taker makes a goal possible again.
    if (w.mode == PlayMode::PlayOn && last_indirect_ >= 0 && last_indirect_ != World::index(p.side, p.unum)) {
        last_indirect_ = -1;
        indirect_ = false;
    }
    if (indirect_) last_indirect_ = World::index(p.side, p.unum);
}

void TouchRule::ballKicked(GameControl& g, RefereeMemory&, const Player& p) { touched(g.world(), p); }
void TouchRule::ballTouched(GameControl& g, RefereeMemory&, const Player& p) { touched(g.world(), p); }

void TouchRule::playModeChanged(GameControl&, RefereeMemory&, PlayMode mode) {
    if (mode == PlayMode::IndFreeKick_L || mode == PlayMode::IndFreeKick_R) {
        last_indirect_ = -1;
        indirect_ = true;
    } else if (mode != PlayMode::PlayOn && mode != PlayMode::DropBall) {
        last_indirect_ = -1;
        indirect_ = false;
    }
}

}  // namespace fuzzball::server
