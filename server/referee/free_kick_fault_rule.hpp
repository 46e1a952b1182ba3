// The free-kick-fault and goal-kick part of rcssserver's FreeKickRef (reference 5.4): the
// taker of a set piece may not play the ball again after a dash before anybody else has
// touched it (free_kick_faults; a re-kick without a dash in between is a compound kick). In a
// goal kick this holds while the ball is still in the area, and an opponent who plays the
// ball there has the goal kick retaken. With proper_goal_kicks a goal kick that stops in the
// area, or is played by another teammate, is retaken; after max_goal_kicks the opponents get a
// free kick.
#pragma once

#include "server/referee/referee.hpp"

namespace fuzzball::server {

class FreeKickFaultRule : public Rule {
public:
    void analyse(GameControl& g, RefereeMemory& m) override;
    void ballKicked(GameControl& g, RefereeMemory& m, const Player& p) override;
    void ballTouched(GameControl& g, RefereeMemory& m, const Player& p) override;
    void ballCaught(GameControl& g, RefereeMemory& m, const Player& goalie) override;
    void playModeChanged(GameControl& g, RefereeMemory& m, core::PlayMode mode) override;

private:
    // The taker's next touch after a dash is his fault; anybody else's ends the watch.
    void judgeTouch(GameControl& g, const Player& p);
    // An opponent of the goal kick's side played the ball in the area: true when retaken.
    bool goalKickRetaken(GameControl& g, const Player& p);
    void retakeGoalKick(GameControl& g, Side side);
    void callFault(GameControl& g, Side side);
    void watch(const Player& taker);
    int taker_ = -1;         // World::players index of the set piece's taker, or -1
    int taker_dashes_ = 0;   // his dash count when he took it
    int goal_kicks_ = 0;     // goal kicks awarded in a row (the first is 1)
};

}  // namespace fuzzball::server
