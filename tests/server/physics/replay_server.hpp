// The server the replay runs: a fuzzball Simulation with the recording's parameters, its
// players and trainer connected as clients. Between steps the state of a truth line is put
// into its world; the recorded commands go in as datagrams (the server's own command rules,
// trainer commands and referee), and Simulation::step makes the step, so the replay checks
// the server's own step order, not a copy of it.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "server/simulation.hpp"
#include "tests/server/physics/trace_data.hpp"

namespace fuzzball::server::physics::testing {

bool startsWith(const std::string& s, const char* prefix);
// The velocity a body's _inc reaches before the noise: capped acceleration, then capped speed.
Vec2 velocityBeforeNoise(Vec2 vel, Vec2 accel, double max_accel, double max_speed);

class ReplayServer {
public:
    struct Player {
        ScenarioPlayer info;
        ClientId client = kNoClient;
        int index = -1;  // World::players
        // Noise-bound mode: how far the recorded (noisy) result may lie from our noise-free one.
        double body_budget = 0.0;     // rad
        double pos_budget = 0.0;      // m
        bool random_outcome = false;  // a tackle / catch whose success is a real draw
    };

    // With noise bounds the server runs noise-free (noise parameters and kick_rand at 0),
    // while the recorded ones (rec.init.sp, the recorded types) give the bounds.
    ReplayServer(const Recording& rec, bool noise_bounds);
    ~ReplayServer();
    ReplayServer(const ReplayServer&) = delete;
    ReplayServer& operator=(const ReplayServer&) = delete;

    // Bodies, ball, play mode (and the goalie holding the ball) and clock of a truth line.
    void load(const TruthStep& t);
    // Only the play mode of a truth line (a free run keeps its own bodies).
    void loadMode(const TruthStep& t);
    // Clears the notes of the last step (skip, trainer_moved, collided, budgets).
    void beginStep();
    void trainerCommand(const std::string& text);
    void playerCommand(Player& p, const std::string& text);
    // Simulation::step, then the sensor phase (which ends the cycle's per-cycle flags).
    void step();

    std::vector<Player> players;  // scenario order (the order commands are sent)
    Player* find(char side, int unum);
    const PlayerBody& body(const Player& p) const;
    const BallBody& ball() const;
    // The current mode as a fullstate pmode name.
    std::string mode() const;
    const core::ServerParams& params() const;  // the server's (noise-free with bounds)
    // A player's body after the step's leg phase, before the movement (the noise bounds).
    PlayerBody afterLegs(const Player& p) const;

    std::string skip;  // why this step cannot be compared ("" = comparable)
    bool trainer_moved = false;
    bool collided = false;  // the step's collision resolution separated something
    double ball_accel_budget = 0.0;
    double ball_pos_budget = 0.0;

private:
    World& world();
    const World& world() const;
    void kickBudget(const Player& p, const core::Sexp& c, const core::Vec2& accel_before);
    void tackleBudget(Player& p, const core::Sexp& c);
    void catchOutcome(Player& p);
    void computeBudgets();

    const Recording& rec_;
    const bool bounds_;
    std::vector<core::PlayerType> rec_types_;  // with the recorded kick_rand
    std::unique_ptr<Outbox> outbox_;
    std::unique_ptr<Simulation> sim_;
};

}  // namespace fuzzball::server::physics::testing
