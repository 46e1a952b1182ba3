// Weighted strategy sharing: learning-from-all weights, a hand-computed 3-agent
// merge, refusing invalid or mixed inputs without writing anything, the all-zero
// expertness fallback, in-place merging with backups, and the fuzzball-wss binary.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <sstream>

#include "learning/wss.hpp"
#include "learning/wss_tool.hpp"
#include "test_dir.hpp"

namespace fl = fuzzball::learning;
using fl::test::TempDir;

namespace {

fl::ActivityVectors act(const std::string& algorithm, double totalReward, std::vector<double> q,
                        std::vector<double> pi = {}) {
    fl::ActivityVectors a;
    a.algorithm = algorithm;
    a.labels = 2;
    a.variables = 1;
    a.totalReward = totalReward;
    a.updates = 10;
    a.q = std::move(q);
    a.pi = std::move(pi);
    return a;
}

// pass (phc): rewards -10, 30, 0 -> e = 10, 30, 0 -> W = 0.25, 0.75, 0.
// dribble (q): rewards 5, -5, 10 -> e = 5, 5, 10 -> W = 0.25, 0.25, 0.5.
std::vector<fl::WssInput> threeAgents() {
    std::vector<fl::WssInput> in(3);
    const double passReward[3] = {-10.0, 30.0, 0.0};
    const std::vector<double> passQ[3] = {{1, 2}, {3, 4}, {100, 100}};
    const std::vector<double> passPi[3] = {{0.2, 0.6}, {0.5, 0.5}, {0.9, 0.1}};
    const double dribbleReward[3] = {5.0, -5.0, 10.0};
    const std::vector<double> dribbleQ[3] = {{8, 0}, {0, 8}, {2, 6}};
    for (int j = 0; j < 3; ++j) {
        in[j].file = "agent" + std::to_string(j + 1) + ".yaml";
        in[j].vectors.unum = j + 1;
        in[j].vectors.games = 4 + j;
        in[j].vectors.activities["pass"] = act("phc", passReward[j], passQ[j], passPi[j]);
        in[j].vectors.activities["dribble"] = act("q", dribbleReward[j], dribbleQ[j]);
    }
    return in;
}

void writeAgents(const TempDir& dir, const std::vector<fl::WssInput>& in) {
    for (const auto& a : in) fl::saveVectors(dir.file(a.file), a.vectors);
}

int countFiles(const std::filesystem::path& p) {
    if (!std::filesystem::exists(p)) return 0;
    int n = 0;
    for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(p)) ++n;
    return n;
}

// Runs a shell command, returns its exit status and stdout+stderr.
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

const std::string kWss = FUZZBALL_BINARY_DIR "/bin/fuzzball-wss";

}  // namespace

TEST(WssWeights, LearningFromAll) {
    bool fallback = true;
    const auto w = fl::learningFromAllWeights({10.0, 30.0, 0.0}, &fallback);
    EXPECT_FALSE(fallback);
    EXPECT_DOUBLE_EQ(w[0], 0.25);
    EXPECT_DOUBLE_EQ(w[1], 0.75);
    EXPECT_DOUBLE_EQ(w[2], 0.0);
    const auto eq = fl::learningFromAllWeights({0.0, 0.0, 0.0, 0.0}, &fallback);
    EXPECT_TRUE(fallback);
    for (double x : eq) EXPECT_DOUBLE_EQ(x, 0.25);
}

TEST(WssMerge, ThreeAgentsHandComputed) {
    const auto in = threeAgents();
    const auto r = fl::mergeStrategies(in, fl::WssWeighting::LearningFromAll, false);
    ASSERT_EQ(r.merged.size(), 3u);
    ASSERT_EQ(r.activities.size(), 2u);  // dribble, pass (sorted)
    EXPECT_EQ(r.activities[1].activity, "pass");
    EXPECT_EQ(r.activities[1].expertness, (std::vector<double>{10.0, 30.0, 0.0}));
    EXPECT_EQ(r.activities[1].weights, (std::vector<double>{0.25, 0.75, 0.0}));
    EXPECT_EQ(r.activities[0].weights, (std::vector<double>{0.25, 0.25, 0.5}));
    EXPECT_TRUE(r.notes.empty());
    for (int j = 0; j < 3; ++j) {
        const auto& m = r.merged[static_cast<std::size_t>(j)];
        // q_new = sum_j W_j q_j (3.18): pass 0.25 (1,2) + 0.75 (3,4) = (2.5, 3.5);
        // dribble 0.25 (8,0) + 0.25 (0,8) + 0.5 (2,6) = (3, 5).
        EXPECT_DOUBLE_EQ(m.activities.at("pass").q[0], 2.5);
        EXPECT_DOUBLE_EQ(m.activities.at("pass").q[1], 3.5);
        EXPECT_DOUBLE_EQ(m.activities.at("dribble").q[0], 3.0);
        EXPECT_DOUBLE_EQ(m.activities.at("dribble").q[1], 5.0);
        // pi is the agent's own unless --merge-pi; total_reward reset, games kept.
        EXPECT_EQ(m.activities.at("pass").pi, in[static_cast<std::size_t>(j)].vectors.activities.at("pass").pi);
        EXPECT_EQ(m.activities.at("pass").totalReward, 0.0);
        EXPECT_EQ(m.games, 4 + j);
        EXPECT_EQ(m.unum, j + 1);
    }
}

