// The state of one simulated game: parameters, player types, 22 player slots, the ball,
// clock, play mode, teams and the game's random generator (seeded from --seed). Plain data
// owned by a Simulation; several worlds may live in one process.
#pragma once

#include <array>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "core/params.hpp"
#include "core/play_mode.hpp"
#include "server/physics/bodies.hpp"
#include "server/world/player.hpp"

namespace fuzzball::server {

struct Team {
    std::string name;  // empty: no team on this side yet
    std::string coach_name;  // the online coach's name from its init, if any
    int score = 0;
    int pen_score = 0, pen_miss = 0;
    bool pen_won = false;  // won the coin toss after a drawn shoot-out (pen_random_winner)
};

struct World {
    core::ServerParams sp;
    core::PlayerParams pp;
    std::vector<core::PlayerType> types;
    std::array<Player, 22> players;  // index = side_index * 11 + unum - 1
    BallBody ball;
    int time = 0;
    int stoppage = 0;
    core::PlayMode mode = core::PlayMode::BeforeKickOff;
    std::array<Team, 2> teams;
    std::mt19937 rng;
    int ball_holder = -1;  // index of the goalie holding the ball, or -1
    // The side taking the current or next kick-off / set play (+1, -1; 0 after a drop ball):
    // the other side is kept 9.15 m away (rcssserver's kick-off side, left at start).
    int kick_off_side = 1;
    // The catch happened in this think phase: in the next step the goalie still collides with
    // the ball like any player (rcssserver reports (collision (ball)) then, goalie_catch).
    bool ball_just_caught = false;

    World(const core::ServerParams& s, const core::PlayerParams& p, unsigned seed);
    // Bodies point into `types`: a world stays where it was built.
    World(const World&) = delete;
    World& operator=(const World&) = delete;

    static int index(int side, int unum) { return (side > 0 ? 0 : 11) + unum - 1; }
    Player& player(int side, int unum) { return players[index(side, unum)]; }
    const core::PlayerType& type(int id) const { return types.at(id); }
    // Side (+1/-1) of a team name, or 0.
    int sideOfTeam(const std::string& name) const;
    void setType(Player& p, int type_id);
};

// Modes in which the clock stops but objects move (reference 4.1).
bool isStoppedMode(core::PlayMode m);
// Modes in which kicks have no effect (reference 3.3 kick).
bool kickForbidden(core::PlayMode m);

}  // namespace fuzzball::server
