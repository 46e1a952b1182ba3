// A whole game in one process: a Simulation plus two teams of the scripted players of
// tools/scripted_team, connected through an in-memory outbox instead of UDP, in synch mode.
// Every message a client gets is parsed and fed to its player; each (think) is answered with
// the player's commands and (done) in a fixed client order, so a game is a pure function of
// the options and the seed (the determinism tests rely on that). shuffleAnswers(n) delivers
// them in an order drawn from n instead, as 22 processes answering over UDP would.
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <unistd.h>

#include "server/simulation.hpp"
#include "tools/scripted_team/scripted_player.hpp"

namespace fuzzball::server::testing {

class ScriptedMatch : public Outbox {
public:
    ScriptedMatch(const SimulationOptions& options, const std::string& left, const std::string& right,
                  int players_per_side = 11);
    ~ScriptedMatch() override;

    // One cycle: step, sensors, think, the players' answers. false once the game is over
    // (auto_mode) or `max_steps` steps were made.
    bool cycle();
    // Plays until the game is over or after max_steps; returns the steps made.
    int play(int max_steps);

    Simulation& sim() { return *sim_; }
    // Everything player `id` (1..22: left 1-11, right 12-22) received, if kept.
    const std::vector<std::string>& received(int id) const;
    void keepMessages(bool on) { keep_ = on; }
    // A trainer (offline coach, eye off: the cycle never waits for it) for tests that steer
    // the game; trainer() sends it one command, executed at once. The replies are dropped.
    bool connectTrainer();
    void trainer(const std::string& command);
    int steps() const { return steps_; }
    // The answers of each cycle in a random order drawn from `seed` (0: client order).
    void shuffleAnswers(unsigned seed) {
        shuffle_ = seed != 0;
        order_rng_.seed(seed);
    }
    // An extra datagram from player `id` (1..22) delivered after the answers of step `step`.
    void inject(int step, int id, const std::string& text) { injected_[step].emplace_back(id, text); }

    void send(ClientId client, std::string_view message) override;

private:
    void deliver(ClientId id, const std::string& text);

    std::unique_ptr<Simulation> sim_;
    std::map<ClientId, std::unique_ptr<tools::ScriptedPlayer>> players_;
    std::map<ClientId, std::vector<std::string>> inbox_;
    std::map<ClientId, std::vector<std::string>> kept_;
    bool keep_ = false;
    static constexpr ClientId kTrainer = 100;  // above the 22 player ids
    int steps_ = 0;
    bool shuffle_ = false;
    std::mt19937 order_rng_;
    std::map<int, std::vector<std::pair<ClientId, std::string>>> injected_;
};

// An empty folder for one test's logs, unique to this process.
inline std::filesystem::path freshDir(const std::string& name) {
    namespace fs = std::filesystem;
    fs::path d = fs::temp_directory_path() / ("fuzzball_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
}

// A seeded synch-mode game that ends by itself (auto_mode) and writes its game and text logs
// into `dir`; each test adds what it is about.
inline SimulationOptions loggedGame(const std::filesystem::path& dir, unsigned seed) {
    SimulationOptions o;
    o.seed = seed;
    o.pp.random_seed = 1;
    o.sp.synch_mode = true;
    o.sp.auto_mode = true;
    o.sp.game_logging = true;
    o.sp.game_log_dir = dir.string();
    o.sp.text_log_dir = dir.string();
    return o;
}

}  // namespace fuzzball::server::testing