TEST(WssMerge, MergePiUsesTheSameWeightsAndKeepsTheScale) {
    const auto r = fl::mergeStrategies(threeAgents(), fl::WssWeighting::LearningFromAll, true);
    // Shapes (0.25, 0.75) and (0.5, 0.5) weighted 0.25 / 0.75 -> (0.4375, 0.5625),
    // scaled to 0.25 * 0.8 + 0.75 * 1.0 = 0.95.
    const auto& pi = r.merged[0].activities.at("pass").pi;
    EXPECT_NEAR(pi[0], 0.4375 * 0.95, 1e-12);
    EXPECT_NEAR(pi[1], 0.5625 * 0.95, 1e-12);
    EXPECT_EQ(r.merged[2].activities.at("pass").pi, pi);
}

TEST(WssMerge, EqualWeightingAndZeroExpertnessFallback) {
    auto in = threeAgents();
    const auto eq = fl::mergeStrategies(in, fl::WssWeighting::Equal, false);
    EXPECT_NEAR(eq.merged[0].activities.at("pass").q[0], (1.0 + 3.0 + 100.0) / 3.0, 1e-12);
    EXPECT_TRUE(eq.notes.empty());
    for (auto& a : in) a.vectors.activities.at("pass").totalReward = 0.0;
    const auto r = fl::mergeStrategies(in, fl::WssWeighting::LearningFromAll, false);
    EXPECT_TRUE(r.activities[1].equalFallback);
    EXPECT_FALSE(r.activities[0].equalFallback);
    ASSERT_EQ(r.notes.size(), 1u);
    EXPECT_NE(r.notes[0].find("pass"), std::string::npos);
    EXPECT_NE(r.notes[0].find("equal weights"), std::string::npos);
    EXPECT_NEAR(r.merged[1].activities.at("pass").q[1], (2.0 + 4.0 + 100.0) / 3.0, 1e-12);
}

TEST(WssMerge, RefusesMixedInputsNamingTheFiles) {
    auto in = threeAgents();
    in[2].vectors.activities.at("dribble").algorithm = "phc";
    in[2].vectors.activities.at("dribble").pi = {0.5, 0.5};
    try {
        fl::mergeStrategies(in, fl::WssWeighting::LearningFromAll, false);
        FAIL();
    } catch (const fl::WssError& e) {
        const std::string w = e.what();
        EXPECT_NE(w.find("agent1.yaml"), std::string::npos) << w;
        EXPECT_NE(w.find("agent3.yaml"), std::string::npos) << w;
        EXPECT_NE(w.find("dribble"), std::string::npos) << w;
    }
    in = threeAgents();
    in[1].vectors.activities.erase("dribble");
    EXPECT_THROW(fl::mergeStrategies(in, fl::WssWeighting::LearningFromAll, false), fl::WssError);
}

namespace {

// Three PD-WoLF agents of one activity (K = 2, |A| = 2), each with its own slopes.
std::vector<fl::WssInput> threePdwolfAgents() {
    std::vector<fl::WssInput> in(3);
    for (int j = 0; j < 3; ++j) {
        auto a = act("pdwolf", 10.0 * (j + 1), {1.0 + j, 2.0}, {0.2 + 0.1 * j, 0.5});
        a.actions = 2;
        a.slope = {0.1 * j, -0.2, 0.3, 0.04 * j};
        a.slope2 = {-0.1, 0.2 * j, 0.0, 0.5};
        in[j].file = "pd" + std::to_string(j + 1) + ".yaml";
        in[j].vectors.activities["dribble"] = a;
    }
    return in;
}

}  // namespace

