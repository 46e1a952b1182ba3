// Tileworld dynamics (costs, roughness, movement, rewards, expiry, drift), the
// label ranges, and the experiment: determinism per seed, independence of the thread
// count, and the fuzzball-tileworld binary's CSV output.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>

#include "learning/fuzzy_state_space.hpp"
#include "learning/phc_learner.hpp"
#include "learning/stats.hpp"
#include "learning/tileworld.hpp"
#include "learning/tileworld_experiment.hpp"
#include "learning/tileworld_report.hpp"
#include "learning/vector_file.hpp"
#include "test_dir.hpp"

namespace fl = fuzzball::learning;
using fl::test::TempDir;

namespace {

fl::Tileworld world(std::uint64_t seed = 1) {
    std::mt19937_64 rng(seed);
    return fl::Tileworld(fl::TileworldConfig{}, rng);
}

fl::TileReward reward(int x, int y, double value, int lifespan = 15, int age = 0) {
    fl::TileReward r;
    r.pos = {x, y};
    r.value = value;
    r.lifespan = lifespan;
    r.age = age;
    return r;
}

std::vector<fl::TileReward> farRewards() {
    return {reward(19, 19, 50), reward(19, 0, 50), reward(0, 19, 50), reward(10, 19, 50), reward(19, 10, 50)};
}

int run(const std::string& cmd, std::string* output) {
    FILE* p = ::popen((cmd + " 2>&1").c_str(), "r");
    if (!p) return -1;
    char buf[4096];
    std::string out;
    for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) out.append(buf, n);
    const int status = ::pclose(p);
    if (output) *output = out;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string l; std::getline(in, l);) out.push_back(l);
    return out;
}

const std::string kTileworld = FUZZBALL_BINARY_DIR "/bin/fuzzball-tileworld";

}  // namespace

TEST(Tileworld, CellCostIsTheSumOfTheFields) {
    auto w = world();
    w.setState({0, 0}, farRewards(), {{{5, 5}, -10.0}, {{8, 9}, -20.0}});
    // P = v / (d + 1)^2 (3.14); d(5,5 -> 8,9) = 5.
    EXPECT_DOUBLE_EQ(w.cellCost({5, 5}), -10.0 + -20.0 / 36.0);
    EXPECT_DOUBLE_EQ(w.cellCost({8, 9}), -20.0 + -10.0 / 36.0);
    const double d = std::hypot(5.0, 5.0);
    EXPECT_NEAR(w.cellCost({0, 0}), -10.0 / ((d + 1) * (d + 1)) + -20.0 / std::pow(std::hypot(8.0, 9.0) + 1, 2), 1e-12);
}

TEST(Tileworld, RoughnessIsTheRectangleMean) {
    for (std::uint64_t seed : {1u, 2u, 3u}) {
        const auto w = world(seed);
        std::mt19937_64 rng(seed);
        std::uniform_int_distribution<int> c(0, 19);
        for (int i = 0; i < 50; ++i) {
            const fl::Cell a{c(rng), c(rng)}, b{c(rng), c(rng)};
            double sum = 0.0;
            int n = 0;
            for (int x = std::min(a.x, b.x); x <= std::max(a.x, b.x); ++x) {
                for (int y = std::min(a.y, b.y); y <= std::max(a.y, b.y); ++y) {
                    sum += w.cellCost({x, y});
                    ++n;
                }
            }
            EXPECT_NEAR(w.roughness(a, b), sum / n, 1e-9);
        }
    }
}

TEST(Tileworld, ObservationHasTheFourStateVariables) {
    auto w = world();
    auto rs = farRewards();
    rs[2] = reward(3, 4, 77.0, 12, 3);
    w.setState({0, 0}, rs, {{{10, 10}, -5.0}});
    double s[4];
    w.observe(2, s);
    EXPECT_DOUBLE_EQ(s[0], 5.0);          // Euclidean distance
    EXPECT_DOUBLE_EQ(s[1], 77.0);         // value
    EXPECT_DOUBLE_EQ(s[2], 10.0 - 3.0);   // L = m - t(r) (3.15)
    EXPECT_DOUBLE_EQ(s[3], w.roughness({0, 0}, {3, 4}));
}

