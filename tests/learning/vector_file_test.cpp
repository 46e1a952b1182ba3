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
    if (fl::algorithmHasSlopes(algorithm)) {
        a.actions = 5;
        for (std::size_t i = 0; i < k * a.actions; ++i) {
            a.slope.push_back(0.001 * static_cast<double>(i % 17) - 0.008);
            a.slope2.push_back(-0.002 * static_cast<double>(i % 11) + seed);
        }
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
const char* kValid = R"(format: fuzzball-vectors/2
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
activity_count: 1
)";

// A valid PD-WoLF record: K = 2, |A| = 3, slopes row by action.
const char* kValidPdwolf = R"(format: fuzzball-vectors/2
team: Fuzzball
unum: 7
games: 3
activities:
  dribble:
    algorithm: pdwolf
    labels: 2
    variables: 1
    total_reward: 4
    updates: 9
    q: [1, 2]
    pi: [0.3, 0.4]
    actions: 3
    slope: [0.01, -0.02, 0, 0, 0.5, 0.25]
    slope2: [0.03, 0.04, 0, 0, -0.5, 0.125]
activity_count: 1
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
    EXPECT_EQ(text.find("format: fuzzball-vectors/2"), text.find("format:"));
    EXPECT_EQ(back.activities.at("tileworld").slope.size(), 81u * 5u);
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
    expectLoadError(dir, replace(v, "fuzzball-vectors/2", "fuzzball-vectors/9"), "format");
    expectLoadError(dir, replace(v, "format: fuzzball-vectors/2\n", ""), "format");
    expectLoadError(dir, replace(v, "activity_count: 1\n", ""), "activity_count");
    expectLoadError(dir, replace(v, "activity_count: 1", "activity_count: 2"), "activity_count");
    expectLoadError(dir, replace(v, "activity_count: 1", "activity_count: one"), "activity_count");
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
    expectLoadError(dir, "format: fuzzball-vectors/2\nteam: F\nunum: 1\ngames: 0\n", "activities");
    expectLoadError(dir, replace(v, "updates: 118", "updates: 118\n    extra: 1"), "activities.pass.extra");
    // Slopes belong to PD-WoLF records only.
    expectLoadError(dir, replace(v, "updates: 118", "updates: 118\n    actions: 2"), "activities.pass.actions");
    // A YAML syntax error is reported at the field it is in.
    expectLoadError(dir, "format: [unclosed\n", "format");
    // Keys that are lists or maps are errors, not leaked YAML exceptions.
    expectLoadError(dir, replace(v, "  pass:", "  [pass]:"), "activities");
    expectLoadError(dir, replace(v, "    labels: 2", "    {labels: 2}: 2"), "activities.pass");
    expectLoadError(dir, replace(v, "games: 3", "games: 3\n[x]: 1"), "");
    expectLoadError(dir, v.substr(0, v.find("0.3, 0.4]")), "activities.pass.pi");
    // Names that would not read back as written (YAML re-encodes invalid UTF-8; found by
    // vector_file_fuzz): activity names are identifiers, the team name printable ASCII.
    expectLoadError(dir, replace(v, "  pass:", "  \"pa\\xffss\":"), "activities");
    expectLoadError(dir, replace(v, "  pass:", "  pa ss:"), "activities");
    expectLoadError(dir, replace(v, "team: Fuzzball", "team: \"Fuzz\\tball\""), "team");
    try {
        fl::loadVectors(dir.file("missing.yaml"));
        ADD_FAILURE();
    } catch (const fl::VectorFileError& e) {
        EXPECT_EQ(e.file(), dir.file("missing.yaml"));
    }
}

