// The figures scripts/strength.sh reports for one game log, seen from one team: goals,
// shots (on target), possession, where the ball was, clumping of its field players, its
// goalie's saves and the lowest stamina of its field players.
#pragma once

#include <string>

#include "core/rcg/rcg_reader.hpp"
#include "core/result.hpp"

namespace fuzzball::tools {

struct StatsOptions {
    std::string team = "Fuzzball";
    double clump_distance_m = 2.0;  // two field players this close ...
    int clump_cycles = 20;          // ... for longer than this (open play) form a clump
};

struct GameStats {
    std::string us, them;
    bool left = true;
    int cycles = 0;  // last show time
    int goals_for = 0, goals_against = 0;
    int shots_for = 0, shots_against = 0;
    int on_target_for = 0, on_target_against = 0;
    int saves = 0;  // shots against on target that did not end in a goal
    int play_on_cycles = 0;
    double possession = 0.0;  // share of play_on cycles in which we touched the ball last
    // Share of play_on cycles with the ball in our third / the middle / their third.
    double ball_own_third = 0.0, ball_mid_third = 0.0, ball_their_third = 0.0;
    int clumps = 0;             // runs of two of our field players too close for too long
    double min_stamina = 0.0;   // lowest stamina of our field players (play_on)
    int low_stamina_cycles = 0; // player-cycles below the recovery threshold (play_on)

    double saveRate() const {
        return on_target_against > 0 ? static_cast<double>(saves) / on_target_against : 1.0;
    }
};

core::Result<GameStats> computeStats(const core::rcg::GameLog& log, const StatsOptions& opt);

// One CSV row (and its header) of the figures above.
std::string csvHeader();
std::string csvRow(const GameStats& s);

}  // namespace fuzzball::tools