TEST(Tileworld, StepsToTheCheapestCellTowardTheTarget) {
    auto w = world();
    // Target straight east: candidates (11,10) and the diagonals (11,11), (11,9).
    // A deformation at (11,12) is 1, 2 and 3 cells from them: penalties -5, -2.22,
    // -1.25, so the cheapest is (11,9).
    auto rs = farRewards();
    rs[0] = reward(18, 10, 50);
    w.setState({10, 10}, rs, {{{11, 12}, -20.0}});
    std::mt19937_64 rng(1);
    const double costs[3] = {w.cellCost({11, 10}), w.cellCost({11, 11}), w.cellCost({11, 9})};
    const double r = w.step(0, rng);
    EXPECT_EQ(w.agent(), (fl::Cell{11, 9}));
    EXPECT_DOUBLE_EQ(r, costs[2]);
    EXPECT_LT(costs[2], 0.0);
    EXPECT_GT(costs[2], std::max(costs[0], costs[1]));  // "cheapest": least negative
}

TEST(Tileworld, EveryStepGetsStrictlyCloserToTheTarget) {
    auto w = world(4);
    std::mt19937_64 rng(4);
    for (int t = 0; t < 2000; ++t) {
        const std::size_t target = static_cast<std::size_t>(t % 5);
        const fl::Cell goal = w.reward(target).pos;
        const fl::Cell before = w.agent();
        const auto d2 = [&](fl::Cell c) { return (c.x - goal.x) * (c.x - goal.x) + (c.y - goal.y) * (c.y - goal.y); };
        w.step(target, rng);
        EXPECT_LT(d2(w.agent()), d2(before));
        EXPECT_LE(std::abs(w.agent().x - before.x), 1);
        EXPECT_LE(std::abs(w.agent().y - before.y), 1);
    }
}

TEST(Tileworld, ReachingARewardPaysItsValueAndRenewsIt) {
    auto w = world();
    auto rs = farRewards();
    rs[1] = reward(6, 5, 64.0, 10, 4);
    w.setState({5, 5}, rs, {{{0, 19}, -10.0}});
    std::mt19937_64 rng(2);
    const double cost = w.cellCost({6, 5});
    const double r = w.step(1, rng);
    EXPECT_DOUBLE_EQ(r, cost + 64.0);
    EXPECT_EQ(w.agent(), (fl::Cell{6, 5}));
    EXPECT_FALSE(w.reward(1).pos == w.agent());
    EXPECT_EQ(w.reward(1).age, 1);  // renewed, then aged with the others
}

TEST(Tileworld, RewardsExpireAfterTheirLifeSpan) {
    auto w = world();
    auto rs = farRewards();
    rs[3] = reward(10, 19, 90.0, 5, 3);
    w.setState({0, 0}, rs, {{{9, 9}, -10.0}});
    std::mt19937_64 rng(3);
    w.step(0, rng);
    EXPECT_EQ(w.reward(3).age, 4);
    EXPECT_DOUBLE_EQ(w.reward(3).value, 90.0);
    w.step(0, rng);  // age reaches the life span of 5: replaced
    EXPECT_EQ(w.reward(3).age, 0);
    EXPECT_NE(w.reward(3).value, 90.0);
}

TEST(Tileworld, RandomWorldsFollowTheConfiguredRanges) {
    std::mt19937_64 rng(8);
    int moves = 0, steps = 0;
    for (int g = 0; g < 20; ++g) {
        fl::Tileworld w(fl::TileworldConfig{}, rng);
        for (int t = 0; t < 200; ++t) {
            std::set<std::pair<int, int>> cells{{w.agent().x, w.agent().y}};
            for (std::size_t i = 0; i < w.rewardCount(); ++i) {
                const auto& r = w.reward(i);
                EXPECT_GE(r.value, 20.0);
                EXPECT_LE(r.value, 100.0);
                EXPECT_GE(r.lifespan, 5);
                EXPECT_LE(r.lifespan, 15);
                EXPECT_LT(r.age, r.lifespan);
                EXPECT_TRUE(cells.insert({r.pos.x, r.pos.y}).second) << "two objects on one cell";
            }
            const auto before = w.deformations();
            w.step(static_cast<std::size_t>(t % 5), rng);
            for (std::size_t d = 0; d < before.size(); ++d) {
                const auto& now = w.deformations()[d];
                EXPECT_GE(now.value, -20.0);
                EXPECT_LE(now.value, -5.0);
                EXPECT_TRUE(now.pos.x >= 0 && now.pos.x < 20 && now.pos.y >= 0 && now.pos.y < 20);
                EXPECT_LE(std::abs(now.pos.x - before[d].pos.x), 1);
                moves += !(now.pos == before[d].pos);
                ++steps;
            }
        }
    }
    // About 10% drift per step (a little less: moves off the grid are lost).
    EXPECT_NEAR(static_cast<double>(moves) / steps, 0.095, 0.02);
}

