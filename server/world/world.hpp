// The state of one simulated game: parameters, player types, 22 player slots, the ball,
// clock, play mode, teams and the game's random streams (keyed by --seed, noise.hpp). Plain data
// owned by a Simulation; several worlds may live in one process.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/params.hpp"
#include "core/play_mode.hpp"
#include "server/physics/bodies.hpp"
#include "server/physics/physics.hpp"
#include "server/physics/random.hpp"
#include "server/world/noise.hpp"
#include "server/world/player.hpp"

namespace fuzzball::server {

struct Team {
    std::string name;  // empty: no team on this side yet
    std::string coach_name;  // the online coach's name from its init, if any
    int score = 0;
    int pen_score = 0, pen_miss = 0;
    bool pen_won = false;  // won the coin toss after a drawn shoot-out (pen_random_winner)
    // The online coach's freeform says: how many were taken, how many may be (-1: no limit;
    // say_coach_cnt_max, more every game length), and those not yet heard (CLANG says wait
    // clang_mess_delay cycles in play_on).
    int freeform_said = 0;
    int freeform_allowed = 0;
    struct CoachMessage {
        int time_recv;
        std::string text;  // TEXT of (freeform "TEXT")
    };
    std::vector<CoachMessage> coach_queue;
};

struct World {
    core::ServerParams sp;
    core::PlayerParams pp;
    std::vector<core::PlayerType> types;
    std::array<Player, 22> players;  // index(side, unum): the left team first
    BallBody ball;
    int time = 0;
    int stoppage = 0;
    core::PlayMode mode = core::PlayMode::BeforeKickOff;
    int last_play_on_start = 0;  // time of the last change to play_on (the coach's windows)
    std::array<Team, 2> teams;
    unsigned seed = 0;
    // Steps since the start (Simulation::step counts them): with the seed, the key of every
    // random draw made in that step or in the think phase after it.
    std::uint64_t steps = 0;
    int trainer_moves = 0;  // trainer moves in this think phase (their collisions' sub key)
    int ball_holder = -1;  // index of the goalie holding the ball, or -1
    // The side taking the current or next kick-off / set play (Neutral after a drop ball):
    // the other side is kept 9.15 m away (rcssserver's kick-off side, left at start).
    Side kick_off_side = Side::Left;
    // The penalty shoot-out's goal and first taker given from outside, to
    // replay an rcssserver recording (its draws come from a clock-seeded generator); Neutral: drawn.
    Side penalty_goal = Side::Neutral;
    Side penalty_first = Side::Neutral;
    // The match's weather (rcssserver's Weather): wind_force / wind_dir / wind_rand, or drawn
    // once with wind_random; turned round at every half time.
    physics::Wind wind;
    // Keepaway's reset spots given from outside, to replay an rcssserver recording (its spots
    // come from a clock-seeded generator): per game time of a reset, the spot of each player
    // index listed (the others are drawn). Empty: every spot drawn.
    std::map<int, std::map<int, core::Vec2>> keepaway_spots;

    World(const core::ServerParams& s, const core::PlayerParams& p, unsigned seed);
    // Bodies point into `types`: a world stays where it was built.
    World(const World&) = delete;
    World& operator=(const World&) = delete;

    // The random stream for `purpose` concerning `object` (a player index, or -1) in the
    // current step: the same key gives the same numbers, whatever was drawn before.
    physics::Rng noise(Noise purpose, int object = -1, int sub = 0) const {
        using physics::Rng;
        std::uint64_t k = Rng::mix(seed + 0x6a09e667f3bcc909ull);
        k = Rng::mix(k ^ steps);
        k = Rng::mix(k ^ (static_cast<std::uint64_t>(purpose) << 32 | static_cast<std::uint32_t>(object + 1)));
        return Rng(Rng::mix(k ^ static_cast<std::uint64_t>(sub)));
    }

    static int index(Side side, int unum) { return (side == Side::Left ? 0 : 11) + unum - 1; }
    Player& player(Side side, int unum) { return players[index(side, unum)]; }
    Team& team(Side side) { return teams[side == Side::Left ? 0 : 1]; }
    const Team& team(Side side) const { return teams[side == Side::Left ? 0 : 1]; }
    const core::PlayerType& type(int id) const { return types.at(id); }
    // The side of a team name, or Neutral.
    Side sideOfTeam(const std::string& name) const;
    void setType(Player& p, int type_id);
};

// Modes in which the clock stops but objects move (reference 4.1).
bool isStoppedMode(core::PlayMode m);
// Modes in which kicks have no effect (reference 3.3 kick).
bool kickForbidden(core::PlayMode m);

}  // namespace fuzzball::server