// Slopes record how an agent's own pi moved: kept when only q is merged, 0 when pi
// is replaced by the merged one; never averaged.
TEST(WssMerge, PdwolfSlopesStayWithTheirPolicy) {
    const auto in = threePdwolfAgents();
    const auto qOnly = fl::mergeStrategies(in, fl::WssWeighting::LearningFromAll, false);
    for (std::size_t j = 0; j < 3; ++j) {
        const auto& own = in[j].vectors.activities.at("dribble");
        const auto& m = qOnly.merged[j].activities.at("dribble");
        EXPECT_EQ(m.slope, own.slope) << j;
        EXPECT_EQ(m.slope2, own.slope2) << j;
        EXPECT_EQ(m.pi, own.pi) << j;
        EXPECT_NEAR(m.q[0], (10.0 * 1 + 20.0 * 2 + 30.0 * 3) / 60.0, 1e-12);
    }
    const auto withPi = fl::mergeStrategies(in, fl::WssWeighting::LearningFromAll, true);
    for (std::size_t j = 0; j < 3; ++j) {
        const auto& m = withPi.merged[j].activities.at("dribble");
        EXPECT_EQ(m.actions, 2u);
        EXPECT_EQ(m.slope, std::vector<double>(4, 0.0)) << j;
        EXPECT_EQ(m.slope2, std::vector<double>(4, 0.0)) << j;
    }
}

// Version-1 files (PD-WoLF without slopes) merge and come out as loadable
// version-2 files; a mix of both versions merges too.
TEST(WssTool, MergesVersion1Files) {
    TempDir dir("wss");
    std::filesystem::create_directory(dir.path() / "in");
    auto in = threePdwolfAgents();
    for (std::size_t j = 0; j < 3; ++j) {
        const std::string text = fl::formatVectors(in[j].vectors);
        fl::test::writeFile(dir.file("in/" + in[j].file), j < 2 ? fl::test::asVersion1(text) : text);
    }
    std::ostringstream out, err;
    ASSERT_EQ(fl::runWssMerge({dir.file("in"), dir.file("out"), fl::WssWeighting::LearningFromAll, false},
                              out, err),
              0)
        << err.str();
    const auto old = fl::loadVectors(dir.file("out/pd1.yaml")).activities.at("dribble");
    EXPECT_EQ(old.actions, 0u);  // still "not recorded": the learner starts them at 0
    EXPECT_TRUE(old.slope.empty());
    EXPECT_NEAR(old.q[0], (10.0 * 1 + 20.0 * 2 + 30.0 * 3) / 60.0, 1e-12);
    const auto recent = fl::loadVectors(dir.file("out/pd3.yaml")).activities.at("dribble");
    EXPECT_EQ(recent.slope, in[2].vectors.activities.at("dribble").slope);
    EXPECT_NE(fl::test::readFile(dir.file("out/pd1.yaml")).find("fuzzball-vectors/2"), std::string::npos);
}

TEST(WssTool, MergesIntoANewFolder) {
    TempDir dir("wss");
    const auto in = threeAgents();
    std::filesystem::create_directory(dir.path() / "in");
    for (const auto& a : in) fl::saveVectors(dir.file("in/" + a.file), a.vectors);
    std::ostringstream out, err;
    ASSERT_EQ(fl::runWssMerge({dir.file("in"), dir.file("out"), fl::WssWeighting::LearningFromAll, false},
                              out, err),
              0)
        << err.str();
    EXPECT_NE(out.str().find("0.7500"), std::string::npos) << out.str();
    EXPECT_EQ(countFiles(dir.path() / "out"), 3);
    const auto m = fl::loadVectors(dir.file("out/agent2.yaml"));
    EXPECT_DOUBLE_EQ(m.activities.at("pass").q[0], 2.5);
    EXPECT_EQ(m.activities.at("pass").totalReward, 0.0);
    EXPECT_EQ(countFiles(dir.path() / "in"), 3);  // inputs untouched
}

