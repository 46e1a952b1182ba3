// Replays a recorded scenario through the server: the state of step k from truth.jsonl put
// into its world, the commands of step k from scenario.json sent as datagrams, one step of
// Simulation::step, compared with truth at k+1. Also runs free (no re-sync) over a range of
// steps, to see errors accumulate.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "server/physics/physics.hpp"
#include "tests/server/physics/trace_data.hpp"

namespace fuzzball::server::physics::testing {

// The quantities compared, in table order.
enum Quantity {
    kPos,
    kVel,
    kBody,
    kNeck,
    kStamina,
    kEffort,
    kRecovery,
    kCapacity,
    kBallPos,
    kBallVel,
    kQuantityCount
};
const char* quantityName(int q);
// Allowed error for a truth value (the printed 6 significant digits add their rounding).
double tolerance(int q, double truth_value);

struct Mismatch {
    int step = 0;      // the step whose commands were applied (compared with truth at step + 1)
    std::string what;  // "l1 pos" ...
    double error = 0.0;
    double allowed = 0.0;
};

struct ReplayReport {
    std::string scenario;
    int compared = 0;
    std::map<std::string, int> skipped;  // reason -> steps
    double worst[kQuantityCount] = {};
    int worst_step[kQuantityCount] = {};
    std::vector<Mismatch> mismatches;
    std::vector<int> compared_steps;
    // Steps compared only because the trainer's moves of that step were applied first.
    int with_trainer_moves = 0;
    double worst_budget_use = 0.0;  // noise-bound mode: max error / allowed
};

// A recorded goal-post bounce, explained by a noise draw: the smallest error of our post
// handling over all noise vectors the server could have drawn in that step.
struct PostBounce {
    int step = 0;
    std::string who;
    double max_noise = 0.0;  // player_rand * |v|
    double noise = 0.0;      // the best draw's length
    double residual = 0.0;   // max(position error, velocity error) for the best draw
};

class ReplayServer;

class Replayer {
  public:
    explicit Replayer(const Recording& rec);

    // One-step replay of every step: re-synced from truth before each step.
    ReplayReport replayOneStep();
    // From truth at `first`, run steps first..last-1 without re-syncing and compare each
    // result; commands and trainer moves are applied as in the recording.
    ReplayReport freeRun(int first, int last);
    // For the default-noise recordings: one-step replay of a noise-free prediction; each
    // result must lie within the noise the server could have drawn (player_rand·|v|,
    // ball_rand·|v|, kick max_rand, ±player_rand of a turn) plus the usual tolerance.
    // Stamina, effort, recovery and capacity are noise-free and compared as before.
    ReplayReport replayWithNoiseBounds();
    // Every player step flagged post_collide in the recording (noisy scenarios).
    std::vector<PostBounce> explainPostBounces();

  private:
    ReplayReport run(int first, int last, bool carry, bool bounds);
    void sendCommands(ReplayServer& sim, int k) const;
    std::string noiseSkipReason(const ReplayServer& sim, const TruthStep& next) const;
    void compare(const ReplayServer& sim, const TruthStep& next, int k, ReplayReport& report) const;

    const Recording& rec_;
};

// Consecutive runs of steps with no trainer command and nothing skipped in `report`, as
// [first, last) ranges of at least `min_len` steps.
std::vector<std::pair<int, int>> freeSegments(const ReplayReport& report, const Recording& rec,
                                              int min_len);

// One line per scenario for the conformance table.
std::string formatTableHeader();
std::string formatTableRow(const ReplayReport& r);

}  // namespace fuzzball::server::physics::testing
