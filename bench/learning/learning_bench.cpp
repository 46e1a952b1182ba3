// Cost of one FSA decision (memberships of 5 candidates + choice), of each learner's
// update, and Tileworld throughput. Run: build/bin/fuzzball-bench-learning
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "learning/fuzzy_state_space.hpp"
#include "learning/learner_factory.hpp"
#include "learning/tileworld.hpp"
#include "learning/tileworld_experiment.hpp"

namespace fl = fuzzball::learning;

namespace {

constexpr std::size_t kActions = 5;

// Crisp states of 5 candidates drawn once, so the loop measures only the learner.
struct Decision {
    explicit Decision(int labels)
        : space(fl::Tileworld::fuzzyVariables(labels)), set(space.size(), kActions), next(space.size(), kActions) {
        std::mt19937_64 rng(1);
        std::uniform_real_distribution<double> u(0.0, 1.0);
        for (std::size_t a = 0; a < kActions; ++a) {
            crisp.push_back({1.0 + 25.0 * u(rng), 20.0 + 80.0 * u(rng), -4.0 + 14.0 * u(rng), -6.0 * u(rng)});
        }
        fill(set);
        fill(next);
    }
    void fill(fl::CandidateSet& s) const {
        for (std::size_t a = 0; a < kActions; ++a) space.fill(s, a, crisp[a].data());
    }
    fl::FuzzyStateSpace space;
    fl::CandidateSet set;
    fl::CandidateSet next;
    std::vector<std::vector<double>> crisp;
};

void membership(benchmark::State& state) {
    const Decision d(static_cast<int>(state.range(0)));
    fl::CandidateSet set(d.space.size(), kActions);
    for (auto _ : state) {
        d.fill(set);
        benchmark::DoNotOptimize(set.mu(4)[0]);
    }
    state.SetLabel("5 candidates, K=" + std::to_string(d.space.size()));
}

// Memberships of all candidates plus the learner's choice: one decision.
void decision(benchmark::State& state, const char* algorithm) {
    const Decision d(static_cast<int>(state.range(0)));
    auto learner = fl::makeLearner(algorithm, d.space.labels(), 4, kActions);
    fl::CandidateSet set(d.space.size(), kActions);
    std::mt19937_64 rng(1);
    for (auto _ : state) {
        d.fill(set);
        benchmark::DoNotOptimize(learner->choose(set, rng));
    }
    state.SetLabel(std::string(algorithm) + ", 5 candidates, K=" + std::to_string(d.space.size()));
}

// One learning step: max Q over the next candidates plus update().
void update(benchmark::State& state, const char* algorithm) {
    Decision d(static_cast<int>(state.range(0)));
    fl::LearnerParams params;
    params.alpha = 0.01;  // keeps q bounded over millions of repeated steps
    auto learner = fl::makeLearner(algorithm, d.space.labels(), 4, kActions, params);
    std::size_t a = 0;
    for (auto _ : state) {
        learner->update(d.set, a, -1.0, learner->maxQ(d.next));
        a = (a + 1) % kActions;
    }
    benchmark::DoNotOptimize(learner->vectors().q[0]);
    state.SetLabel(std::string(algorithm) + ", K=" + std::to_string(d.space.size()));
}

// Whole 200-step games: world step, 5 observations, decision and update per step.
void tileworldGame(benchmark::State& state, const char* algorithm) {
    fl::ExperimentConfig config;
    config.steps = 200;
    int game = 0;
    const int labels = static_cast<int>(state.range(0));
    for (auto _ : state) benchmark::DoNotOptimize(fl::playGame(algorithm, labels, config, game++));
    state.SetItemsProcessed(state.iterations() * config.steps);  // items = steps
    state.SetLabel(std::string(algorithm) + ", 200 steps, " + std::to_string(labels) + " labels");
}

}  // namespace

BENCHMARK(membership)->Arg(3)->Arg(5);
BENCHMARK_CAPTURE(decision, q, "q")->Arg(3)->Arg(5);
BENCHMARK_CAPTURE(decision, phc, "phc")->Arg(3)->Arg(5);
BENCHMARK_CAPTURE(update, q, "q")->Arg(3)->Arg(5);
BENCHMARK_CAPTURE(update, phc, "phc")->Arg(3)->Arg(5);
BENCHMARK_CAPTURE(update, wolf, "wolf")->Arg(3)->Arg(5);
BENCHMARK_CAPTURE(update, pdwolf, "pdwolf")->Arg(3)->Arg(5);
BENCHMARK_CAPTURE(tileworldGame, q, "q")->Arg(3)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(tileworldGame, phc, "phc")->Arg(3)->Arg(5)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(tileworldGame, wolf, "wolf")->Arg(3)->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
