// Conformance of the server's step with the real rcssserver 19: every noise-off recording replayed
// one step at a time from its ground truth, and free runs over the longest stretches without
// trainer intervention (dash_straight, stamina_long, kick_power roll-outs, ...).
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "tests/core/shared_data.hpp"
#include "tests/server/physics/replay.hpp"
#include "tests/server/physics/trace_data.hpp"

namespace fuzzball::server::physics::testing {
namespace {

const char* const kScenarios[] = {"dash_straight",  "dash_variants", "turn_inertia",
                                  "turn_neck_view", "kick_power",    "stamina_long",
                                  "tackle",         "goalie_catch"};

// The repository's own recordings (tests/data/rcss-traces, see its README) that are pure
// physics: collisions between players, and with the ball after trainer moves (one trial every
// 20 steps, so no free run). post_collision is left to the end-to-end conformance test: whether
// an axis-parallel step meets a post depends on rounding errors of the exact coordinates, which
// the 6-digit truth does not keep.
const char* const kRepoScenarios[] = {"player_collisions"};

std::optional<Recording> load(const std::string& name, std::string* error) {
    for (const char* repo : kRepoScenarios)
        if (name == repo) return loadRecording(FUZZBALL_SOURCE_DIR "/tests/data/rcss-traces/" + name, error);
    auto dir = tracesDir();
    if (!dir) return std::nullopt;
    return loadRecording(*dir + "/" + name, error);
}

void printReport(const ReplayReport& r, const char* label) {
    std::printf("%s\n%s\n", formatTableHeader().c_str(), formatTableRow(r).c_str());
    std::printf("  [%s] compared %d steps (%d after applying the trainer's moves)\n", label,
                r.compared, r.with_trainer_moves);
    for (const auto& [reason, count] : r.skipped)
        std::printf("  skipped %3d: %s\n", count, reason.c_str());
    int shown = 0;
    for (const auto& m : r.mismatches) {
        if (++shown > 25) break;
        std::printf("  MISMATCH step %d %s: %.6g (allowed %.3g)\n", m.step, m.what.c_str(), m.error,
                    m.allowed);
    }
}

class ServerPhysicsOneStep : public ::testing::TestWithParam<const char*> {};

TEST_P(ServerPhysicsOneStep, MatchesTruth) {
    FUZZBALL_REQUIRE_RECORDINGS();
    std::string error;
    auto rec = load(GetParam(), &error);
    ASSERT_TRUE(rec) << error;
    ASSERT_EQ(rec->scenario.noise, "off");
    Replayer replayer(*rec);
    const ReplayReport r = replayer.replayOneStep();
    printReport(r, "one-step");
    EXPECT_TRUE(r.mismatches.empty()) << r.mismatches.size() << " quantities out of tolerance";
    // Most steps must be comparable, or the test proves nothing.
    EXPECT_GE(r.compared, rec->scenario.steps / 2);
}

INSTANTIATE_TEST_SUITE_P(Recordings, ServerPhysicsOneStep, ::testing::ValuesIn(kScenarios),
                         [](const auto& info) { return std::string(info.param); });
INSTANTIATE_TEST_SUITE_P(RepoRecordings, ServerPhysicsOneStep, ::testing::ValuesIn(kRepoScenarios),
                         [](const auto& info) { return std::string(info.param); });

class ServerPhysicsFreeRun : public ::testing::TestWithParam<const char*> {};

TEST_P(ServerPhysicsFreeRun, StaysWithinToleranceWithoutResync) {
    FUZZBALL_REQUIRE_RECORDINGS();
    std::string error;
    auto rec = load(GetParam(), &error);
    ASSERT_TRUE(rec) << error;
    Replayer replayer(*rec);
    const auto segments = freeSegments(replayer.replayOneStep(), *rec, 20);
    ASSERT_FALSE(segments.empty()) << "no stretch of 20 steps without trainer commands";
    int total = 0;
    for (const auto& [first, last] : segments) {
        const ReplayReport r = replayer.freeRun(first, last);
        char label[64];
        std::snprintf(label, sizeof label, "free run %d..%d", first, last);
        printReport(r, label);
        total += r.compared;
        EXPECT_EQ(r.compared, last - first);
        EXPECT_TRUE(r.mismatches.empty()) << label;
    }
    EXPECT_GE(total, 20);
}

INSTANTIATE_TEST_SUITE_P(Recordings, ServerPhysicsFreeRun, ::testing::ValuesIn(kScenarios),
                         [](const auto& info) { return std::string(info.param); });


const char* const kNoisyScenarios[] = {"noisy_walk", "noisy_play", "noisy_long"};

class ServerPhysicsNoiseBounds : public ::testing::TestWithParam<const char*> {};

TEST_P(ServerPhysicsNoiseBounds, RecordedResultWithinTheNoise) {
    FUZZBALL_REQUIRE_RECORDINGS();
    std::string error;
    auto rec = load(GetParam(), &error);
    ASSERT_TRUE(rec) << error;
    ASSERT_EQ(rec->scenario.noise, "default");
    Replayer replayer(*rec);
    const ReplayReport r = replayer.replayWithNoiseBounds();
    printReport(r, "noise bounds");
    std::printf("  worst error / allowed: %.3f\n", r.worst_budget_use);
    EXPECT_TRUE(r.mismatches.empty()) << r.mismatches.size() << " quantities out of bounds";
    EXPECT_GE(r.compared, rec->scenario.steps / 2);
}

INSTANTIATE_TEST_SUITE_P(Recordings, ServerPhysicsNoiseBounds, ::testing::ValuesIn(kNoisyScenarios),
                         [](const auto& info) { return std::string(info.param); });

// The only recorded goal-post contacts (noisy_long, three player bounces): our post
// handling reproduces each with some noise draw inside the server's bound.
TEST(ServerPhysicsNoiseBounds, PostBouncesExplainedByNoise) {
    FUZZBALL_REQUIRE_RECORDINGS();
    std::string error;
    auto rec = load("noisy_long", &error);
    ASSERT_TRUE(rec) << error;
    Replayer replayer(*rec);
    const auto bounces = replayer.explainPostBounces();
    ASSERT_EQ(bounces.size(), 3u);
    for (const auto& b : bounces) {
        std::printf("  post bounce step %d %s: residual %.2e with noise %.4f of max %.4f\n", b.step,
                    b.who.c_str(), b.residual, b.noise, b.max_noise);
        // rcg values are quantised to 1e-4: input and output rounding plus the grid step.
        EXPECT_LT(b.residual, 5e-4) << "step " << b.step << " " << b.who;
    }
}

// The conformance table of docs/server.md, printed and checked: every scenario passes with
// the number of compared and skipped steps the table gives, so the one-step replay cannot
// quietly compare less than documented.
struct TableRow {
    const char* scenario;
    int compared, skipped;
};
const TableRow kDocumentedTable[] = {
    {"dash_straight", 70, 0}, {"dash_variants", 163, 0}, {"turn_inertia", 48, 0},
    {"turn_neck_view", 62, 0}, {"kick_power", 294, 0}, {"stamina_long", 400, 0},
    {"tackle", 176, 0},        {"goalie_catch", 177, 0},  {"player_collisions", 215, 0},
};

TEST(ServerPhysicsConformance, TableAsDocumented) {
    FUZZBALL_REQUIRE_RECORDINGS();
    std::printf("%s\n", formatTableHeader().c_str());
    for (const TableRow& row : kDocumentedTable) {
        std::string error;
        auto rec = load(row.scenario, &error);
        ASSERT_TRUE(rec) << error;
        Replayer replayer(*rec);
        const ReplayReport r = replayer.replayOneStep();
        std::printf("%s\n", formatTableRow(r).c_str());
        int skipped = 0;
        for (const auto& [reason, count] : r.skipped) skipped += count;
        EXPECT_EQ(r.compared, row.compared) << row.scenario;
        EXPECT_EQ(skipped, row.skipped) << row.scenario;
        EXPECT_TRUE(r.mismatches.empty()) << row.scenario;
    }
}

}  // namespace
}  // namespace fuzzball::server::physics::testing
