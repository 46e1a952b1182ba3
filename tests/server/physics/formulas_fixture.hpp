// The fixture of the formula tests: v19 defaults, type 0, noise off unless asked for.
#pragma once

#include "server/physics/physics.hpp"

namespace fuzzball::server::physics::testing {

struct Fixture {
    core::ServerParams sp;
    core::PlayerType type;
    PlayerBody p;
    BallBody ball;
    Rng rng{42};

    explicit Fixture(bool noise = false) {
        if (!noise) {
            sp.player_rand = 0.0;
            sp.ball_rand = 0.0;
            sp.kick_rand = 0.0;
        }
        type = core::defaultPlayerType(sp);
        p.type = &type;
    }
    void step() {
        applyLegs(p, sp, rng);
        movePlayer(p, sp, rng, nullptr);
    }
};

}  // namespace fuzzball::server::physics::testing
