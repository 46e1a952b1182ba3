// The part of the server the replay needs besides the physics: players with their command
// slots and counters (tackle cycles, catch ban, goalie moves), the trainer's moves, the
// play-mode conditions of kick / tackle / catch / move, and the step in rcssserver's order
// (Stadium::step). State is loaded from a truth line; commands are the recorded strings.
#pragma once

#include <string>
#include <vector>

#include "core/commands/command_slots.hpp"
#include "core/sexp.hpp"
#include "server/physics/physics.hpp"
#include "tests/server/physics/trace_data.hpp"

namespace fuzzball::server::physics::testing {

bool startsWith(const std::string& s, const char* prefix);
// Play modes by the fullstate pmode name ("goalie_catch_ball_l" is free_kick_l with the
// goalie holding the ball).
bool kickFaultMode(const std::string& pm);
bool tackleFrozenBall(const std::string& pm);
bool keepsPlayersAnywhere(const std::string& pm);  // no placePlayersInField in these modes
bool freeKickMode(const std::string& pm);

struct ReplaySim {
    struct Player {
        ScenarioPlayer info;
        PlayerBody body;
        int tackle_cycles = 0;
        int catch_ban = 0;
        int moves_since_catch = 0;
        core::CommandSlots slots;  // the server's rule of which commands share a cycle
        // Noise-bound mode: how far the recorded (noisy) result may lie from our noise-free one.
        double body_budget = 0.0;     // rad
        double pos_budget = 0.0;      // m
        bool random_outcome = false;  // a tackle / catch whose success is a real draw
    };

    const Recording& rec;
    // With noise bounds the prediction runs noise-free: noise parameters and kick_rand at 0,
    // while the recorded ones (rec.init.sp, rec_types) give the bounds.
    const bool bounds;
    core::ServerParams sp;
    std::vector<core::PlayerType> types;
    const std::vector<core::PlayerType>& rec_types;
    double ball_accel_budget = 0.0;
    double ball_pos_budget = 0.0;
    bool collided = false;  // the step's collision resolution separated something
    Rng rng{1};
    BallBody ball;
    std::vector<Player> players;     // scenario order (the order commands are sent)
    std::vector<Player*> by_number;  // the server's fixed order: left by unum, then right
    std::string mode;
    std::string skip;  // why this step cannot be compared ("" = comparable)
    bool trainer_moved = false;

    ReplaySim(const Recording& r, const std::vector<core::PlayerType>& t, bool noise_bounds);

    Player* find(char side, int unum);

    bool holder_released = false;  // a kick, tackle or trainer ball move frees the ball

    const PlayerBody* holder();

    std::vector<PlayerBody*> bodies();

    void load(const TruthStep& t);

    // ---- trainer ----

    void trainerCommand(const std::string& text);

    void trainerMove(const core::Sexp& c);

    // ---- players ----

    bool anyOpponentKickable(const Player& self);

    void playerCommand(Player& p, const std::string& text);

    static double num(const core::Sexp& s, double fallback = 0.0);

    void playerCommand(Player& p, const core::Sexp& c);  // the slot rule, then one of:
    void kickCommand(Player& p, const core::Sexp& c);
    void tackleCommand(Player& p, const core::Sexp& c);
    void catchCommand(Player& p, const core::Sexp& c);
    void moveCommand(Player& p, const core::Sexp& c);  // takes the slot only if allowed

    // ---- noise bounds ----

    // The velocity _inc reaches before the noise: capped acceleration, then capped speed.
    static Vec2 velocityBeforeNoise(Vec2 vel, Vec2 accel, double max_accel, double max_speed) {
        if (accel.x() == 0.0 && accel.y() == 0.0) return vel;
        if (accel.norm() > max_accel) accel *= max_accel / accel.norm();
        vel += accel;
        if (vel.norm() > max_speed) vel *= max_speed / vel.norm();
        return vel;
    }

    void computeBudgets();

    // ---- Stadium::step ----

    void simulate();
};

}  // namespace fuzzball::server::physics::testing
