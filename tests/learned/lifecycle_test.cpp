// Vectors across games through the decision's lifecycle: loaded at the start, saved at time
// over (games + 1), on a signal and when the server goes silent, every checkpoint_cycles;
// frozen with learning off; invalid or mismatched files refused; a process killed while
// saving never leaves a corrupt file. Also the factory entry and the shipped config.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>
#include <thread>

#include "agent/learned/learned_decision.hpp"
#include "agent/team_config.hpp"
#include "learning/vector_file.hpp"
#include "tests/learned/scene.hpp"

namespace fuzzball::agent::learned {
namespace {

using test::Scene;
using test::TempDir;
using core::Vec2;

std::string slurp(const std::string& path) {
    std::ifstream f(path);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
}

LearningConfig configIn(const TempDir& dir) {
    LearningConfig c;
    c.vectors_dir = dir.file("vectors");
    c.decisions_dir = dir.file("decisions");
    return c;
}

// One dribble lost to an opponent: an update of the dribble vectors with reward -30.
void onePossession(LearnedDecision& d, int t) {
    Scene s;
    s.at(Vec2(10, 5));
    s.time(t);
    d.observe(s.ctx());
    const BallDecision b = d.decide(s.ctx());
    d.executed(b, s.ctx());
    s.events.last_kick_time = t;
    s.time(t + 3);
    s.owner(BallOwner::Opponent, 4);
    d.observe(s.ctx());
}

TEST(LearnedLifecycle, SavedAtTimeOverAndLoadedNextGame) {
    TempDir dir("learned-life");
    const LearningConfig c = configIn(dir);
    learning::AgentVectors after;
    {
        auto d = LearnedDecision::create(c, 7);
        ASSERT_TRUE(d) << d.error().message;
        EXPECT_EQ((*d)->vectorPath(), dir.file("vectors/player_07.yaml"));
        onePossession(**d, 100);
        after = (*d)->vectors();
        (*d)->shutdown(ShutdownReason::TimeOver);
    }
    const learning::AgentVectors saved = learning::loadVectors(dir.file("vectors/player_07.yaml"));
    EXPECT_EQ(saved.games, 1);
    EXPECT_EQ(saved.unum, 7);
    EXPECT_EQ(saved.activities.at("dribble").q, after.activities.at("dribble").q);
    EXPECT_DOUBLE_EQ(saved.activities.at("dribble").totalReward, -30.0);
    EXPECT_NE(saved.activities.at("dribble").q, std::vector<double>(9, 20.0 / 3.0));

    // The next game starts from them, with this game's total_reward back at 0.
    auto d2 = LearnedDecision::create(c, 7);
    ASSERT_TRUE(d2) << d2.error().message;
    EXPECT_EQ((*d2)->learner(Activity::Dribble).vectors().q, saved.activities.at("dribble").q);
    EXPECT_EQ((*d2)->learner(Activity::Dribble).vectors().pi, saved.activities.at("dribble").pi);
    EXPECT_DOUBLE_EQ((*d2)->learner(Activity::Dribble).vectors().totalReward, 0.0);
    (*d2)->shutdown(ShutdownReason::TimeOver);
    EXPECT_EQ(learning::loadVectors(dir.file("vectors/player_07.yaml")).games, 2);

    // The decisions were recorded, one line per resolved possession plus the header.
    const std::string csv = slurp(dir.file("decisions/player_07.csv"));
    EXPECT_EQ(csv.rfind(std::string(kDecisionsHeader) + "\n", 0), 0u);
    // Fresh vectors value every candidate at the initial return, 20; the 5 forward directions
    // tie up to rounding, so the row names whichever one the learner took. With nobody near
    // and 45 m to their goal there were no pass or shot candidates and 5 dribble directions;
    // no heuristic (no bonus), so the last column is empty.
    const std::regex row("\n100,7,dribble,[0-4],20,opponent,-30,0,5,0,\n");
    EXPECT_TRUE(std::regex_search(csv, row)) << csv;
    EXPECT_TRUE(std::filesystem::exists(dir.file("decisions/player_07.possession")));
}

TEST(LearnedLifecycle, SignalAndSilentServerSaveWithoutCountingAGame) {
    for (auto reason : {ShutdownReason::Signal, ShutdownReason::ServerSilent}) {
        TempDir dir("learned-sig");
        auto d = LearnedDecision::create(configIn(dir), 3);
        ASSERT_TRUE(d);
        onePossession(**d, 50);
        (*d)->shutdown(reason);
        const auto v = learning::loadVectors(dir.file("vectors/player_03.yaml"));
        EXPECT_EQ(v.games, 0);
        EXPECT_EQ(v.activities.at("dribble").updates, 1);
    }
}

TEST(LearnedLifecycle, CheckpointEveryNCycles) {
    TempDir dir("learned-ckpt");
    LearningConfig c = configIn(dir);
    c.checkpoint_cycles = 100;
    auto d = LearnedDecision::create(c, 4);
    ASSERT_TRUE(d);
    Scene s;
    s.at(Vec2(0, 0));
    s.owner(BallOwner::Opponent);
    s.time(99);
    (*d)->observe(s.ctx());
    EXPECT_FALSE(std::filesystem::exists(dir.file("vectors/player_04.yaml")));
    onePossession(**d, 99);
    s.time(100);
    (*d)->observe(s.ctx());
    ASSERT_TRUE(std::filesystem::exists(dir.file("vectors/player_04.yaml")));
    EXPECT_EQ(learning::loadVectors(dir.file("vectors/player_04.yaml")).activities.at("dribble").updates, 1);
}

TEST(LearnedLifecycle, LearningOffNeverWrites) {
    TempDir dir("learned-off");
    LearningConfig c = configIn(dir);
    {
        auto d = LearnedDecision::create(c, 5);
        onePossession(**d, 10);
        (*d)->shutdown(ShutdownReason::TimeOver);
    }
    const std::string before = slurp(dir.file("vectors/player_05.yaml"));
    c.learning = false;
    c.checkpoint_cycles = 1;
    auto d = LearnedDecision::create(c, 5);
    ASSERT_TRUE(d);
    EXPECT_FALSE((*d)->learning());
    onePossession(**d, 10);
    EXPECT_EQ((*d)->learner(Activity::Dribble).vectors().updates, 1);  // the loaded count, unchanged
    (*d)->shutdown(ShutdownReason::TimeOver);
    EXPECT_EQ(slurp(dir.file("vectors/player_05.yaml")), before);
}

TEST(LearnedLifecycle, GoalieDoesNotLearn) {
    TempDir dir("learned-goalie");
    auto d = LearnedDecision::create(configIn(dir), 1);
    ASSERT_TRUE(d) << d.error().message;
    const learning::AgentVectors fresh = (*d)->vectors();
    // A possession of the goalie's with a reward: recorded, but nothing changes or is saved.
    Scene s;
    s.view.goalie = true;
    s.at(Vec2(10, 5));
    s.time(100);
    (*d)->observe(s.ctx());
    (*d)->executed((*d)->decide(s.ctx()), s.ctx());
    s.events.last_kick_time = 100;
    s.time(103);
    s.owner(BallOwner::Opponent, 4);
    (*d)->observe(s.ctx());
    ASSERT_TRUE((*d)->lastRecord());
    EXPECT_TRUE((*d)->lastRecord()->reward);
    EXPECT_EQ((*d)->vectors(), fresh);
    (*d)->shutdown(ShutdownReason::TimeOver);
    EXPECT_FALSE(std::filesystem::exists(dir.file("vectors/player_01.yaml")));
}

TEST(LearnedLifecycle, InvalidOrMismatchedFilesAreRefused) {
    TempDir dir("learned-bad");
    LearningConfig c = configIn(dir);
    std::filesystem::create_directories(dir.file("vectors"));
    {
        std::ofstream f(dir.file("vectors/player_06.yaml"));
        f << "format: fuzzball-vectors/1\nteam: Fuzzball\nunum: 6\ngames: x\nactivities: {}\n";
    }
    auto d = LearnedDecision::create(c, 6);
    ASSERT_FALSE(d);
    EXPECT_NE(d.error().message.find("player_06.yaml"), std::string::npos) << d.error().message;
    EXPECT_NE(d.error().message.find("games"), std::string::npos) << d.error().message;

    // Vectors learned with Q-learning do not load into a PHC player.
    LearningConfig q = c;
    q.algorithm = "q";
    {
        auto dq = LearnedDecision::create(q, 8);
        (*dq)->shutdown(ShutdownReason::TimeOver);
    }
    auto dp = LearnedDecision::create(c, 8);
    ASSERT_FALSE(dp);
    EXPECT_NE(dp.error().message.find("player_08.yaml"), std::string::npos) << dp.error().message;
}

TEST(LearnedLifecycle, KilledWhileSavingNeverCorrupts) {
    TempDir dir("learned-kill");
    const LearningConfig c = configIn(dir);
    {
        auto d = LearnedDecision::create(c, 9);
        (*d)->shutdown(ShutdownReason::TimeOver);
    }
    for (int round = 0; round < 5; ++round) {
        const pid_t pid = fork();
        ASSERT_GE(pid, 0);
        if (pid == 0) {
            // Learn and save as fast as possible until killed.
            auto d = LearnedDecision::create(c, 9);
            if (!d) _exit(3);
            for (int t = 0;; t += 10) {
                onePossession(**d, t);
                (*d)->save(false);
            }
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(40 + 17 * round));
        ::kill(pid, SIGKILL);
        int status = 0;
        ::waitpid(pid, &status, 0);
        ASSERT_TRUE(WIFSIGNALED(status)) << "the child ended by itself: " << status;
        // Whatever moment it died at, the file is a complete, valid vector file ...
        learning::AgentVectors v;
        ASSERT_NO_THROW(v = learning::loadVectors(dir.file("vectors/player_09.yaml"))) << "round " << round;
        EXPECT_EQ(v.unum, 9);
        // ... and the next game's player starts from it.
        auto next = LearnedDecision::create(c, 9);
        ASSERT_TRUE(next) << next.error().message;
    }
}

TEST(LearnedLifecycle, FactoryAndShippedConfig) {
    EXPECT_NE(std::find(decisionNames().begin(), decisionNames().end(), "learned"), decisionNames().end());
    TempDir dir("learned-factory");
    const std::string shipped = std::string(FUZZBALL_SOURCE_DIR) + "/config/learning.yaml";
    auto loaded = loadLearningConfig(shipped);
    ASSERT_TRUE(loaded) << loaded.error().message;
    // The shipped file equals the built-in defaults (except where the vectors go).
    const LearningConfig def;
    EXPECT_EQ(loaded->algorithm, def.algorithm);
    EXPECT_EQ(loaded->labels, def.labels);
    EXPECT_EQ(loaded->learning, def.learning);
    EXPECT_EQ(loaded->checkpoint_cycles, def.checkpoint_cycles);
    EXPECT_EQ(loaded->outcome_timeout_cycles, def.outcome_timeout_cycles);
    EXPECT_DOUBLE_EQ(loaded->learner.alpha, 0.1);
    EXPECT_DOUBLE_EQ(loaded->learner.gamma, 0.3);
    EXPECT_DOUBLE_EQ(loaded->learner.delta, 0.5);
    EXPECT_DOUBLE_EQ(loaded->learner.deltaWin, 0.2);
    EXPECT_DOUBLE_EQ(loaded->learner.deltaLose, 0.8);
    EXPECT_DOUBLE_EQ(loaded->pass.distance_m.max, def.pass.distance_m.max);
    EXPECT_DOUBLE_EQ(loaded->pass.forward_m.min, def.pass.forward_m.min);
    EXPECT_DOUBLE_EQ(loaded->dribble.goal_angle_deg.max, def.dribble.goal_angle_deg.max);
    EXPECT_DOUBLE_EQ(loaded->shoot.goalie_dy_m.max, def.shoot.goalie_dy_m.max);
    EXPECT_DOUBLE_EQ(loaded->shoot.max_distance_m, def.shoot.max_distance_m);
    EXPECT_DOUBLE_EQ(loaded->rewards.pass_intercepted, def.rewards.pass_intercepted);
    EXPECT_DOUBLE_EQ(loaded->rewards.shoot_goal, def.rewards.shoot_goal);
    EXPECT_DOUBLE_EQ(loaded->rewards.dribble_max, def.rewards.dribble_max);
    // Where it departs from the thesis's defaults: it starts from the if-else play.
    EXPECT_DOUBLE_EQ(loaded->heuristic_bonus, 10.0);
    EXPECT_DOUBLE_EQ(loaded->initial_return, 0.0);
    EXPECT_DOUBLE_EQ(def.heuristic_bonus, 0.0);
    EXPECT_DOUBLE_EQ(def.initial_return, 20.0);
    EXPECT_EQ(loaded->vectors_dir,
              std::filesystem::weakly_canonical(std::string(FUZZBALL_SOURCE_DIR) + "/out/vectors").string());

    // makeDecision("learned") through the environment the player's options set.
    auto team = loadTeamConfig(std::string(FUZZBALL_SOURCE_DIR) + "/config/team.yaml");
    ASSERT_TRUE(team) << team.error().message;
    setenv("FUZZBALL_VECTORS_DIR", dir.file("v").c_str(), 1);
    setenv("FUZZBALL_LEARNING", "off", 1);
    auto d = makeDecision("learned", *team, 10);
    unsetenv("FUZZBALL_VECTORS_DIR");
    unsetenv("FUZZBALL_LEARNING");
    ASSERT_TRUE(d) << d.error().message;
    EXPECT_EQ((*d)->name(), "learned");
    const auto* ld = dynamic_cast<const LearnedDecision*>(d->get());
    ASSERT_NE(ld, nullptr);
    EXPECT_FALSE(ld->learning());
    EXPECT_EQ(ld->vectorPath(), dir.file("v/player_10.yaml"));
}

TEST(LearnedConfig, ErrorsNameFileAndKey) {
    TempDir dir("learned-cfg");
    const auto write = [&](const std::string& text) {
        std::ofstream f(dir.file("learning.yaml"));
        f << text;
        return dir.file("learning.yaml");
    };
    struct Case {
        std::string yaml, key;
    } cases[] = {
        {"algorithm: sarsa\n", "algorithm"},
        {"labels: 1\n", "labels"},
        {"pass:\n  distance_m: [35, 5]\n", "pass.distance_m"},
        {"dribble:\n  cone: 45\n", "dribble.cone"},
        {"rewards:\n  shoot_goal: lots\n", "rewards.shoot_goal"},
        {"learner:\n  alpha: 2\n", "learner"},
        {"learner:\n  initial_q: 20\n", "learner.initial_q"},
        {"initial_return: lots\n", "initial_return"},
        {"pass:\n  safe_margin_cycles: -101\n", "pass.safe_margin_cycles"},
        {"learning: maybe\n", "learning"},
        {"checkpoint_cycles: -5\n", "checkpoint_cycles"},
        {"nonsense: 1\n", "nonsense"},
    };
    for (const auto& k : cases) {
        auto c = loadLearningConfig(write(k.yaml));
        ASSERT_FALSE(c) << k.yaml;
        EXPECT_NE(c.error().message.find(dir.file("learning.yaml")), std::string::npos) << c.error().message;
        EXPECT_NE(c.error().message.find(k.key), std::string::npos) << c.error().message;
    }
    auto ok = loadLearningConfig(write("algorithm: wolf\nvectors_dir: vec\n"));
    ASSERT_TRUE(ok) << ok.error().message;
    EXPECT_EQ(ok->algorithm, "wolf");
    EXPECT_EQ(ok->vectors_dir, dir.file("vec"));
    setenv("FUZZBALL_LEARNING", "sometimes", 1);
    EXPECT_FALSE(applyEnvironment(*ok));
    unsetenv("FUZZBALL_LEARNING");
}

}  // namespace
}  // namespace fuzzball::agent::learned
