// In-process tests of the Simulation through its transport-independent interface: the
// handshake replies of reference 1, per-cycle command rules of 3.2, the sensor phase, and
// independent, reproducible instances in one process.
#include <gtest/gtest.h>

#include <map>
#include <string>
#include <vector>

#include "server/sensors/audio.hpp"
#include "server/simulation.hpp"
#include "tests/server/recording_outbox.hpp"
#include "server/timer/timer.hpp"

namespace fuzzball::server {
namespace {

using testing::Recorder;

SimulationOptions noiseOff() {
    SimulationOptions o;
    o.write_logs = false;
    o.seed = 42;
    o.sp.synch_mode = true;
    o.sp.coach = true;
    o.sp.coach_w_referee = true;
    o.sp.player_rand = 0;
    o.sp.ball_rand = 0;
    o.sp.kick_rand = 0;
    o.sp.fullstate_l = true;
    o.sp.fullstate_r = true;
    o.pp.random_seed = 1;
    return o;
}

bool starts(const std::string& s, const std::string& p) { return s.rfind(p, 0) == 0; }

TEST(ServerSimulation, InitBurstAndErrors) {
    Recorder out;
    Simulation sim(noiseOff(), out);
    ASSERT_TRUE(sim.connectPlayer(1, "(init TeamA (version 19))"));
    auto m = out.take(1);
    ASSERT_EQ(m.size(), 1u + 1 + 1 + 18 + 1);
    EXPECT_EQ(m[0], "(init l 1 before_kick_off)");
    EXPECT_TRUE(starts(m[1], "(server_param (audio_cut_dist 50)"));
    EXPECT_TRUE(starts(m[2], "(player_param "));
    EXPECT_TRUE(starts(m[3], "(player_type (id 0)"));
    EXPECT_TRUE(starts(m[20], "(player_type (id 17)"));
    EXPECT_EQ(m[21], "(ok synch_see)");

    struct Case {
        const char* text;
        const char* reply;
    };
    ASSERT_TRUE(sim.connectPlayer(2, "(init TeamB (version 19) (goalie))"));
    out.take(2);
    const Case cases[] = {
        {"(init TeamC (version 19))", "(error no_more_team)"},
        {"(init ABCDEFGHIJKLMNOP (version 19))", "(error illegal_teamname_or_too_long_teamname)"},
        {"(init TeamA (version 20))", "(error no_more_player_or_goalie_or_illegal_client_version)"},
        {"(init TeamB (version 19) (goalie))", "(error no_more_player_or_goalie_or_illegal_client_version)"},
        {"(init TeamA (version 19) (keeper))", "(error illegal_command_form)"},
        {"(dash 100)", "(error unknown_command)"},
        {"\x01\x02garbage", "(error unknown_command)"},
        {"(reconnect TeamA 1)", nullptr},
    };
    ClientId id = 10;
    for (const Case& c : cases) {
        const bool ok = sim.connectPlayer(id, c.text);
        auto r = out.take(id);
        ASSERT_FALSE(r.empty()) << c.text;
        if (c.reply) {
            EXPECT_FALSE(ok) << c.text;
            EXPECT_EQ(r[0], c.reply) << c.text;
        } else {
            EXPECT_TRUE(ok);
            EXPECT_EQ(r[0], "(reconnect l before_kick_off)");
        }
        ++id;
    }
}

TEST(ServerSimulation, TrainerNeedsCoachMode) {
    Recorder out;
    SimulationOptions o = noiseOff();
    o.sp.coach = false;
    o.sp.coach_w_referee = false;
    Simulation sim(o, out);
    EXPECT_FALSE(sim.connectTrainer(1, "(init (version 19))"));
    EXPECT_EQ(out.take(1).at(0), "(error connected_offline_coach_without_coach_mode)");
    Simulation sim2(noiseOff(), out);
    EXPECT_TRUE(sim2.connectTrainer(2, "(init (version 19))"));
    EXPECT_EQ(out.take(2).at(0), "(init ok)");
    EXPECT_FALSE(sim2.connectTrainer(3, "(init (version 19))"));
    EXPECT_EQ(out.take(3).at(0), "(error already_have_offline_coach)");
}

// The trainer's (say MSG) as rcssserver scans it: the characters [-0-9a-zA-Z ().+*/?<>_] up
// to the first other one, the command's closing parenthesis included; longer than
// say_coach_msg_size: cut there, else a last ')' dropped; nothing taken: an error.
TEST(ServerSimulation, TrainerSayKeepsWhatRcssserverScans) {
    EXPECT_EQ(Audio::trainerSayText("hello world 1+2=3?", 128), "hello world 1+2");
    EXPECT_EQ(Audio::trainerSayText("(nested) parens", 128), "(nested) parens");
    EXPECT_EQ(Audio::trainerSayText("x)=y", 128), "x");
    EXPECT_EQ(Audio::trainerSayText(std::string(140, 'a'), 128), std::string(128, 'a'));
    EXPECT_EQ(Audio::trainerSayText(std::string(127, 'b'), 128), std::string(127, 'b'));
    EXPECT_EQ(Audio::trainerSayText(std::string(128, 'b'), 128), std::string(128, 'b'));  // cut: ')' gone
    EXPECT_EQ(Audio::trainerSayText("=x", 128), "");
    Recorder out;
    Simulation sim(noiseOff(), out);
    ASSERT_TRUE(sim.connectTrainer(1, "(init (version 19))"));
    sim.receive(1, std::string("(ear on)") + '\0');
    out.take(1);
    sim.receive(1, std::string("(say =x)") + '\0');
    EXPECT_EQ(out.take(1), std::vector<std::string>{"(error illegal_command_form)"});
    sim.receive(1, std::string("(say go on=now)") + '\0');
    EXPECT_EQ(out.take(1), (std::vector<std::string>{"(hear 0 referee \"go on\")", "(ok say)"}));
}

// One player dashing in play_on: hand-computed from reference 3.3 / 4.2 (type 0, dash 100:
// accel 0.6, vel 0.6 -> moves 0.6, then decays to 0.24; stamina 8000 - 2 legs x 50 + 45).
TEST(ServerSimulation, OneBodyCommandPerCycleAndDashPhysics) {
    Recorder out;
    Simulation sim(noiseOff(), out);
    ASSERT_TRUE(sim.connectPlayer(1, "(init TeamA (version 19))"));
    ASSERT_TRUE(sim.connectTrainer(2, "(init (version 19))"));
    sim.receive(2, std::string("(change_mode play_on)(move (player TeamA 1) -10 0 0 0 0)") + '\0');
    auto tr = out.take(2);
    ASSERT_GE(tr.size(), 2u);
    EXPECT_EQ(tr[tr.size() - 2], "(ok change_mode)");
    EXPECT_EQ(tr.back(), "(ok move)");
    out.take(1);
    sim.receive(1, std::string("(dash 100)(turn 30)") + '\0');
    SteppedTimer timer(sim);
    timer.cycle();
    const Player& p = sim.world().players[0];
    EXPECT_NEAR(p.body.pos.x(), -9.4, 1e-9);
    EXPECT_NEAR(p.body.vel.x(), 0.24, 1e-9);
    EXPECT_NEAR(p.body.body, 0.0, 1e-12);  // the turn was the second body command
    EXPECT_DOUBLE_EQ(p.body.stamina, 8000.0 - 100.0 + 45.0);
    EXPECT_DOUBLE_EQ(p.body.capacity, 130600.0 - 45.0);
    auto m = out.take(1);
    ASSERT_GE(m.size(), 3u);
    EXPECT_TRUE(starts(m[0], "(sense_body 1 ")) << m[0];
    EXPECT_NE(m[0].find("(dash 1) (turn 0)"), std::string::npos) << m[0];
    EXPECT_TRUE(starts(m[1], "(fullstate 1 (pmode play_on)"));
    EXPECT_EQ(m.back(), "(think)");
}

TEST(ServerSimulation, MalformedCommandAfterGoodOnesAndNullTermination) {
    Recorder out;
    Simulation sim(noiseOff(), out);
    ASSERT_TRUE(sim.connectPlayer(1, "(init TeamA (version 19))"));
    out.take(1);
    sim.receive(1, std::string("(turn_neck 30)(dash abc)") + '\0');
    auto m = out.take(1);
    ASSERT_EQ(m.size(), 1u);
    EXPECT_EQ(m[0], "(error illegal_command_form)");
    EXPECT_NEAR(sim.world().players[0].body.neck_pending, core::deg2rad(30), 1e-9);
    sim.receive(1, "(score)");
    m = out.take(1);
    ASSERT_EQ(m.size(), 2u);
    EXPECT_EQ(m[0], "(score 0 0 0)");
    EXPECT_EQ(m[1], "(warning message_not_null_terminated)");
}

// Two instances with the same seed and inputs produce the same messages, also when they run
// interleaved cycle by cycle with a third (another seed) in the same process: nothing is
// shared between instances. The third generates other heterogeneous types
// (player::random_seed < 0) and other noise.
class NoisyRun {
public:
    explicit NoisyRun(unsigned seed) : sim_(options(seed), out_), timer_(sim_) {
        sim_.connectPlayer(1, "(init TeamA (version 19))");
        sim_.connectTrainer(2, "(init (version 19))");
        sim_.receive(2, "(change_mode play_on)");
        for (auto& m : out_.take(1)) all_.push_back(m);
    }
    static SimulationOptions options(unsigned seed) {
        SimulationOptions o = noiseOff();
        o.seed = seed;
        o.pp.random_seed = -1;
        o.sp.player_rand = 0.1;
        o.sp.fullstate_l = false;
        return o;
    }
    void cycle(int i) {
        sim_.receive(1, i % 3 ? "(dash 100)" : "(turn 40)");
        timer_.cycle();
        for (auto& m : out_.take(1)) all_.push_back(m);
    }
    const std::vector<std::string>& messages() const { return all_; }

private:
    Recorder out_;
    Simulation sim_;
    SteppedTimer timer_;
    std::vector<std::string> all_;
};

TEST(ServerSimulation, InstancesAreIndependentAndReproducible) {
    constexpr int kCycles = 30;
    NoisyRun alone(5);
    for (int i = 0; i < kCycles; ++i) alone.cycle(i);
    // a and b (same seed) and c (another) alive together, stepped in turn.
    NoisyRun a(5), b(5), c(6);
    for (int i = 0; i < kCycles; ++i) {
        a.cycle(i);
        c.cycle(i);
        b.cycle(i);
    }
    ASSERT_GT(alone.messages().size(), static_cast<size_t>(kCycles));
    EXPECT_EQ(a.messages(), alone.messages());
    EXPECT_EQ(b.messages(), alone.messages());
    EXPECT_NE(c.messages(), alone.messages());
}

TEST(ServerSimulation, RefereeDropsAStuckBall) {
    Recorder out;
    SimulationOptions o = noiseOff();
    o.sp.drop_ball_time = 10;
    Simulation sim(o, out);
    sim.connectPlayer(1, "(init TeamA (version 19))");
    sim.connectTrainer(2, "(init (version 19))");
    sim.receive(2, "(change_mode play_on)");
    out.take(1);
    SteppedTimer timer(sim);
    std::vector<std::string> heard;
    for (int i = 0; i < 10; ++i) {
        timer.cycle();
        for (auto& s : out.take(1))
            if (starts(s, "(hear")) heard.push_back(s);
    }
    ASSERT_EQ(heard.size(), 2u);
    EXPECT_EQ(heard[0], "(hear 10 referee drop_ball)");
    EXPECT_EQ(heard[1], "(hear 10 referee play_on)");
}

}  // namespace
}  // namespace fuzzball::server
