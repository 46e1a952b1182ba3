// When a player on the classic see timing (not in synch_see: protocols before 18 unless they
// ask for it) may get a see message. rcssserver calls its visual sender every quarter
// send_step (37.5 ms) of a clock that advances in 10 ms ticks and restarts after lcm_step
// (300 ms, three simulation steps); a player's counter then decides (change_view sets how many
// ticks between two see messages). This class replays that clock once and tells, for each
// step, how many milliseconds after it each of its ticks comes.
#pragma once

#include <vector>

#include "core/params.hpp"

namespace fuzzball::server {

class VisualClock {
public:
    explicit VisualClock(const core::ServerParams& sp);

    // Milliseconds after the step (0: right after its sensors) of the ticks up to the next
    // step, for the step counted `step` from the server's start.
    const std::vector<int>& ticksAfter(long step) const;
    // The first step of the game (the clock leaving 0) is put at `position` of the period
    // (conformance replays take it from the recording: rcssserver's own position depends on
    // how many steps it ran before kick-off).
    void pin(long step, int position);
    int stepsPerPeriod() const { return static_cast<int>(ticks_.size()); }

private:
    std::vector<std::vector<int>> ticks_;  // per step of the period
    long offset_ = 0;
};

}  // namespace fuzzball::server
