// The referee: an ordered list of rules (one small class per rule, as rcssserver's TimeRef,
// BallStuckRef, FreeKickRef, TouchRef, CatchRef ...), sharing a memory of who touched the
// ball. Rules act on the game only through GameControl; a new rule is one more Rule class.
#pragma once

#include <memory>
#include <string_view>
#include <vector>

#include "core/play_mode.hpp"
#include "server/world/world.hpp"

namespace fuzzball::server {

// What the referee may do to the game (implemented by the Simulation): rules read the world
// and change it only through these named operations, each saying what the rule does.
class GameControl {
public:
    virtual ~GameControl() = default;
    virtual const World& world() const = 0;
    // ---- the ball. Both put it at rest at `pos`; `kicker` takes the next kick.
    // Out of any goalie's hands.
    virtual void placeLooseBall(Side kicker, const core::Vec2& pos) = 0;
    // Leaves the holder alone: a goalie holding the ball still holds it.
    virtual void placeBall(Side kicker, const core::Vec2& pos) = 0;
    // ---- players, by World::index. Moved to `pos`, keeping their velocity.
    virtual void movePlayer(int index, const core::Vec2& pos) = 0;
    // Moved to `pos` and stopped (velocity and acceleration zero).
    virtual void placePlayerAtRest(int index, const core::Vec2& pos) = 0;
    // Charged by an intentional tackle: no body command for foul_cycles (from this one on).
    virtual void holdFouledPlayer(int index) = 0;
    virtual void giveYellowCard(int index) = 0;
    // A red card: the player leaves the game (disabled, parked, out of possession).
    virtual void sendOff(int index) = 0;
    // ---- the score
    virtual void addGoal(Side scorer) = 0;
    virtual void recordPenaltyKick(Side taker, bool scored) = 0;
    // A drawn shoot-out decided by lot (pen_random_winner).
    virtual void setPenaltyWinner(Side winner) = 0;
    // ---- the game
    // Sets the mode, announces it to everyone and tells the rules.
    virtual void changePlayMode(core::PlayMode mode) = 0;
    virtual void refereeSay(std::string_view message) = 0;
    virtual void recoverAll(bool restore_recovery) = 0;
    virtual bool refereeActive() const = 0;
    // Half time / extra time: ball to the centre, before_kick_off, clock set to the start
    // of half `half_count`, everyone back into his own half (reference 5.2).
    virtual void callHalfTime(Side kick_off_side, int half_count) = 0;
};

// Shared referee memory: survives trainer moves and (change_mode ...) (reference 9).
struct RefereeMemory {
    Side last_touch_side = Side::Neutral;  // Neutral: nobody since the last mode change that clears it
    int last_touch_unum = 0;
    int last_touch_time = -1;        // when, and how hard (0: a collision, catch or punch):
    double last_touch_accel = 0.0;   // in one cycle the strongest kick counts
    int mode_cycles = 0;      // steps since the current play mode started
    core::Vec2 offside_pos{0.0, 0.0};  // the offender's spot (offside line x, his y) of the last call
};

class Rule {
public:
    virtual ~Rule() = default;
    // Once per step after movement and collisions.
    virtual void analyse(GameControl&, RefereeMemory&) {}
    // A kick or tackle that reached the ball (during the think phase).
    virtual void ballKicked(GameControl&, RefereeMemory&, const Player&) {}
    // A kick or tackle that missed the ball (offside: an attempt near the ball counts).
    virtual void kickAttempted(GameControl&, RefereeMemory&, const Player&) {}
    // A collision between the ball and a player.
    virtual void ballTouched(GameControl&, RefereeMemory&, const Player&) {}
    // A goalie's successful catch.
    virtual void ballCaught(GameControl&, RefereeMemory&, const Player&) {}
    // A catch that reached the ball but failed (punched): still judged for a back pass.
    virtual void ballPunched(GameControl&, RefereeMemory&, const Player&) {}
    // Every tackle, successful or not, after its effect; `intentional`: (tackle A on) with an
    // opponent having the ball kickable (foul judgement, reference 5.7).
    virtual void tackleTaken(GameControl&, RefereeMemory&, const Player&, bool) {}
    virtual void playModeChanged(GameControl&, RefereeMemory&, core::PlayMode) {}
};

class Referee {
public:
    Referee();
    void analyse(GameControl& g);
    // `accel`: the length of the acceleration the kick or tackle gave the ball.
    void ballKicked(GameControl& g, const Player& p, double accel);
    void kickAttempted(GameControl& g, const Player& p);
    void ballTouched(GameControl& g, const Player& p);
    void ballCaught(GameControl& g, const Player& goalie);
    void ballPunched(GameControl& g, const Player& goalie);
    void tackleTaken(GameControl& g, const Player& tackler, bool intentional);
    void playModeChanged(GameControl& g, core::PlayMode m);
    const RefereeMemory& memory() const { return memory_; }

private:
    // rcssserver's TouchRef: who touched the ball last, for kick-ins, corners and goal kicks.
    void noteTouch(const World& w, const Player& p, double accel);
    RefereeMemory memory_;
    std::vector<std::unique_ptr<Rule>> rules_;
};

// ---- placement helpers shared by the rules (referee/placement.cpp); they move the players
// through GameControl, in rcssserver's order (which decides the random draws).
// The ball where a drop ball puts it: out of both penalty areas.
core::Vec2 dropBallPosition(const core::Vec2& ball);
// In the penalty area of `side` (Neutral: either), widened by `margin`.
bool inPenaltyArea(Side side, const core::Vec2& pos, double margin);
// Players beyond the pitch margin back onto it (velocities stay).
void placePlayersInField(GameControl& g);
// After half time, a goal and during kick-offs: players back into their own half (to a
// random point, or to x = -size with forbid_kick_off_offside during a kick-off), the side
// not kicking off out of the centre circle.
void placePlayersInTheirField(GameControl& g);
// rcssserver's clearPlayersFromBall: players of `side` (Neutral: both) closer than the mode's
// clear distance (9.15 m, 5.5 m for back passes / fouls in the penalty area) to the ball are
// moved onto that circle (at rest), kept inside the pitch margin, defenders may stay on the
// goal line for indirect kicks. Also in the last 5 cycles of every infringement wait.
void clearPlayersFromBall(GameControl& g, Side side);
// rcssserver's placement in every cycle of an offside wait: players of the offending side
// within 2.5 m of where the offender stood go onto that circle, those beyond the offside line
// (or off the pitch's width) to offside_kick_margin behind it; velocities stay.
void placePlayersAfterOffside(GameControl& g, Side offender, const core::Vec2& offside_pos);
core::Vec2 truncateToPitch(const core::Vec2& pos);
// Out of the penalty area of `side` (Neutral: both) to its corner, as rcssserver moves free kicks.
core::Vec2 moveOutOfPenaltyArea(Side side, const core::Vec2& pos);

}  // namespace fuzzball::server