TEST(Tileworld, LabelRangesCoverTheObservedValues) {
    const auto vars = fl::Tileworld::fuzzyVariables(3);
    ASSERT_EQ(vars.size(), 4u);
    std::mt19937_64 rng(5);
    std::vector<int> inside(4, 0);
    int n = 0;
    for (int g = 0; g < 50; ++g) {
        fl::Tileworld w(fl::TileworldConfig{}, rng);
        for (int t = 0; t < 200; ++t) {
            for (std::size_t i = 0; i < w.rewardCount(); ++i) {
                double s[4];
                w.observe(i, s);
                for (std::size_t v = 0; v < 4; ++v) {
                    inside[v] += s[v] >= vars[v].min() && s[v] <= vars[v].max();
                }
                ++n;
            }
            w.step(rng() % 5, rng);
        }
    }
    EXPECT_EQ(inside[0], n);  // distance, value, life expectancy: always in range
    EXPECT_EQ(inside[1], n);
    EXPECT_EQ(inside[2], n);
    EXPECT_GE(inside[3], 0.98 * n);  // roughness: see Tileworld::fuzzyVariables
}

namespace {

fl::ExperimentConfig smallConfig() {
    fl::ExperimentConfig c;
    c.games = 24;
    c.steps = 60;
    c.seed = 7;
    return c;
}

bool sameCurves(const std::vector<fl::RunResult>& a, const std::vector<fl::RunResult>& b) {
    return fl::curvesCsv(a) == fl::curvesCsv(b);
}

}  // namespace

TEST(TileworldExperiment, DeterministicAndIndependentOfThreads) {
    auto c = smallConfig();
    c.threads = 1;
    const auto one = fl::runExperiment(c);
    const auto again = fl::runExperiment(c);
    c.threads = 3;
    const auto three = fl::runExperiment(c);
    EXPECT_TRUE(sameCurves(one, again));
    EXPECT_TRUE(sameCurves(one, three));
    for (std::size_t i = 0; i < one.size(); ++i) {
        EXPECT_EQ(one[i].meanLast50, three[i].meanLast50);
        EXPECT_EQ(one[i].ci95Last50, three[i].ci95Last50);
    }
    c.seed = 8;
    EXPECT_FALSE(sameCurves(one, fl::runExperiment(c)));
    // A learner's results do not depend on which others ran with it.
    c = smallConfig();
    c.algorithms = {"wolf"};
    const auto alone = fl::runExperiment(c);
    ASSERT_EQ(one[2].algorithm, "wolf");
    EXPECT_EQ(alone[0].curve.front().meanReward, one[2].curve.front().meanReward);
    EXPECT_EQ(alone[0].meanLast50, one[2].meanLast50);
}

TEST(TileworldExperiment, CurvesAreMeansOverGamesWithConfidenceIntervals) {
    auto c = smallConfig();
    c.algorithms = {"phc"};
    const auto runs = fl::runExperiment(c);
    ASSERT_EQ(runs.size(), 1u);
    ASSERT_EQ(runs[0].curve.size(), 6u);
    // Recompute bin 3 and the last-50 figure from the games themselves.
    double sum = 0.0, sumSq = 0.0, tail = 0.0;
    for (int g = 0; g < c.games; ++g) {
        const auto bins = fl::playGame("phc", 3, c, g);
        sum += bins[2];
        sumSq += bins[2] * bins[2];
        tail += (bins[1] + bins[2] + bins[3] + bins[4] + bins[5]) / 5.0;
    }
    const double n = c.games;
    const double mean = sum / n;
    const double sd = std::sqrt((sumSq - n * mean * mean) / (n - 1));
    EXPECT_NEAR(runs[0].curve[2].meanReward, mean, 1e-9);
    EXPECT_NEAR(runs[0].curve[2].ci95, 1.96 * sd / std::sqrt(n), 1e-9);
    EXPECT_NEAR(runs[0].meanLast50, tail / n, 1e-9);
    EXPECT_EQ(runs[0].curve[2].bin, 3);
}

TEST(TileworldExperiment, RejectsBadConfigurations) {
    auto c = smallConfig();
    c.algorithms = {"sarsa"};
    EXPECT_THROW(fl::runExperiment(c), std::invalid_argument);
    c = smallConfig();
    c.steps = 55;
    EXPECT_THROW(fl::runExperiment(c), std::invalid_argument);
    c = smallConfig();
    c.labels = {1};
    EXPECT_THROW(fl::runExperiment(c), std::invalid_argument);
}