TEST(WssTool, WritesNothingOnMixedOrInvalidInput) {
    for (int variant = 0; variant < 3; ++variant) {
        TempDir dir("wss");
        auto in = threeAgents();
        if (variant == 0) {
            in[1].vectors.activities.at("pass").labels = 3;  // K = 3
            in[1].vectors.activities.at("pass").q = {1, 2, 3};
            in[1].vectors.activities.at("pass").pi = {0.1, 0.2, 0.3};
        }
        std::filesystem::create_directory(dir.path() / "in");
        for (const auto& a : in) fl::saveVectors(dir.file("in/" + a.file), a.vectors);
        if (variant == 1) fl::test::writeFile(dir.file("in/agent4.yaml"), "format: fuzzball-vectors/9\n");
        const std::string outDir = variant == 2 ? dir.file("in") : dir.file("out");
        if (variant == 2) {
            // In place with one broken file: neither outputs nor backups appear.
            fl::test::writeFile(dir.file("in/agent4.yaml"), "format: [\n");
        }
        const std::string before = fl::test::readFile(dir.file("in/agent1.yaml"));
        std::ostringstream out, err;
        EXPECT_EQ(fl::runWssMerge({dir.file("in"), outDir, fl::WssWeighting::LearningFromAll, false}, out, err), 1);
        EXPECT_NE(err.str().find("nothing written"), std::string::npos) << err.str();
        const std::string culprit = variant == 0 ? "agent2.yaml" : "agent4.yaml";
        EXPECT_NE(err.str().find(culprit), std::string::npos) << err.str();
        EXPECT_FALSE(std::filesystem::exists(dir.path() / "out"));
        EXPECT_EQ(countFiles(dir.path() / "in"), 4 - (variant == 0));
        EXPECT_EQ(fl::test::readFile(dir.file("in/agent1.yaml")), before);
    }
}

TEST(WssTool, InPlaceKeepsBackups) {
    TempDir dir("wss");
    const auto in = threeAgents();
    writeAgents(dir, in);
    const std::string original = fl::test::readFile(dir.file("agent3.yaml"));
    std::ostringstream out, err;
    ASSERT_EQ(fl::runWssMerge({dir.path().string(), dir.path().string(), fl::WssWeighting::LearningFromAll, false},
                              out, err),
              0)
        << err.str();
    EXPECT_EQ(countFiles(dir.path()), 6);
    EXPECT_EQ(fl::test::readFile(dir.file("agent3.yaml.bak")), original);
    EXPECT_DOUBLE_EQ(fl::loadVectors(dir.file("agent3.yaml")).activities.at("dribble").q[1], 5.0);
    EXPECT_TRUE(fl::loadVectors(dir.file("agent3.yaml.bak")) == in[2].vectors);
}

TEST(WssBinary, HelpAndEndToEnd) {
    std::string output;
    ASSERT_EQ(run(kWss + " --help", &output), 0);
    EXPECT_NE(output.find("merge"), std::string::npos) << output;
    ASSERT_EQ(run(kWss + " merge --help", &output), 0);
    EXPECT_NE(output.find("--merge-pi"), std::string::npos) << output;

    TempDir dir("wss-bin");
    auto in = threeAgents();
    for (auto& a : in) a.vectors.activities.at("pass").totalReward = 0.0;
    std::filesystem::create_directory(dir.path() / "in");
    for (const auto& a : in) fl::saveVectors(dir.file("in/" + a.file), a.vectors);

    ASSERT_EQ(run(kWss + " merge --in " + dir.file("in") + " --out " + dir.file("out") + " --merge-pi", &output), 0)
        << output;
    EXPECT_NE(output.find("equal weights"), std::string::npos) << output;
    EXPECT_NE(output.find("agent3.yaml"), std::string::npos) << output;
    for (const auto& a : in) {
        const auto m = fl::loadVectors(dir.file("out/" + a.file));
        EXPECT_NEAR(m.activities.at("pass").q[0], (1.0 + 3.0 + 100.0) / 3.0, 1e-12);
        EXPECT_DOUBLE_EQ(m.activities.at("dribble").q[0], 3.0);
        EXPECT_EQ(m.games, a.vectors.games);
    }

    EXPECT_NE(run(kWss + " merge --in " + dir.file("in") + " --out " + dir.file("o2") + " --weights best", &output), 0);
    EXPECT_FALSE(std::filesystem::exists(dir.path() / "o2"));
    EXPECT_EQ(run(kWss + " merge --in " + dir.file("nowhere") + " --out " + dir.file("o3"), &output), 1);
    EXPECT_NE(output.find("nowhere"), std::string::npos) << output;
    EXPECT_FALSE(std::filesystem::exists(dir.path() / "o3"));
}
