// Saved vector files: round trip, every load error naming file and field, and a
// writer killed mid-save leaving the previous file intact and loadable.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <thread>

#include "learning/vector_file.hpp"
#include "test_dir.hpp"

namespace fl = fuzzball::learning;
using fl::test::TempDir;

namespace {

fl::ActivityVectors activity(const std::string& algorithm, int labels, int variables, double seed) {
    fl::ActivityVectors a;
    a.algorithm = algorithm;
    a.labels = labels;
    a.variables = variables;
    a.totalReward = -42.5 + seed;
    a.updates = 118;
    const std::size_t k = fl::fuzzyStateCount(labels, variables);
    for (std::size_t i = 0; i < k; ++i) a.q.push_back(20.0 - 0.1 * static_cast<double>(i) + seed / 3.0);
    if (fl::algorithmHasPi(algorithm)) {
        for (std::size_t i = 0; i < k; ++i) a.pi.push_back(1.0 / (7.0 + static_cast<double>(i)));
    }
    if (fl::algorithmHasPibar(algorithm)) {
        for (std::size_t i = 0; i < k; ++i) a.pibar.push_back(0.01 * static_cast<double>(i % 13));
    }
    return a;
}

fl::AgentVectors agent() {
    fl::AgentVectors v;
    v.team = "Fuzzball";
    v.unum = 7;
    v.games = 3;
    v.activities["pass"] = activity("phc", 3, 3, 0.0);
    v.activities["dribble"] = activity("wolf", 3, 2, 1.0);
    v.activities["shoot"] = activity("q", 5, 2, 2.0);
    v.activities["tileworld"] = activity("pdwolf", 3, 4, 0.1);
    return v;
}

// A valid file with one activity, as text, to break field by field.
const char* kValid = R"(format: fuzzball-vectors/1
team: Fuzzball
unum: 7
games: 3
activities:
  pass:
    algorithm: phc
    labels: 2
    variables: 2
    total_reward: -42.5
    updates: 118
    q: [1, 2, 3, 4]
    pi: [0.1, 0.2, 0.3, 0.4]
)";

std::string replace(std::string s, const std::string& from, const std::string& to) {
    const auto at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return s.replace(at, from.size(), to);
}

void expectLoadError(const TempDir& dir, const std::string& text, const std::string& field) {
    const std::string path = dir.file("agent.yaml");
    fl::test::writeFile(path, text);
    try {
        fl::loadVectors(path);
        ADD_FAILURE() << "loaded without error; expected one about " << field;
    } catch (const fl::VectorFileError& e) {
        EXPECT_EQ(e.file(), path);
        EXPECT_EQ(e.field(), field) << e.what();
        const std::string what = e.what();
        EXPECT_NE(what.find(path), std::string::npos) << what;
        EXPECT_NE(what.find(field), std::string::npos) << what;
    }
}

}  // namespace

TEST(VectorFile, RoundTripIsExact) {
    TempDir dir("vectors");
    const auto v = agent();
    const std::string path = dir.file("agent7.yaml");
    fl::saveVectors(path, v);
    const auto back = fl::loadVectors(path);
    EXPECT_TRUE(back == v);  // bit-exact doubles (shortest round-trip text)
    EXPECT_EQ(back.activities.at("tileworld").q.size(), 81u);
    // The file is the documented format and leaves no temporary behind.
    const std::string text = fl::test::readFile(path);
    EXPECT_EQ(text.find("format: fuzzball-vectors/1"), text.find("format:"));
    EXPECT_NE(text.find("algorithm: wolf"), std::string::npos);
    int files = 0;
    for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir.path())) ++files;
    EXPECT_EQ(files, 1);
    // Saving again over it works and stays exact.
    auto v2 = v;
    v2.games = 4;
    v2.activities.at("pass").q[0] = 1e-300;
    fl::saveVectors(path, v2);
    EXPECT_TRUE(fl::loadVectors(path) == v2);
}

TEST(VectorFile, ValidTextLoads) {
    TempDir dir("vectors");
    fl::test::writeFile(dir.file("a.yaml"), kValid);
    const auto v = fl::loadVectors(dir.file("a.yaml"));
    EXPECT_EQ(v.unum, 7);
    EXPECT_EQ(v.activities.at("pass").pi[3], 0.4);
}