TEST(TileworldBinary, WritesTheDocumentedCsvFilesDeterministically) {
    std::string output;
    ASSERT_EQ(run(kTileworld + " --help", &output), 0);
    EXPECT_NE(output.find("--algorithms"), std::string::npos);
    EXPECT_NE(output.find("--threads"), std::string::npos);

    TempDir dir("tileworld");
    const std::string common = kTileworld + " --algorithms q,phc,wolf,pdwolf --games 20 --steps 200 --labels 3 --seed 1";
    ASSERT_EQ(run(common + " --threads 1 --out " + dir.file("a"), &output), 0) << output;
    EXPECT_NE(output.find("pdwolf"), std::string::npos) << output;  // the summary table
    EXPECT_NE(output.find("20/20 games"), std::string::npos) << output;  // progress line
    ASSERT_EQ(run(common + " --threads 1 --no-plot --out " + dir.file("b"), &output), 0) << output;
    ASSERT_EQ(run(common + " --threads 2 --no-plot --out " + dir.file("c"), &output), 0) << output;

    const auto curves = fl::test::readFile(dir.file("a/curves.csv"));
    const auto rows = lines(curves);
    ASSERT_EQ(rows.size(), 1u + 4u * 20u);
    EXPECT_EQ(rows[0], "algorithm,labels,bin,mean_reward,ci95");
    EXPECT_EQ(rows[1].rfind("q,3,1,", 0), 0u) << rows[1];
    EXPECT_EQ(rows[80].rfind("pdwolf,3,20,", 0), 0u) << rows[80];
    for (std::size_t i = 1; i < rows.size(); ++i) {
        EXPECT_EQ(std::count(rows[i].begin(), rows[i].end(), ','), 4) << rows[i];
    }
    EXPECT_EQ(fl::test::readFile(dir.file("b/curves.csv")), curves);  // same seed: same output
    EXPECT_EQ(fl::test::readFile(dir.file("c/curves.csv")), curves);  // thread count irrelevant

    const auto summary = lines(fl::test::readFile(dir.file("a/summary.csv")));
    ASSERT_EQ(summary.size(), 5u);
    EXPECT_EQ(summary[0], "algorithm,labels,mean_last_50_steps,ci95,seconds");
    const auto withoutSeconds = [](const std::string& path) {
        std::string s;
        for (const auto& l : lines(fl::test::readFile(path))) s += l.substr(0, l.rfind(',')) + "\n";
        return s;
    };
    EXPECT_EQ(withoutSeconds(dir.file("a/summary.csv")), withoutSeconds(dir.file("c/summary.csv")));

    // The plot exists when gnuplot does, and is skipped with a warning otherwise.
    if (run("command -v gnuplot", nullptr) == 0) {
        EXPECT_TRUE(std::filesystem::exists(dir.file("a/curves.png")));
    }
    EXPECT_FALSE(std::filesystem::exists(dir.file("b/curves.png")));
    ASSERT_EQ(run("env PATH=/nonexistent " + kTileworld + " --algorithms phc --games 2 --out " + dir.file("d"), &output), 0)
        << output;
    EXPECT_NE(output.find("gnuplot not found"), std::string::npos) << output;
    EXPECT_TRUE(std::filesystem::exists(dir.file("d/curves.csv")));
    EXPECT_FALSE(std::filesystem::exists(dir.file("d/curves.png")));

    // --save-vectors writes loadable vector files holding the games' final vectors.
    ASSERT_EQ(run(kTileworld + " --algorithms wolf,nearest --games 4 --steps 60 --seed 3 --no-plot --save-vectors " +
                      dir.file("v") + " --save-games 2 --out " + dir.file("f"),
                  &output),
              0)
        << output;
    fl::ExperimentConfig c;
    c.steps = 60;
    c.seed = 3;
    fl::ActivityVectors expected;
    fl::playGame("wolf", 3, c, 1, &expected);
    const auto saved = fl::loadVectors(dir.file("v/wolf-3/game1.yaml"));
    EXPECT_TRUE(saved.activities.at("tileworld") == expected);
    EXPECT_EQ(saved.activities.at("tileworld").updates, 60);
    EXPECT_FALSE(std::filesystem::exists(dir.file("v/wolf-3/game2.yaml")));
    EXPECT_FALSE(std::filesystem::exists(dir.file("v/nearest-3")));

    EXPECT_NE(run(kTileworld + " --algorithms sarsa --games 2 --out " + dir.file("e"), &output), 0);
    EXPECT_NE(output.find("sarsa"), std::string::npos) << output;
}

