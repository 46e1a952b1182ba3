// rcssserver's CatchRef (reference 5.5): a catch or punch outside the goalie's penalty area is
// a catch fault; a catch of a ball his own team played last is a back pass (back_passes),
// unless the goalie played it himself after an opponent, or a teammate's kick and the catch
// came in the same cycle; a held ball taken out of the area is a catch fault too. The referee
// remembers the last two players who kicked the ball; both
// teams touching it in one cycle, a catch and every mode change but play_on forget them.
#pragma once

#include "server/referee/referee.hpp"

namespace fuzzball::server {

class CatchRule : public Rule {
public:
    void analyse(GameControl& g, RefereeMemory& m) override;
    void ballKicked(GameControl& g, RefereeMemory& m, const Player& p) override;
    void ballTouched(GameControl& g, RefereeMemory& m, const Player& p) override;
    void ballCaught(GameControl& g, RefereeMemory& m, const Player& goalie) override;
    void ballPunched(GameControl& g, RefereeMemory& m, const Player& goalie) override;
    void playModeChanged(GameControl& g, RefereeMemory& m, core::PlayMode mode) override;

private:
    struct Kicker {
        int index = -1;  // World::players index, -1: nobody
        Side side = Side::Neutral;
    };
    // Notes a touch by `p`'s team; both teams in one cycle: nobody passed the ball back.
    void teamTouched(const Player& p);
    // The last kicker is a teammate of `goalie` and nothing exempts the catch.
    bool backPass(const World& w, const Player& goalie, bool punch) const;
    void forgetKickers();
    void callBackPass(GameControl& g, Side side);
    void callCatchFault(GameControl& g, Side side);
    Kicker last_;
    Kicker before_last_;
    int last_kick_time_ = -1;
    bool left_touched_ = false;   // this cycle
    bool right_touched_ = false;
};

}  // namespace fuzzball::server
