// What a player of protocol 15-17 is sent, in process: no synch_see at connection, see messages
// on rcssserver's classic visual ticks (VisualClock), the v14 sense_body, and synch_see on
// request. The recordings protocol_v15..17 check the same against rcssserver over UDP.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "server/simulation.hpp"
#include "server/timer/timer.hpp"
#include "server/timer/visual_clock.hpp"
#include "tests/server/recording_outbox.hpp"

namespace fuzzball::server {
namespace {

using testing::Recorder;

SimulationOptions synchMode() {
    SimulationOptions o;
    o.write_logs = false;
    o.seed = 7;
    o.sp.synch_mode = true;
    o.pp.random_seed = 1;
    return o;
}

int count(const std::vector<std::string>& msgs, const std::string& prefix) {
    int n = 0;
    for (const auto& m : msgs) n += m.rfind(prefix, 0) == 0;
    return n;
}

TEST(ServerVisualClock, TicksOfRcssserversPeriod) {
    core::ServerParams sp;
    sp.synch_mode = true;
    VisualClock clock(sp);
    ASSERT_EQ(clock.stepsPerPeriod(), 3);
    EXPECT_EQ(clock.ticksAfter(0), (std::vector<int>{0, 40, 80}));
    EXPECT_EQ(clock.ticksAfter(1), (std::vector<int>{20, 50, 90}));  // rcssserver's first step
    EXPECT_EQ(clock.ticksAfter(2), (std::vector<int>{30, 70}));
    clock.pin(10, 2);  // step 10 falls at step 2 of the period
    EXPECT_EQ(clock.ticksAfter(10), (std::vector<int>{30, 70}));
    EXPECT_EQ(clock.ticksAfter(11), (std::vector<int>{0, 40, 80}));
}

TEST(ServerProtocolVersion, V15SeesOnTheClassicTicksUntilSynchSee) {
    Recorder out;
    Simulation sim(synchMode(), out);
    ASSERT_TRUE(sim.connectPlayer(1, "(init TeamA (version 15))"));
    const auto burst = out.take(1);
    EXPECT_EQ(count(burst, "(ok synch_see)"), 0);
    EXPECT_EQ(burst[3].find("unum_far_length"), std::string::npos);  // a v18 player_type field
    SteppedTimer timer(sim);
    sim.receive(1, "(change_view narrow low)");  // a see on every tick
    timer.cycle();
    out.take(1);
    std::vector<int> per_cycle;
    for (int i = 0; i < 6; ++i) {
        timer.cycle();
        const auto m = out.take(1);
        per_cycle.push_back(count(m, "(see "));
        ASSERT_EQ(count(m, "(sense_body "), 1);
        for (const auto& body : m) {
            if (body.rfind("(sense_body ", 0) != 0) continue;
            EXPECT_EQ(body.find("focus_point"), std::string::npos) << "v14 sense_body";
            EXPECT_EQ(body.find("change_focus"), std::string::npos);
        }
        sim.receive(1, "(done)");
    }
    // rcssserver's 8 ticks per 300 ms period (3, 3, 2 per step)
    int total = 0;
    for (int n : per_cycle) total += n;
    EXPECT_EQ(total, 16) << "6 cycles = 2 periods of 8 ticks";
    sim.receive(1, "(synch_see)");
    EXPECT_EQ(count(out.take(1), "(ok synch_see)"), 1);
    sim.receive(1, "(change_view narrow low)");  // refused in synch_see
    sim.receive(1, "(change_view narrow)");
    for (int i = 0; i < 3; ++i) {
        timer.cycle();
        EXPECT_EQ(count(out.take(1), "(see "), 1) << "synch_see narrow: one see a cycle";
        sim.receive(1, "(done)");
    }
}

TEST(ServerProtocolVersion, V19KeepsTheFocusPointAndSynchSee) {
    Recorder out;
    Simulation sim(synchMode(), out);
    ASSERT_TRUE(sim.connectPlayer(1, "(init TeamA (version 19))"));
    EXPECT_EQ(count(out.take(1), "(ok synch_see)"), 1);
    SteppedTimer timer(sim);
    timer.cycle();
    const auto m = out.take(1);
    ASSERT_FALSE(m.empty());
    EXPECT_NE(m[0].find("(change_focus 0)"), std::string::npos);
    EXPECT_NE(m[0].find("(focus_point 0 0)"), std::string::npos);
}

TEST(ServerProtocolVersion, GoalieChangeReachesV16AndLaterOnly) {
    Recorder out;
    Simulation sim(synchMode(), out);
    ASSERT_TRUE(sim.connectPlayer(1, "(init TeamA (version 15))"));
    ASSERT_TRUE(sim.connectPlayer(2, "(init TeamA (version 16))"));
    ASSERT_TRUE(sim.connectPlayer(3, "(init TeamB (version 19))"));
    ASSERT_TRUE(sim.connectOnlineCoach(4, "(init TeamA (version 19))"));
    for (ClientId c = 1; c <= 4; ++c) out.take(c);
    sim.receive(4, "(change_player_type 2 goalie)");
    const std::string msg = "(change_player_type l 2 goalie)";
    EXPECT_EQ(count(out.take(1), msg), 0) << "v15";
    EXPECT_EQ(count(out.take(2), msg), 1) << "v16";
    EXPECT_EQ(count(out.take(3), msg), 1) << "v19, other team";
    const auto coach = out.take(4);
    EXPECT_EQ(count(coach, msg), 1);
    EXPECT_EQ(count(coach, "(ok change_player_type 2 goalie)"), 1);
    sim.receive(4, "(change_player_type 1 goalie)");
    EXPECT_EQ(count(out.take(4), "(error goalie_already_exists)"), 1);
}

}  // namespace
}  // namespace fuzzball::server
