// What each random draw of the server is for. Every draw comes from a stream keyed by the
// game's seed, the step, one of these purposes and the object it concerns (World::noise), so
// the draw a command, a sensor or a referee call gets depends on the game's state only, not
// on the order in which the players' datagrams arrive or on how many draws came before it.
#pragma once

#include <cstdint>

namespace fuzzball::server {

enum class Noise : std::uint32_t {
    Legs = 1,         // step: a leg dash's rotation (object: player index)
    MovePlayer,       // step: movement noise and post bounces (player index)
    MoveBall,         // step: the ball's movement noise
    Collisions,       // collision resolution (-1: the step's; a player index: after his move;
                      // sub: the n-th trainer move of the cycle)
    Turn,             // (turn): player index
    Kick,             // (kick): player index
    Catch,            // (catch): player index
    Tackle,           // (tackle): player index
    Foul,             // the referee judging a tackle: tackler's index
    Placement,        // the referee's random placements
    Penalty,          // shoot-out coin tosses (sub: which)
    See,              // a see message: observer's index
    Hear,             // which of several says a player hears: listener's index
    Weather,          // the match's wind, drawn once at the start with wind_random
};

}  // namespace fuzzball::server
