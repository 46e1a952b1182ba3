// Monitors on the player port (reference 7.1) and the online coach (1.9, 2.8), in-process.
#include <gtest/gtest.h>

#include <map>
#include <string>
#include <vector>

#include "core/sexp.hpp"
#include "server/protocol/coach_say.hpp"
#include "server/simulation.hpp"
#include "tests/server/recording_outbox.hpp"
#include "server/timer/timer.hpp"

namespace fuzzball::server {
namespace {

using testing::Recorder;

SimulationOptions opts() {
    SimulationOptions o;
    o.write_logs = false;
    o.seed = 1;
    o.sp.synch_mode = true;
    o.pp.random_seed = 1;
    return o;
}

bool starts(const std::string& s, const std::string& p) { return s.rfind(p, 0) == 0; }

TEST(monitor_Protocol, V5AndV4ShowsAndDispstart) {
    Recorder out;
    Simulation sim(opts(), out);
    sim.connectPlayer(1, "(init TeamA (version 19))");
    sim.connectPlayer(2, "(init TeamB (version 19))");
    ASSERT_TRUE(sim.connectPlayer(10, "(dispinit version 5)"));
    ASSERT_TRUE(sim.connectPlayer(11, "(dispinit version 4)"));
    EXPECT_FALSE(sim.connectPlayer(12, "(dispinit)"));  // binary v1: not offered
    auto burst = out.take(10);
    ASSERT_EQ(burst.size(), 20u);
    EXPECT_TRUE(starts(burst[0], "(server_param "));
    EXPECT_TRUE(starts(burst[1], "(player_param "));
    EXPECT_TRUE(starts(burst[19], "(player_type (id 17)"));
    out.take(11);
    SteppedTimer timer(sim);
    timer.cycle();
    auto v5 = out.take(10);
    auto v4 = out.take(11);
    ASSERT_EQ(v5.size(), 1u);  // monitors are not asked to think
    ASSERT_EQ(v4.size(), 1u);
    EXPECT_TRUE(starts(v5[0], "(show 0 (pm 1) (tm TeamA TeamB 0 0) ((b) 0 0 0 0) ((l 1) 0 0x1 -3 -37 "));
    auto doc = core::SexpDocument::parse(v5[0]);
    ASSERT_TRUE(doc);
    const core::Sexp show = doc->roots()[0];
    ASSERT_EQ(show.size(), 1u + 1 + 2 + 1 + 22);
    EXPECT_TRUE(show[5].find("fp").valid());
    EXPECT_EQ(show[5].find("c").size(), 13u);
    auto doc4 = core::SexpDocument::parse(v4[0]);
    ASSERT_TRUE(doc4);
    EXPECT_FALSE(doc4->roots()[0][5].find("fp").valid());
    EXPECT_EQ(doc4->roots()[0][5].find("c").size(), 12u);
    sim.receive(10, std::string("(dispstart)") + '\0');
    EXPECT_EQ(sim.world().mode, core::PlayMode::KickOff_L);
    sim.receive(10, std::string("(dispbye)") + '\0');
    EXPECT_FALSE(sim.isClient(10));
}

TEST(monitor_OnlineCoach, InitChangePlayerTypeSayAndClang) {
    Recorder out;
    Simulation sim(opts(), out);
    sim.connectPlayer(1, "(init TeamA (version 19))");
    sim.connectPlayer(2, "(init TeamA (version 19))");
    sim.connectPlayer(3, "(init TeamB (version 19))");
    EXPECT_FALSE(sim.connectOnlineCoach(20, "(init Nobody (version 19))"));
    EXPECT_EQ(out.take(20).at(0), "(error no_such_team)");
    ASSERT_TRUE(sim.connectOnlineCoach(21, "(init TeamA Boss (version 19))"));
    EXPECT_EQ(out.take(21).at(0), "(init l ok)");
    EXPECT_FALSE(sim.connectOnlineCoach(22, "(init TeamA (version 19))"));
    EXPECT_EQ(out.take(22).at(0), "(error already_have_coach)");
    out.take(1);
    out.take(2);
    out.take(3);
    sim.receive(21, std::string("(change_player_type 2 4)") + '\0');
    EXPECT_EQ(out.take(21).at(0), "(ok change_player_type 2 4)");
    EXPECT_EQ(sim.world().players[1].type_id, 4);
    EXPECT_EQ(out.take(1).at(0), "(change_player_type 2 4)");  // teammates see the type
    EXPECT_EQ(out.take(3).at(0), "(change_player_type 2)");    // opponents only the change
    // a v7+ coach speaks CLANG: the classic quoted form does not parse
    sim.receive(21, std::string("(say \"go left\")") + '\0');
    EXPECT_EQ(out.take(21).at(0), "(error could_not_parse_say)");
    out.take(2);  // the type change
    sim.receive(2, std::string("(clang (ver 7 8))") + '\0');
    EXPECT_EQ(out.take(2).at(0), "(ok clang (ver 7 8))");
    EXPECT_EQ(out.take(21).at(0), "(clang (ver (p \"TeamA\" 2) 7 8))");  // his coach is told
    sim.receive(21, std::string("(say (freeform \"go left\"))") + '\0');
    EXPECT_EQ(out.take(21).at(0), "(ok say)");
    EXPECT_TRUE(out.take(1).empty());  // queued: heard at the next step
    sim.step();
    EXPECT_EQ(out.take(1), std::vector<std::string>{"(hear 0 online_coach_left (unsupported_clang))"});
    EXPECT_EQ(out.take(2), std::vector<std::string>{"(hear 0 online_coach_left (freeform \"go left\"))"});
    EXPECT_TRUE(out.take(3).empty());  // only the coach's own team
    sim.receive(21, std::string("(say (advice (5 (true) (do our {2} (pos (rec (pt -10 -10) (pt 0 0)))))))") + '\0');
    EXPECT_EQ(out.take(21).at(0), "(warning clang_not_supported)");
}

// rcssserver's CLANG freeform rules (coach.cpp, the CLANG grammar and lexer).
TEST(monitor_OnlineCoach, FreeformSayParsingWindowsAndVersions) {
    EXPECT_EQ(parseCoachSay("(say (freeform \"a b+c\"))", 128).kind, CoachSayKind::Freeform);
    EXPECT_EQ(parseCoachSay(" ( say ( freeform \"a b+c\" ) ) ", 128).text, "a b+c");
    EXPECT_EQ(parseCoachSay("(say (freeform \"abc\"))", 2).kind, CoachSayKind::Unparsable);  // too long
    EXPECT_EQ(parseCoachSay("(say (freeform \"a=b\"))", 128).kind, CoachSayKind::Unparsable);
    EXPECT_EQ(parseCoachSay("(say (freeform \"\"))", 128).kind, CoachSayKind::Unparsable);
    EXPECT_EQ(parseCoachSay("(say hello)", 128).kind, CoachSayKind::Unparsable);
    EXPECT_EQ(parseCoachSay("(say (info (6000 (true))))", 128).kind, CoachSayKind::OtherClang);
    using core::PlayMode;
    EXPECT_TRUE(freeformAllowed(PlayMode::FreeKick_L, 3, 0, 20, 5));
    EXPECT_FALSE(freeformAllowed(PlayMode::PlayOn, 25, 5, 20, 5));  // period 20: not yet
    EXPECT_TRUE(freeformAllowed(PlayMode::PlayOn, 26, 5, 20, 5));
    EXPECT_TRUE(freeformAllowed(PlayMode::PlayOn, 29, 5, 20, 5));
    EXPECT_FALSE(freeformAllowed(PlayMode::PlayOn, 30, 5, 20, 5));  // period 25: closed
    EXPECT_TRUE(freeformAllowed(PlayMode::PlayOn, 45, 5, 20, 5));   // period 40
    EXPECT_FALSE(hearsFreeform(0, 0));
    EXPECT_TRUE(hearsFreeform(7, 8));
    EXPECT_TRUE(hearsFreeform(8, 9));
    EXPECT_FALSE(hearsFreeform(9, 12));
}

}  // namespace
}  // namespace fuzzball::server
