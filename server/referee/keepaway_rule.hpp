// Keepaway (rcssserver 19's KeepawayRef, server::keepaway): the left team keeps the ball
// inside a keepaway_length x keepaway_width rectangle round the centre, the right team tries
// to take it. The first play_on resets the field; in play_on an episode ends when the ball
// leaves the rectangle or when the takers have had the ball (a taker within kickable_area of
// it) in 4 analyses since a keeper last had it alone. Then the referee says
// `training Keepaway 1` and resets the field: the keepers near the rectangle's corners in
// turn from a random one, the takers near (-length/2, width/2), each up to 3 m inside at
// random, at rest; the ball at (-length/2 + 4, -width/2 + 4); everyone recovered.
#pragma once

#include "server/referee/referee.hpp"

namespace fuzzball::server {

class KeepawayRule : public Rule {
public:
    void analyse(GameControl& g, RefereeMemory& m) override;
    void playModeChanged(GameControl& g, RefereeMemory& m, core::PlayMode mode) override;

    static constexpr int kTurnoverTime = 4;

private:
    bool ballInArea(const World& w) const;
    // Counts the takers' time on, or resets it when a keeper alone has the ball.
    void countPossession(const World& w);
    void endEpisode(GameControl& g);
    void resetField(GameControl& g);
    int episode_ = 0;    // 0 until the first play_on
    int keepers_ = 0;    // left players at the first play_on
    int take_time_ = 0;  // analyses in which the takers had the ball
};

// Where resetField puts player `index` (World::players) when World::keepaway_spots does not
// say: `corner` 0..2 for a keeper (the rectangle's bottom-left, bottom-right, top-right corner,
// 3 m inside at most; any other: within 1 m of the centre), the top-left corner for a taker.
core::Vec2 keepawaySpot(const World& w, Side side, int corner, physics::Rng& rng);

}  // namespace fuzzball::server
