// Games in parallel, aggregated in game order so output is thread-count independent.
#include "learning/tileworld_experiment.hpp"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "learning/candidate_set.hpp"
#include "learning/fuzzy_state_space.hpp"
#include "learning/learner_factory.hpp"
#include "learning/stats.hpp"

namespace fuzzball::learning {

namespace {

std::uint64_t splitmix(std::uint64_t x) {
    x += 0x9e3779b97f4a7c15ULL;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
    return x ^ (x >> 31);
}

std::uint64_t mix(std::uint64_t a, std::uint64_t b) { return splitmix(a ^ splitmix(b)); }

std::uint64_t nameHash(const std::string& s) {  // FNV-1a: stable across platforms
    std::uint64_t h = 0xcbf29ce484222325ULL;
    for (unsigned char c : s) h = (h ^ c) * 0x100000001b3ULL;
    return h;
}

void validateConfig(const ExperimentConfig& c) {
    if (c.algorithms.empty()) throw std::invalid_argument("no algorithms given");
    for (const auto& a : c.algorithms) {
        if (!isKnownAlgorithm(a) && !isTileworldBaseline(a)) {
            throw std::invalid_argument("unknown algorithm '" + a +
                                        "' (known: q, phc, wolf, pdwolf; baselines: nearest, random)");
        }
    }
    if (c.labels.empty()) throw std::invalid_argument("no label counts given");
    for (int l : c.labels) {
        if (l < 2 || l > 9) throw std::invalid_argument("labels must be in 2..9, got " + std::to_string(l));
    }
    if (c.games < 1) throw std::invalid_argument("games must be at least 1");
    if (c.steps < kBinSteps || c.steps % kBinSteps != 0) {
        throw std::invalid_argument("steps must be a positive multiple of " + std::to_string(kBinSteps));
    }
    if (c.threads < 1) throw std::invalid_argument("threads must be at least 1");
    validate(c.params);
}

}  // namespace

std::uint64_t worldSeed(std::uint64_t seed, int game) {
    return mix(mix(seed, 0x776f726c64ULL), static_cast<std::uint64_t>(game));
}

std::uint64_t agentSeed(std::uint64_t seed, const std::string& algorithm, int labels, int game) {
    return mix(mix(mix(seed, nameHash(algorithm)), static_cast<std::uint64_t>(labels)),
               static_cast<std::uint64_t>(game));
}

bool isTileworldBaseline(const std::string& name) { return name == "nearest" || name == "random"; }

namespace {

// Reference policies without learning, to put the learners' figures in context.
std::vector<double> playBaseline(const std::string& policy, Tileworld& world, int steps,
                                 std::mt19937_64& worldRng, std::mt19937_64& agentRng) {
    std::vector<double> bins(static_cast<std::size_t>(steps / kBinSteps), 0.0);
    std::uniform_int_distribution<std::size_t> any(0, world.rewardCount() - 1);
    double crisp[Tileworld::kVariables];
    for (int t = 0; t < steps; ++t) {
        std::size_t a = 0;
        if (policy == "random") {
            a = any(agentRng);
        } else {
            double best = 0.0;
            for (std::size_t i = 0; i < world.rewardCount(); ++i) {
                world.observe(i, crisp);
                if (i == 0 || crisp[0] < best) {
                    best = crisp[0];
                    a = i;
                }
            }
        }
        bins[static_cast<std::size_t>(t / kBinSteps)] += world.step(a, worldRng);
    }
    return bins;
}

}  // namespace

std::vector<double> playGame(const std::string& algorithm, int labels, const ExperimentConfig& config,
                             int game, ActivityVectors* finalVectors) {
    std::mt19937_64 worldRng(worldSeed(config.seed, game));
    std::mt19937_64 agentRng(agentSeed(config.seed, algorithm, labels, game));
    Tileworld world(config.world, worldRng);
    if (isTileworldBaseline(algorithm)) {
        return playBaseline(algorithm, world, config.steps, worldRng, agentRng);
    }
    const FuzzyStateSpace space(Tileworld::fuzzyVariables(labels, config.world));
    const std::size_t actions = world.rewardCount();
    auto learner = makeLearner(algorithm, labels, Tileworld::kVariables, actions, config.params);

    CandidateSet now(space.size(), actions);
    CandidateSet next(space.size(), actions);
    double crisp[Tileworld::kVariables];
    const auto observeAll = [&](CandidateSet& set) {
        for (std::size_t a = 0; a < actions; ++a) {
            world.observe(a, crisp);
            space.fill(set, a, crisp);
        }
    };
    std::vector<double> bins(static_cast<std::size_t>(config.steps / kBinSteps), 0.0);
    observeAll(now);
    for (int t = 0; t < config.steps; ++t) {
        const std::size_t a = learner->choose(now, agentRng);
        const double r = world.step(a, worldRng);
        bins[static_cast<std::size_t>(t / kBinSteps)] += r;
        observeAll(next);
        learner->update(now, a, r, learner->maxQ(next));
        now.swap(next);
    }
    if (finalVectors) *finalVectors = learner->vectors();
    return bins;
}

std::vector<RunResult> runExperiment(const ExperimentConfig& config,
                                     const ExperimentProgress& progress) {
    validateConfig(config);
    std::vector<RunResult> results;
    const std::size_t runs = config.labels.size() * config.algorithms.size();
    const auto nBins = static_cast<std::size_t>(config.steps / kBinSteps);
    for (int labels : config.labels) {
        for (const auto& algorithm : config.algorithms) {
            const auto start = std::chrono::steady_clock::now();
            std::vector<std::vector<double>> perGame(static_cast<std::size_t>(config.games));
            std::atomic<int> nextGame{0};
            std::atomic<int> done{0};
            std::atomic<bool> failed{false};
            std::exception_ptr error;
            std::mutex mutex;
            std::condition_variable finished;
            int running = config.threads;
            const auto work = [&] {
                try {
                    for (int g; !failed && (g = nextGame++) < config.games;) {
                        perGame[static_cast<std::size_t>(g)] = playGame(algorithm, labels, config, g);
                        ++done;
                    }
                } catch (...) {
                    if (!failed.exchange(true)) error = std::current_exception();
                }
                std::lock_guard<std::mutex> lock(mutex);
                if (--running == 0) finished.notify_all();
            };
            std::vector<std::thread> pool;
            for (int i = 0; i < config.threads; ++i) pool.emplace_back(work);
            {
                // Wake for progress every 200 ms, but return as soon as the games end
                // so the measured seconds are not rounded up to the polling period.
                std::unique_lock<std::mutex> lock(mutex);
                while (!finished.wait_for(lock, std::chrono::milliseconds(200),
                                          [&] { return running == 0; })) {
                    if (progress) progress(results.size(), runs, done);
                }
            }
            for (auto& th : pool) th.join();
            if (error) std::rethrow_exception(error);
            if (progress) progress(results.size(), runs, config.games);

            RunResult run;
            run.algorithm = algorithm;
            run.labels = labels;
            std::vector<RunningStats> binStats(nBins);
            RunningStats last50;
            const std::size_t lastBins = std::min<std::size_t>(nBins, 50 / kBinSteps);
            for (const auto& bins : perGame) {
                double tail = 0.0;
                for (std::size_t b = 0; b < nBins; ++b) {
                    binStats[b].add(bins[b]);
                    if (b >= nBins - lastBins) tail += bins[b];
                }
                last50.add(tail / static_cast<double>(lastBins));
            }
            for (std::size_t b = 0; b < nBins; ++b) {
                run.curve.push_back({static_cast<int>(b + 1), binStats[b].mean(), binStats[b].ci95()});
            }
            run.meanLast50 = last50.mean();
            run.ci95Last50 = last50.ci95();
            run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            results.push_back(std::move(run));
        }
    }
    return results;
}

}  // namespace fuzzball::learning
