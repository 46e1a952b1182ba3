// The smaller referee rules (reference section 5): ball stuck, kick-off, offside, set plays
// (taken -> play_on, not taken -> drop ball, 9.15 m), infringement waits (back_pass_X,
// catch_fault_X, ... -> free kick), goals and balls out of the field. Free-kick faults and goal
// kicks, catches and back passes, fouls, time and penalties have files of their own.
#pragma once

#include <vector>

#include "server/referee/referee.hpp"

namespace fuzzball::server {

void dropBall(GameControl& g);
void placePlayersForGoalKick(GameControl& g, Side side);

class BallStuckRule : public Rule {
public:
    void analyse(GameControl& g, RefereeMemory& m) override;
    void playModeChanged(GameControl& g, RefereeMemory& m, core::PlayMode mode) override;

private:
    core::Vec2 anchor_{0.0, 0.0};
    int count_ = 0;
};

// The kick-off part of rcssserver's OffsideRef: with use_offside and forbid_kick_off_offside
// nobody may wait in the opponent half before or during a kick-off (reference 5.3).
class KickOffRule : public Rule {
public:
    void analyse(GameControl& g, RefereeMemory& m) override;
};

// rcssserver's OffsideRef (reference 5.8, use_offside): every kick, tackle or touch marks
// the kicker's teammates beyond the offside line; a marked player who then plays the ball,
// or tries to within offside_active_area_size of it, is offside.
class OffsideRule : public Rule {
public:
    void ballKicked(GameControl& g, RefereeMemory& m, const Player& p) override;
    void kickAttempted(GameControl& g, RefereeMemory& m, const Player& p) override;
    void ballTouched(GameControl& g, RefereeMemory& m, const Player& p) override;
    void playModeChanged(GameControl& g, RefereeMemory& m, core::PlayMode mode) override;

private:
    struct Candidate {
        int index;        // World::players index
        core::Vec2 spot;  // (offside line x, his y) when the ball was played
    };
    // Calls offside if `p` is a candidate; true when called.
    bool judge(GameControl& g, RefereeMemory& m, const Player& p);
    void markCandidates(const World& w, const Player& kicker);
    void callOffside(GameControl& g, RefereeMemory& m, const Candidate& c);
    std::vector<Candidate> candidates_;
    int last_kick_time_ = -1;
    int last_kicker_ = -1;
};

class SetPlayRule : public Rule {
public:
    void analyse(GameControl& g, RefereeMemory& m) override;
    void ballKicked(GameControl& g, RefereeMemory& m, const Player& p) override;
    void playModeChanged(GameControl& g, RefereeMemory& m, core::PlayMode mode) override;
};

class InfringementRule : public Rule {
public:
    void analyse(GameControl& g, RefereeMemory& m) override;
};

class TouchRule : public Rule {
public:
    void analyse(GameControl& g, RefereeMemory& m) override;
    void ballKicked(GameControl& g, RefereeMemory& m, const Player& p) override;
    void ballTouched(GameControl& g, RefereeMemory& m, const Player& p) override;
    void playModeChanged(GameControl& g, RefereeMemory& m, core::PlayMode mode) override;

private:
    void touched(const World& w, const Player& p);
    bool indirect_ = false;    // an indirect free kick not yet touched by a second player
    int last_indirect_ = -1;   // its taker (World::players index)
    core::Vec2 prev_ball_{0.0, 0.0};  // the ball at the previous analysis (centre at first)
};

}  // namespace fuzzball::server
