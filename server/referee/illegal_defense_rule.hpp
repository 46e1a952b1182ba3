// Illegal defense (rcssserver 19's IllegalDefenseRef, on when illegal_defense_number > 0):
// in play_on, with the ball in a team's half and the other team the last to kick or tackle it,
// illegal_defense_number or more of that team's players (the goalie too) standing in the zone
// in front of their goal (x within illegal_defense_dist_x of the goal line, |y| below half of
// illegal_defense_width) for illegal_defense_duration analyses in a row is illegal_defense_X:
// the ball to (-+41.5, 0), the usual 30-cycle wait (InfringementRule, 5.5 m clearing), then
// free_kick for the other team. The run starts again whenever fewer stand in the zone; it is
// neither reset nor counted outside play_on. Kicks of both teams in one cycle leave nobody the
// last kicker.
#pragma once

#include "server/referee/referee.hpp"

namespace fuzzball::server {

class IllegalDefenseRule : public Rule {
public:
    void analyse(GameControl& g, RefereeMemory& m) override;
    void ballKicked(GameControl& g, RefereeMemory& m, const Player& p) override;

private:
    // Players of `side` in their zone now, 0 unless the other side kicked last and the ball
    // is in `side`'s half.
    int countInZone(const World& w, Side side) const;
    // One analysis of `side`: counts the run on, calls it when it is long enough.
    void judge(GameControl& g, Side side, int& run);
    Side last_kicker_side_ = Side::Neutral;  // Neutral: nobody (or both teams in the last kick's cycle)
    int last_kick_time_ = -1;
    int left_run_ = 0;   // analyses in a row with enough left players in the zone
    int right_run_ = 0;
};

}  // namespace fuzzball::server