TEST(VectorFile, EveryLoadErrorNamesFileAndField) {
    TempDir dir("vectors");
    const std::string v = kValid;
    expectLoadError(dir, replace(v, "fuzzball-vectors/1", "fuzzball-vectors/2"), "format");
    expectLoadError(dir, replace(v, "format: fuzzball-vectors/1\n", ""), "format");
    expectLoadError(dir, replace(v, "q: [1, 2, 3, 4]", "q: [1, 2, 3]"), "activities.pass.q");
    expectLoadError(dir, replace(v, "pi: [0.1, 0.2, 0.3, 0.4]", "pi: [0.1, 0.2, 0.3, 0.4, 0.5]"),
                    "activities.pass.pi");
    expectLoadError(dir, replace(v, "labels: 2", "labels: 3"), "activities.pass.q");
    expectLoadError(dir, replace(v, "q: [1, 2, 3, 4]", "q: [1, .nan, 3, 4]"), "activities.pass.q[1]");
    expectLoadError(dir, replace(v, "q: [1, 2, 3, 4]", "q: [1, 2, .inf, 4]"), "activities.pass.q[2]");
    expectLoadError(dir, replace(v, "pi: [0.1, 0.2, 0.3, 0.4]", "pi: [0.1, 0.2, 0.3, -.inf]"),
                    "activities.pass.pi[3]");
    expectLoadError(dir, replace(v, "q: [1, 2, 3, 4]", "q: [1, two, 3, 4]"), "activities.pass.q[1]");
    expectLoadError(dir, replace(v, "total_reward: -42.5", "total_reward: .nan"),
                    "activities.pass.total_reward");
    expectLoadError(dir, replace(v, "    total_reward: -42.5\n", ""), "activities.pass.total_reward");
    expectLoadError(dir, replace(v, "    pi: [0.1, 0.2, 0.3, 0.4]\n", ""), "activities.pass.pi");
    expectLoadError(dir, replace(v, "    q: [1, 2, 3, 4]\n", ""), "activities.pass.q");
    expectLoadError(dir, replace(v, "    updates: 118\n", ""), "activities.pass.updates");
    expectLoadError(dir, replace(v, "    labels: 2\n", ""), "activities.pass.labels");
    expectLoadError(dir, replace(v, "    variables: 2\n", ""), "activities.pass.variables");
    expectLoadError(dir, replace(v, "    algorithm: phc\n", ""), "activities.pass.algorithm");
    expectLoadError(dir, replace(v, "algorithm: phc", "algorithm: sarsa"), "activities.pass.algorithm");
    expectLoadError(dir, replace(v, "algorithm: phc", "algorithm: q"), "activities.pass.pi");
    expectLoadError(dir, replace(v, "algorithm: phc", "algorithm: wolf"), "activities.pass.pibar");
    expectLoadError(dir, replace(v, "unum: 7\n", ""), "unum");
    expectLoadError(dir, replace(v, "team: Fuzzball\n", ""), "team");
    expectLoadError(dir, replace(v, "games: 3", "games: many"), "games");
    expectLoadError(dir, replace(v, "games: 3", "games: -1"), "games");
    expectLoadError(dir, "format: fuzzball-vectors/1\nteam: F\nunum: 1\ngames: 0\n", "activities");
    expectLoadError(dir, replace(v, "updates: 118", "updates: 118\n    extra: 1"), "activities.pass.extra");
    expectLoadError(dir, "format: [unclosed\n", "");
    try {
        fl::loadVectors(dir.file("missing.yaml"));
        ADD_FAILURE();
    } catch (const fl::VectorFileError& e) {
        EXPECT_EQ(e.file(), dir.file("missing.yaml"));
    }
}

TEST(VectorFile, RefusesToSaveWhatCouldNotBeLoaded) {
    TempDir dir("vectors");
    auto v = agent();
    v.activities.at("pass").q[3] = std::nan("");
    EXPECT_THROW(fl::saveVectors(dir.file("bad.yaml"), v), fl::VectorFileError);
    v = agent();
    v.activities.at("pass").pi.pop_back();
    EXPECT_THROW(fl::saveVectors(dir.file("bad.yaml"), v), fl::VectorFileError);
    EXPECT_FALSE(std::filesystem::exists(dir.file("bad.yaml")));
}

namespace {

// Large enough that writing takes many 64 KiB chunks: with 7 labels and 5
// variables K = 16807, three vectors, about 1 MB of text.
fl::AgentVectors bigAgent(double seed) {
    fl::AgentVectors v;
    v.unum = 9;
    v.games = static_cast<int>(seed);
    v.activities["pass"] = activity("wolf", 7, 5, seed);
    return v;
}

}  // namespace

TEST(VectorFile, KilledMidWriteLeavesTheOldFileIntact) {
    TempDir dir("kill");
    const std::string path = dir.file("agent.yaml");
    const auto oldVectors = agent();
    fl::saveVectors(path, oldVectors);
    const std::string oldText = fl::test::readFile(path);
    const std::size_t newSize = fl::formatVectors(bigAgent(1.0)).size();
    ASSERT_GT(newSize, 500000u);

    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        // The child dies by SIGKILL once half of the new file is on disk.
        fl::saveVectors(path, bigAgent(1.0), [&](std::size_t written) {
            if (written >= newSize / 2) ::raise(SIGKILL);
        });
        ::_exit(0);  // not reached
    }
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFSIGNALED(status));
    EXPECT_EQ(WTERMSIG(status), SIGKILL);

    EXPECT_EQ(fl::test::readFile(path), oldText);
    EXPECT_TRUE(fl::loadVectors(path) == oldVectors);
    // The half-written temporary is what the kill left; it is not the target.
    bool sawPartial = false;
    for (const auto& e : std::filesystem::directory_iterator(dir.path())) {
        const std::string name = e.path().filename().string();
        if (name.rfind("agent.yaml.tmp.", 0) == 0) {
            sawPartial = true;
            EXPECT_LT(e.file_size(), newSize);
            EXPECT_GE(e.file_size(), newSize / 2);
        }
    }
    EXPECT_TRUE(sawPartial);
}

TEST(VectorFile, KilledAtRandomWhileSavingAlwaysLeavesALoadableFile) {
    TempDir dir("kill");
    const std::string path = dir.file("agent.yaml");
    const auto a = bigAgent(1.0);
    const auto b = bigAgent(2.0);
    fl::saveVectors(path, a);
    for (int round = 0; round < 3; ++round) {
        const pid_t child = ::fork();
        ASSERT_GE(child, 0);
        if (child == 0) {
            for (int i = 0;; ++i) fl::saveVectors(path, i % 2 ? a : b);
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(30 + 47 * round));
        ::kill(child, SIGKILL);
        int status = 0;
        ASSERT_EQ(::waitpid(child, &status, 0), child);
        const auto loaded = fl::loadVectors(path);
        EXPECT_TRUE(loaded == a || loaded == b) << "round " << round;
    }
}
