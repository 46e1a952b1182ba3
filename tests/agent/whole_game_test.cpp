// Whole games on fuzzball-server in synch mode, started from the built binaries on free
// loopback ports: ours (scripts/start.sh) vs the scripted baseline and ours vs ours, with
// server::half_time=60. Checks: the game reaches time over without a crash or a stall, every
// process ends normally, no player is left behind, our set plays never run into the
// referee's drop ball, two of our players do not chase the ball together for long, and
// against the baseline we win by three goals or more. A binary that is not built skips the
// game with a message naming it, and fails it in CI (CI=true): CI never skips to green.
// FUZZBALL_BIN_DIR names another folder of binaries (default: this build's bin/).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <netinet/in.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <thread>

#include "core/play_mode.hpp"
#include "core/rcg/rcg_reader.hpp"
#include "tests/core/shared_data.hpp"

namespace fuzzball {
namespace {

namespace fs = std::filesystem;
using core::PlayMode;

std::string binDir() {
    if (const char* env = std::getenv("FUZZBALL_BIN_DIR"); env && *env) return env;
    return std::string(FUZZBALL_BINARY_DIR) + "/bin";
}
const std::string kBin = binDir();
const std::string kSource = FUZZBALL_SOURCE_DIR;
constexpr int kHalfTime = 60;  // seconds of game time: 600 cycles per half
// Goals by which we must beat the scripted baseline in those 1200 cycles.
constexpr int kBaselineMargin = 3;

pid_t spawn(const std::vector<std::string>& args, const std::string& out,
            const std::vector<std::string>& env = {}) {
    const pid_t pid = fork();
    if (pid == 0) {
        setpgid(0, 0);  // its own group: the test stops it and its children together
        FILE* f = std::fopen(out.c_str(), "w");
        if (f) {
            dup2(fileno(f), 1);
            dup2(fileno(f), 2);
        }
        for (const auto& e : env) putenv(const_cast<char*>(e.c_str()));
        std::vector<char*> argv;
        for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
        argv.push_back(nullptr);
        execv(argv[0], argv.data());
        _exit(127);
    }
    return pid;
}

// Exit code, or -1 if still running after timeout_s.
int waitFor(pid_t pid, double timeout_s) {
    const auto until = std::chrono::steady_clock::now() +
                       std::chrono::milliseconds(static_cast<int>(timeout_s * 1000));
    while (true) {
        int status = 0;
        const pid_t r = waitpid(pid, &status, WNOHANG);
        if (r == pid) return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
        if (r < 0) return -2;
        if (std::chrono::steady_clock::now() > until) return -1;
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
}

void stopGroup(pid_t pid) {
    kill(-pid, SIGTERM);
    if (waitFor(pid, 5.0) == -1) {
        kill(-pid, SIGKILL);
        waitFor(pid, 5.0);
    }
}

bool udpPortFree(int port) {
    const int s = socket(AF_INET, SOCK_DGRAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    a.sin_port = htons(static_cast<uint16_t>(port));
    const bool ok = bind(s, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
    close(s);
    return ok;
}

int freePortTriple() {
    std::mt19937 rng(static_cast<unsigned>(getpid()) * 7919u +
                     static_cast<unsigned>(std::chrono::steady_clock::now().time_since_epoch().count()));
    std::uniform_int_distribution<int> d(20000, 60000);
    for (int i = 0; i < 200; ++i) {
        const int p = d(rng);
        if (udpPortFree(p) && udpPortFree(p + 1) && udpPortFree(p + 2)) return p;
    }
    return -1;
}

std::string readFile(const std::string& path) {
    std::ifstream in(path);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

bool isSetPlayOf(PlayMode m, char side) {
    switch (m) {
        case PlayMode::KickOff_L: case PlayMode::KickIn_L: case PlayMode::FreeKick_L:
        case PlayMode::CornerKick_L: case PlayMode::GoalKick_L: case PlayMode::IndFreeKick_L:
            return side == 'l';
        case PlayMode::KickOff_R: case PlayMode::KickIn_R: case PlayMode::FreeKick_R:
        case PlayMode::CornerKick_R: case PlayMode::GoalKick_R: case PlayMode::IndFreeKick_R:
            return side == 'r';
        default: return false;
    }
}

struct ChaseStats {
    int play_on_cycles = 0;
    int two_chaser_cycles = 0;
    int longest_run = 0;
};

// From the players' traces (time mode activity ...): cycles with two or more chasers.
ChaseStats chaseStats(const std::string& dir, const std::string& team) {
    std::map<int, int> chasers;
    std::map<int, bool> play_on;
    for (const auto& e : fs::directory_iterator(dir)) {
        const std::string name = e.path().filename().string();
        if (name.rfind(team + "_", 0) != 0 || e.path().extension() != ".trace") continue;
        std::ifstream in(e.path());
        std::string line;
        int last_time = -1;
        while (std::getline(in, line)) {
            if (line.empty() || line[0] == '#') continue;
            std::istringstream s(line);
            int t;
            std::string mode, act;
            s >> t >> mode >> act;
            if (t == last_time) continue;  // stopped clock: one entry per game cycle
            last_time = t;
            if (mode != "play_on") continue;
            play_on[t] = true;
            if (act == "chase") ++chasers[t];
        }
    }
    ChaseStats st;
    int run = 0, prev = -10;
    for (const auto& [t, on] : play_on) {
        (void)on;
        ++st.play_on_cycles;
        const bool two = chasers[t] >= 2;
        if (two) {
            ++st.two_chaser_cycles;
            run = (prev == t - 1) ? run + 1 : 1;
            prev = t;
            st.longest_run = std::max(st.longest_run, run);
        }
    }
    return st;
}

struct GameOutcome {
    bool ran = false;
    core::rcg::GameLog log;
    std::string dir;
};

class WholeGame : public ::testing::Test {
protected:
    void SetUp() override {
        for (const char* b : {"fuzzball-server", "fuzzball-player", "fuzzball-goalie"}) {
            if (!fs::exists(kBin + "/" + b)) {
                const std::string why =
                    kBin + "/" + b +
                    " is not built; build the targets "
                    "fuzzball-server, fuzzball-player and fuzzball-goalie to run whole games";
                if (test::runningInCi())
                    GTEST_FAIL() << why << " (CI: a missing binary is a failure)";
                GTEST_SKIP() << why;
            }
        }
        dir_ = (fs::temp_directory_path() / ("fuzzball_game_" + std::to_string(getpid()) + "_" +
                                             ::testing::UnitTest::GetInstance()->current_test_info()->name()))
                   .string();
        fs::remove_all(dir_);
        fs::create_directories(dir_ + "/ours");
        fs::create_directories(dir_ + "/theirs");
    }
    void TearDown() override {
        for (pid_t p : pids_) stopGroup(p);
        if (!HasFailure() && !dir_.empty()) fs::remove_all(dir_);
        else if (!dir_.empty()) std::printf("game files kept in %s\n", dir_.c_str());
    }

    // Plays one game; opponent "baseline" or "self".
    void play(const std::string& opponent) {
        const int port = freePortTriple();
        ASSERT_GT(port, 0) << "no free UDP port triple on loopback";
        const pid_t server = spawn(
            {kBin + "/fuzzball-server", "server::port=" + std::to_string(port),
             "server::coach_port=" + std::to_string(port + 1),
             "server::olcoach_port=" + std::to_string(port + 2), "server::synch_mode=true",
             "server::auto_mode=true", "server::half_time=" + std::to_string(kHalfTime),
             "server::nr_extra_halfs=0", "server::penalty_shoot_outs=false",
             "server::game_logging=true", "server::game_log_dir=" + dir_,
             "server::game_log_compression=0", "server::text_logging=false", "--seed", "7"},
            dir_ + "/server.out");
        pids_.push_back(server);
        std::this_thread::sleep_for(std::chrono::milliseconds(300));
        const std::string env = "FUZZBALL_BIN_DIR=" + kBin;
        const pid_t ours = spawn({"/bin/bash", kSource + "/scripts/start.sh", "-h", "127.0.0.1", "-p",
                                  std::to_string(port), "-t", "Fuzzball", "--log-dir", dir_ + "/ours"},
                                 dir_ + "/ours.out", {env});
        pids_.push_back(ours);
        std::this_thread::sleep_for(std::chrono::milliseconds(200));
        pid_t theirs;
        if (opponent == "baseline") {
            theirs = spawn({kBin + "/fuzzball-scripted-team", "-h", "127.0.0.1", "-p",
                            std::to_string(port), "-t", "Baseline"},
                           dir_ + "/theirs.out");
        } else {
            theirs = spawn({"/bin/bash", kSource + "/scripts/start.sh", "-h", "127.0.0.1", "-p",
                            std::to_string(port), "-t", "Fuzzball2", "--log-dir", dir_ + "/theirs"},
                           dir_ + "/theirs.out", {env});
        }
        pids_.push_back(theirs);

        // 1200 cycles plus the kick-off waits: seconds in synch mode; minutes mean a stall.
        const int server_rc = waitFor(server, 400.0);
        ASSERT_NE(server_rc, -1) << "the game did not end within 400 s (stall?); server output:\n"
                                 << readFile(dir_ + "/server.out");
        EXPECT_EQ(server_rc, 0) << readFile(dir_ + "/server.out");
        const int ours_rc = waitFor(ours, 30.0);
        const int theirs_rc = waitFor(theirs, 30.0);
        EXPECT_EQ(ours_rc, 0) << "our team did not end normally:\n" << readFile(dir_ + "/ours.out");
        EXPECT_EQ(theirs_rc, 0) << "the opponent did not end normally:\n" << readFile(dir_ + "/theirs.out");
        pids_.clear();

        std::string rcg;
        for (const auto& e : fs::directory_iterator(dir_))
            if (e.path().extension() == ".rcg") rcg = e.path().string();
        ASSERT_FALSE(rcg.empty()) << "no game log in " << dir_;
        auto log = core::rcg::readGameLogFile(rcg);
        ASSERT_TRUE(log) << log.error().describe();
        outcome_.log = std::move(*log);
        outcome_.ran = true;
    }

    // Our teams by name with the folder of their traces; the side each got comes from the log
    // (the first team to connect is the left one).
    void checkGame(const std::vector<std::pair<std::string, std::string>>& teams) {
        const core::rcg::GameLog& g = outcome_.log;
        ASSERT_FALSE(g.play_modes.empty());
        ASSERT_FALSE(g.shows.empty());
        ASSERT_FALSE(g.teams.empty());
        std::vector<std::pair<std::string, char>> our_teams;
        for (const auto& [team, trace_dir] : teams) {
            (void)trace_dir;
            const char side = g.teams.back().left == team ? 'l' : 'r';
            our_teams.push_back({team, side});
        }
        // Time over reached, after both halves.
        EXPECT_EQ(g.play_modes.back().mode, PlayMode::TimeOver);
        EXPECT_GE(g.shows.back().time, 2 * kHalfTime * 10);
        // Nobody left behind: all 22 on the field in the last cycle before time over.
        const int end = g.play_modes.back().time;
        const core::rcg::Show* last = nullptr;
        for (const auto& s : g.shows)
            if (s.time < end) last = &s;
        ASSERT_NE(last, nullptr);
        int connected = 0;
        for (const auto& p : last->players) connected += p.connected() ? 1 : 0;
        EXPECT_EQ(connected, 22);
        // Our set plays end (ball played) well before the referee's drop ball.
        const int drop = g.server_params ? g.server_params->drop_ball_time : 100;
        for (size_t i = 0; i + 1 < g.play_modes.size(); ++i) {
            for (const auto& [team, side] : our_teams) {
                (void)team;
                if (!isSetPlayOf(g.play_modes[i].mode, side)) continue;
                const int len = g.play_modes[i + 1].time - g.play_modes[i].time;
                EXPECT_LT(len, drop) << core::playModeName(g.play_modes[i].mode) << " at "
                                     << g.play_modes[i].time << " lasted " << len << " cycles";
                EXPECT_NE(g.play_modes[i + 1].mode, PlayMode::DropBall);
            }
        }
        const auto& t = g.teams.back();
        std::printf("final score: %s %d - %d %s (%zu play-mode changes)\n", t.left.c_str(),
                    t.left_score, t.right_score, t.right.c_str(), g.play_modes.size());
        for (const auto& [team, trace_dir] : teams) {
            const ChaseStats c = chaseStats(dir_ + "/" + trace_dir, team);
            std::printf("%s: %d play-on cycles, %d with two chasers (%.1f%%), longest run %d\n",
                        team.c_str(), c.play_on_cycles, c.two_chaser_cycles,
                        c.play_on_cycles ? 100.0 * c.two_chaser_cycles / c.play_on_cycles : 0.0,
                        c.longest_run);
            EXPECT_GT(c.play_on_cycles, 500);
            EXPECT_LE(c.longest_run, 25) << team << ": two players chased together too long";
            EXPECT_LE(c.two_chaser_cycles, c.play_on_cycles / 10) << team;
        }
    }

    std::string dir_;
    std::vector<pid_t> pids_;
    GameOutcome outcome_;
};

TEST_F(WholeGame, OursAgainstTheScriptedBaseline) {
    if (!fs::exists(kBin + "/fuzzball-scripted-team")) {
        const std::string why = kBin + "/fuzzball-scripted-team is not built";
        if (test::runningInCi()) GTEST_FAIL() << why << " (CI: a missing binary is a failure)";
        GTEST_SKIP() << why;
    }
    play("baseline");
    if (HasFatalFailure()) return;
    checkGame({{"Fuzzball", "ours"}});
    // A win by a margin: in these 1200 cycles the team scores about 5 and concedes none.
    const auto& t = outcome_.log.teams.back();
    const bool left = t.left == "Fuzzball";
    const int ours = left ? t.left_score : t.right_score, theirs = left ? t.right_score : t.left_score;
    EXPECT_GE(ours - theirs, kBaselineMargin)
        << "against the baseline we won only " << ours << " - " << theirs;
}

TEST_F(WholeGame, OursAgainstOurselves) {
    play("self");
    if (HasFatalFailure()) return;
    checkGame({{"Fuzzball", "ours"}, {"Fuzzball2", "theirs"}});
}

}  // namespace
}  // namespace fuzzball
