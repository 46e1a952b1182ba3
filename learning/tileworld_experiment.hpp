// The thesis's Tileworld experiment (section 4.1): many independent games per
// algorithm, fresh vectors each game, reinforcement averaged per 10-step bin.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "learning/activity_vectors.hpp"
#include "learning/learner_params.hpp"
#include "learning/tileworld.hpp"

namespace fuzzball::learning {

inline constexpr int kBinSteps = 10;

struct ExperimentConfig {
    std::vector<std::string> algorithms{"q", "phc", "wolf", "pdwolf"};
    std::vector<int> labels{3};
    int games = 2000;
    int steps = 200;  // a positive multiple of kBinSteps
    std::uint64_t seed = 1;
    int threads = 1;
    LearnerParams params;
    TileworldConfig world;
};

struct CurvePoint {
    int bin = 0;             // 1-based; bin b covers steps 10(b-1)+1 .. 10b
    double meanReward = 0;   // reinforcement points gathered in the bin, mean over games
    double ci95 = 0;
};

// One algorithm at one label count.
struct RunResult {
    std::string algorithm;
    int labels = 0;
    std::vector<CurvePoint> curve;
    double meanLast50 = 0;   // points per 10 steps over the last 50 steps, mean over games
    double ci95Last50 = 0;
    double seconds = 0;      // wall-clock time of the run
};

// Seeds: the world of game g is seeded from (seed, g) only, so every algorithm and
// label count meets the same initial worlds (common random numbers); the learner's
// own generator (used only for Selection::Sample) from (seed, algorithm name,
// labels, g). Results do not depend on the thread count or the algorithm order.
std::uint64_t worldSeed(std::uint64_t seed, int game);
std::uint64_t agentSeed(std::uint64_t seed, const std::string& algorithm, int labels, int game);

// Reference policies accepted besides the learners: "nearest" (always pursue the
// closest reward) and "random" (a uniformly random reward each step). No learning.
bool isTileworldBaseline(const std::string& name);

// Reinforcement per bin of one game. If finalVectors is given, the learner's vectors
// at the end of the game are stored there (activity "tileworld" of a vector file).
std::vector<double> playGame(const std::string& algorithm, int labels, const ExperimentConfig& config,
                             int game, ActivityVectors* finalVectors = nullptr);

// Progress: run index, runs in total, games done in this run.
using ExperimentProgress = std::function<void(std::size_t run, std::size_t runs, int gamesDone)>;

// Runs every (labels, algorithm) pair; validates the config first (throws
// std::invalid_argument). progress, if given, is called from the calling thread.
std::vector<RunResult> runExperiment(const ExperimentConfig& config,
                                     const ExperimentProgress& progress = {});

}  // namespace fuzzball::learning
