// The command-slot rule (core::CommandSlots) on its own, and through the server: which
// commands of one cycle take effect together, as rcssserver 19 decides it.
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "core/commands/command_slots.hpp"
#include "server/simulation.hpp"
#include "server/timer/timer.hpp"
#include "tests/server/recording_outbox.hpp"

namespace fuzzball::server {
namespace {

using core::CommandSlots;
using core::SlotCommand;

// Commands sent in this order in one fresh cycle: which of them take effect.
std::string run(std::initializer_list<SlotCommand> cmds, bool body_locked = false) {
    CommandSlots s;
    s.newCycle(body_locked);
    std::string r;
    for (SlotCommand c : cmds) r += s.tryTake(c) ? '1' : '0';
    return r;
}

TEST(ServerCommandSlots, LegDashThenBodyCommandRunsOnlyTheLegDash) {
    EXPECT_EQ(run({SlotCommand::LeftLegDash, SlotCommand::Turn}), "10");
    EXPECT_EQ(run({SlotCommand::RightLegDash, SlotCommand::Dash}), "10");
    EXPECT_EQ(run({SlotCommand::LeftLegDash, SlotCommand::Kick}), "10");
    EXPECT_EQ(run({SlotCommand::LeftLegDash, SlotCommand::Tackle}), "10");
    EXPECT_EQ(run({SlotCommand::LeftLegDash, SlotCommand::Move}), "10");
}

TEST(ServerCommandSlots, BodyCommandThenLegDash) {
    // Dash, turn, tackle and move occupy the legs; kick and catch do not.
    EXPECT_EQ(run({SlotCommand::Turn, SlotCommand::LeftLegDash}), "10");
    EXPECT_EQ(run({SlotCommand::Dash, SlotCommand::RightLegDash}), "10");
    EXPECT_EQ(run({SlotCommand::Tackle, SlotCommand::LeftLegDash}), "10");
    EXPECT_EQ(run({SlotCommand::Move, SlotCommand::LeftLegDash}), "10");
    EXPECT_EQ(run({SlotCommand::Kick, SlotCommand::LeftLegDash, SlotCommand::RightLegDash}), "111");
    EXPECT_EQ(run({SlotCommand::Catch, SlotCommand::RightLegDash}), "11");
}

TEST(ServerCommandSlots, OneBodyCommandOneNeckTurnPerLeg) {
    EXPECT_EQ(run({SlotCommand::Dash, SlotCommand::Turn, SlotCommand::Kick}), "100");
    EXPECT_EQ(run({SlotCommand::Kick, SlotCommand::Catch, SlotCommand::LongKick}), "100");
    EXPECT_EQ(run({SlotCommand::Turn, SlotCommand::TurnNeck, SlotCommand::TurnNeck}), "110");
    EXPECT_EQ(run({SlotCommand::LeftLegDash, SlotCommand::LeftLegDash, SlotCommand::RightLegDash,
                   SlotCommand::RightLegDash}),
              "1010");
    EXPECT_EQ(run({SlotCommand::Free, SlotCommand::Free, SlotCommand::Turn, SlotCommand::Free}), "1111");
}

TEST(ServerCommandSlots, TackleOrFoulKeepsTheBodyButNotTheLegs) {
    EXPECT_EQ(run({SlotCommand::Dash, SlotCommand::Turn, SlotCommand::Kick, SlotCommand::Catch,
                   SlotCommand::Move, SlotCommand::Tackle},
                  true),
              "000000");
    EXPECT_EQ(run({SlotCommand::LeftLegDash, SlotCommand::RightLegDash, SlotCommand::TurnNeck}, true),
              "111");
    CommandSlots s;
    s.newCycle(false);
    s.lockBody();  // charged by a foul in the middle of the cycle
    EXPECT_FALSE(s.available(SlotCommand::Turn));
    EXPECT_TRUE(s.available(SlotCommand::LeftLegDash));
    s.newCycle(false);
    EXPECT_TRUE(s.available(SlotCommand::Turn));
}

TEST(ServerCommandSlots, AvailableDoesNotTake) {
    CommandSlots s;
    s.newCycle(false);
    EXPECT_TRUE(s.available(SlotCommand::Move));  // a refused move leaves the slots as they were
    EXPECT_TRUE(s.tryTake(SlotCommand::Turn));
    EXPECT_TRUE(s.bodyDone());
    EXPECT_TRUE(s.legBusy(true));
    EXPECT_TRUE(s.legBusy(false));
    EXPECT_FALSE(s.neckDone());
}

// ---- through the server ----

// One player of TeamA at (-10, 0) facing +x, the ball kickable beside it at (-10, 0.6),
// play_on, no noise.
class SlotsGame {
public:
    SlotsGame() {
        SimulationOptions o;
        o.write_logs = false;
        o.seed = 42;
        o.sp.synch_mode = true;
        o.sp.coach = true;
        o.sp.coach_w_referee = true;
        o.sp.player_rand = o.sp.ball_rand = o.sp.kick_rand = 0;
        o.pp.random_seed = 1;
        sim_ = std::make_unique<Simulation>(o, out_);
        EXPECT_TRUE(sim_->connectPlayer(1, "(init TeamA (version 19))"));
        EXPECT_TRUE(sim_->connectTrainer(2, "(init (version 19))"));
        sim_->receive(2, std::string("(change_mode play_on)(move (player TeamA 1) -10 0 0 0 0)"
                                     "(move (ball) -10 0.6)") + '\0');
    }
    void player(const std::string& text) { sim_->receive(1, text + '\0'); }
    void cycle() {
        SteppedTimer timer(*sim_);
        timer.cycle();
        out_.take(1);
        out_.take(2);
    }
    const Player& p() const { return sim_->world().players[0]; }

private:
    testing::Recorder out_;
    std::unique_ptr<Simulation> sim_;
};

// The player after one cycle of `commands` in a fresh game.
Player afterOneCycle(const std::string& commands) {
    SlotsGame g;
    g.player(commands);
    g.cycle();
    return g.p();
}

void expectSameBody(const Player& a, const Player& b) {
    EXPECT_DOUBLE_EQ(a.body.pos.x(), b.body.pos.x());
    EXPECT_DOUBLE_EQ(a.body.pos.y(), b.body.pos.y());
    EXPECT_DOUBLE_EQ(a.body.vel.x(), b.body.vel.x());
    EXPECT_DOUBLE_EQ(a.body.vel.y(), b.body.vel.y());
    EXPECT_DOUBLE_EQ(a.body.body, b.body.body);
    EXPECT_DOUBLE_EQ(a.body.stamina, b.body.stamina);
}

TEST(ServerCommandSlotsGame, LegDashThenTurnOnlyDashes) {
    const Player both = afterOneCycle("(dash (l 100 0))(turn 60)");
    expectSameBody(both, afterOneCycle("(dash (l 100 0))"));
    EXPECT_GT(both.body.vel.norm(), 0.0);
    EXPECT_EQ(both.count.turn, 0);
    EXPECT_EQ(both.count.dash, 1);
}

TEST(ServerCommandSlotsGame, TurnThenLegDashOnlyTurns) {
    const Player both = afterOneCycle("(turn 60)(dash (l 100 0) (r 100 0))");
    expectSameBody(both, afterOneCycle("(turn 60)"));
    EXPECT_NEAR(both.body.body, core::deg2rad(60.0), 1e-9);
    EXPECT_EQ(both.count.dash, 0);
}

TEST(ServerCommandSlotsGame, KickThenLegDashDoesBoth) {
    const Player both = afterOneCycle("(kick 100 90)(dash (r 100 0))");
    EXPECT_EQ(both.count.kick, 1);
    EXPECT_EQ(both.count.dash, 1);
    expectSameBody(both, afterOneCycle("(dash (r 100 0))"));
}

TEST(ServerCommandSlotsGame, LegsInSeparateCommands) {
    const Player legs = afterOneCycle("(dash (l 100 0))(dash (r 100 0))(dash (l 100 0))");
    expectSameBody(legs, afterOneCycle("(dash 100)"));
    EXPECT_EQ(legs.count.dash, 1);
}

TEST(ServerCommandSlotsGame, LegDashDuringATackle) {
    SlotsGame g;
    g.player("(tackle 0)");
    g.cycle();
    const double decay = g.p().body.type->player_decay;
    const double v0 = g.p().body.vel.x();
    g.player("(dash 100)(turn 90)");  // frozen by the tackle
    g.cycle();
    EXPECT_NEAR(g.p().body.vel.x(), v0 * decay, 1e-12);
    EXPECT_NEAR(g.p().body.body, 0.0, 1e-12);
    g.player("(dash (l 100 0) (r 100 0))");  // the legs are free again every cycle
    g.cycle();
    EXPECT_GT(g.p().body.vel.x(), v0 * decay * decay + 0.1);
}

TEST(ServerCommandSlotsGame, FieldPlayerCatchTakesTheBodySlot) {
    const Player p = afterOneCycle("(catch 0)(dash 100)");
    EXPECT_DOUBLE_EQ(p.body.vel.norm(), 0.0);
    EXPECT_EQ(p.count.dash, 0);
}

}  // namespace
}  // namespace fuzzball::server
