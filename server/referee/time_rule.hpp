// The clock rule (rcssserver's TimeRef, reference 5.2): half time, time over after the
// normal halves when the score differs, extra halves (kick-off alternating) when drawn,
// then the penalty shoot-out (PenaltyRule) or time_up; time_up_without_a_team once normal
// time is over with a side missing; golden goal.
#pragma once

#include "server/referee/referee.hpp"

namespace fuzzball::server {

class TimeRule : public Rule {
public:
    void analyse(GameControl& g, RefereeMemory& m) override;

private:
    int half_count_ = 0;  // half-time calls so far
};

}  // namespace fuzzball::server