TEST(VectorFile, PdwolfSlopeErrorsNameTheField) {
    TempDir dir("vectors");
    const std::string v = kValidPdwolf;
    const std::string slope = "slope: [0.01, -0.02, 0, 0, 0.5, 0.25]";
    const std::string slope2 = "slope2: [0.03, 0.04, 0, 0, -0.5, 0.125]";
    expectLoadError(dir, replace(v, slope, "slope: [0.01, -0.02, 0, 0, 0.5]"), "activities.dribble.slope");
    expectLoadError(dir, replace(v, slope2, "slope2: [0.03, 0.04, 0, 0, -0.5, 0.125, 1]"),
                    "activities.dribble.slope2");
    expectLoadError(dir, replace(v, "actions: 3", "actions: 2"), "activities.dribble.slope");
    expectLoadError(dir, replace(v, "actions: 3", "actions: -3"), "activities.dribble.actions");
    expectLoadError(dir, replace(v, "actions: 3", "actions: three"), "activities.dribble.actions");
    expectLoadError(dir, replace(v, "actions: 3", "actions: 100000000"), "activities.dribble.actions");
    expectLoadError(dir, replace(v, "    actions: 3\n", ""), "activities.dribble.actions");
    expectLoadError(dir, replace(v, "    " + slope + "\n", ""), "activities.dribble.slope");
    expectLoadError(dir, replace(v, "    " + slope2 + "\n", ""), "activities.dribble.slope2");
    expectLoadError(dir, replace(v, "0.5, 0.25]", ".nan, 0.25]"), "activities.dribble.slope[4]");
    expectLoadError(dir, replace(v, "-0.5, 0.125]", "-0.5, x]"), "activities.dribble.slope2[5]");
    // A version-1 file has no slopes to give.
    expectLoadError(dir, replace(fl::test::asVersion1(v), "    q: [1, 2]\n", "    q: [1, 2]\n    actions: 3\n"),
                    "activities.dribble.actions");
    const auto loaded = [&] {
        fl::test::writeFile(dir.file("ok.yaml"), v);
        return fl::loadVectors(dir.file("ok.yaml")).activities.at("dribble");
    }();
    EXPECT_EQ(loaded.actions, 3u);
    EXPECT_EQ(loaded.slope, (std::vector<double>{0.01, -0.02, 0, 0, 0.5, 0.25}));
    EXPECT_EQ(loaded.slope2, (std::vector<double>{0.03, 0.04, 0, 0, -0.5, 0.125}));
}

TEST(VectorFile, Version1FilesStillLoadWithoutSlopes) {
    TempDir dir("vectors");
    fl::test::writeFile(dir.file("old.yaml"), fl::test::asVersion1(kValidPdwolf));
    auto v = fl::loadVectors(dir.file("old.yaml"));
    const auto& a = v.activities.at("dribble");
    EXPECT_EQ(a.actions, 0u);
    EXPECT_TRUE(a.slope.empty());
    EXPECT_EQ(a.pi, (std::vector<double>{0.3, 0.4}));
    // Saved again it is a version-2 file that keeps "not recorded" ...
    fl::saveVectors(dir.file("new.yaml"), v);
    EXPECT_NE(fl::test::readFile(dir.file("new.yaml")).find("fuzzball-vectors/2"), std::string::npos);
    EXPECT_TRUE(fl::loadVectors(dir.file("new.yaml")) == v);
    // ... and a version-1 phc file loads as before.
    fl::test::writeFile(dir.file("phc.yaml"), fl::test::asVersion1(kValid));
    EXPECT_EQ(fl::loadVectors(dir.file("phc.yaml")).activities.at("pass").q[3], 4.0);
}

// A copy cut short at any byte (a full disk, a copy interrupted) does not load, and
// the error names the file; past the header it also names a field.
TEST(VectorFile, EveryTruncationIsAnError) {
    fl::AgentVectors v;
    v.unum = 4;
    v.activities["dribble"] = activity("pdwolf", 2, 1, 0.5);
    v.activities["pass"] = activity("wolf", 2, 2, 1.5);
    const std::string full = fl::formatVectors(v);
    const std::size_t header = full.find("format:");
    ASSERT_EQ(full.back(), '\n');
    const std::string path = "/data/cut.yaml";
    for (std::size_t n = 0; n + 1 < full.size(); ++n) {
        try {
            fl::parseVectors(full.substr(0, n), path);
            ADD_FAILURE() << "loaded a copy cut at byte " << n << " of " << full.size();
        } catch (const fl::VectorFileError& e) {
            EXPECT_EQ(e.file(), path);
            if (n > header + 8) {
                EXPECT_FALSE(e.field().empty()) << "cut at " << n << ": " << e.what();
            }
        }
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
    v = agent();
    v.activities.at("tileworld").slope2.pop_back();
    EXPECT_THROW(fl::saveVectors(dir.file("bad.yaml"), v), fl::VectorFileError);
    v = agent();
    v.activities.at("pass").actions = 5;  // phc has no slopes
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
