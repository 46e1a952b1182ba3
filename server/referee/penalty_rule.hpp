// The penalty shoot-out (rcssserver's PenaltyRef, reference 5.9): after normal and extra
// time with the score level and penalty_shoot_outs on. A random field side and first taker;
// per kick penalty_setup_X (pen_setup_wait) -> penalty_ready_X (pen_ready_wait) ->
// penalty_taken_X (pen_taken_wait) -> penalty_score_X / penalty_miss_X
// (pen_before_setup_wait); pen_nr_kicks each, then sudden death up to pen_max_extra_kicks;
// penalty_winner_X / penalty_draw, then time_over. With pen_coach_moves_players the referee
// puts badly placed players where they belong; otherwise misplacement is a penalty foul.
#pragma once

#include <set>

#include "server/referee/referee.hpp"

namespace fuzzball::server {

bool isPenaltyMode(core::PlayMode m);

class PenaltyRule : public Rule {
public:
    void analyse(GameControl& g, RefereeMemory& m) override;
    void ballKicked(GameControl& g, RefereeMemory& m, const Player& p) override;
    void ballCaught(GameControl& g, RefereeMemory& m, const Player& goalie) override;
    void playModeChanged(GameControl& g, RefereeMemory& m, core::PlayMode mode) override;

private:
    void start(GameControl& g);
    void nextKick(GameControl& g);
    void score(GameControl& g, Side side);
    void miss(GameControl& g, Side side);
    void foul(GameControl& g, Side side);
    void checkResult(GameControl& g);
    bool playersPlaced(const World& w, Side side) const;
    void placePlayers(GameControl& g, Side side);
    void placeTakerTeam(GameControl& g);
    void placeOtherTeam(GameControl& g);
    const Player* candidateTaker(const World& w) const;
    void handleTimeout(GameControl& g, bool left_ok, bool right_ok);
    void handleTimer(GameControl& g, bool left_ok, bool right_ok);
    std::set<int>& taken(Side side) { return side == Side::Left ? taken_l_ : taken_r_; }
    const std::set<int>& taken(Side side) const { return side == Side::Left ? taken_l_ : taken_r_; }

    bool started_ = false;
    bool time_over_ = false;
    int timer_ = -1;
    int kicks_ = 0;           // kicks taken by both sides
    Side field_side_ = Side::Left;   // the goal used
    Side taker_side_ = Side::Left;   // side taking the current kick
    int last_taker_ = -1;     // World::players index of the player who kicked this attempt
    std::set<int> taken_l_, taken_r_;  // uniform numbers that have taken a kick this round
    core::Vec2 prev_ball_{0.0, 0.0};
};

}  // namespace fuzzball::server