namespace {

// Reinforcement per 10 steps over bins [from, to) of one game.
double perTenSteps(const std::vector<double>& bins, std::size_t from, std::size_t to) {
    double sum = 0.0;
    for (std::size_t b = from; b < to; ++b) sum += bins[b];
    return sum / static_cast<double>(to - from);
}

// Lower end of the Wilson score interval for k successes in n trials.
double wilsonLower(double k, double n, double z) {
    const double p = k / n;
    const double centre = p + z * z / (2 * n);
    const double spread = z * std::sqrt(p * (1 - p) / n + z * z / (4 * n * n));
    return (centre - spread) / (1 + z * z / n);
}

// One PHC game as playGame plays it, except that the learner is told the
// reinforcement times `seen`: with 0 it learns from nothing, a control for the same
// learner on the same worlds.
std::vector<double> playPhc(const fl::ExperimentConfig& c, int game, double seen) {
    std::mt19937_64 worldRng(fl::worldSeed(c.seed, game));
    std::mt19937_64 agentRng(fl::agentSeed(c.seed, "phc", 3, game));
    fl::Tileworld world(c.world, worldRng);
    const fl::FuzzyStateSpace space(fl::Tileworld::fuzzyVariables(3, c.world));
    fl::PhcLearner learner(3, fl::Tileworld::kVariables, world.rewardCount(), c.params);
    fl::CandidateSet now(space.size(), world.rewardCount()), next = now;
    const auto observe = [&](fl::CandidateSet& set) {
        double crisp[fl::Tileworld::kVariables];
        for (std::size_t a = 0; a < set.size(); ++a) {
            world.observe(a, crisp);
            space.fill(set, a, crisp);
        }
    };
    std::vector<double> bins(static_cast<std::size_t>(c.steps / fl::kBinSteps), 0.0);
    observe(now);
    for (int t = 0; t < c.steps; ++t) {
        const std::size_t a = learner.choose(now, agentRng);
        const double r = world.step(a, worldRng);
        bins[static_cast<std::size_t>(t / fl::kBinSteps)] += r;
        observe(next);
        learner.update(now, a, seen * r, learner.maxQ(next));
        now.swap(next);
    }
    return bins;
}

}  // namespace

// PHC learns: over the last 50 steps of a game it gathers clearly more than a
// uniformly random choice of target on the same initial worlds, and more than the
// same learner told no reinforcement (which only shows what steady pursuit of some
// target gives). Bounds are 99.9% (z = 3.29): a learner that does not learn fails
// by far, a correct one about once in 1000 seeds.
TEST(TileworldExperiment, PhcLearnsToBeatARandomPolicy) {
    fl::ExperimentConfig c;  // the thesis's parameters, 200 steps
    c.seed = 2024;
    const int games = 600;
    const double z = 3.29;
    const std::size_t bins = static_cast<std::size_t>(c.steps / fl::kBinSteps);
    const auto late = [&](const std::vector<double>& b) { return perTenSteps(b, bins - 5, bins); };
    fl::RunningStats overRandom, overBlind;
    int wins = 0;
    for (int g = 0; g < games; ++g) {
        const auto phc = fl::playGame("phc", 3, c, g);
        ASSERT_EQ(playPhc(c, g, 1.0), phc) << "the control loop must be playGame's";
        const double mine = late(phc), random = late(fl::playGame("random", 3, c, g));
        overRandom.add(mine - random);
        overBlind.add(mine - late(playPhc(c, g, 0.0)));
        wins += mine > random;
    }
    const auto lower = [&](const fl::RunningStats& s) {
        return s.mean() - z * std::sqrt(s.variance() / static_cast<double>(s.count()));
    };
    // Random gathers about 7 points per 10 steps, PHC about 26 late in a game.
    EXPECT_GT(lower(overRandom), 10.0) << "mean " << overRandom.mean();
    EXPECT_GT(wilsonLower(wins, games, z), 0.6) << wins << " of " << games;
    EXPECT_GT(lower(overBlind), 10.0) << "mean " << overBlind.mean();
    std::printf("phc - random %.2f (lower %.2f), wins %d/%d (lower %.3f), phc - blind phc %.2f (lower %.2f)\n",
                overRandom.mean(), lower(overRandom), wins, games, wilsonLower(wins, games, z),
                overBlind.mean(), lower(overBlind));
}
