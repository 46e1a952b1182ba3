// The player client runtime (agent/client.cpp) at protocols 15-19 against the real server
// code over loopback UDP: fuzzball-server's Simulation behind its UdpServer, stepped by the
// synch timer in a thread of the test, a one-team game of 30 cycles in auto mode. The client
// connects, gets its init reply, sense_body and see messages at its protocol, plays to time
// over and leaves; below protocol 18 it asks for (synch_see) (the server answers
// (ok synch_see) and sends sees once a cycle), from 18 on the server sets it at the init.
#include <gtest/gtest.h>

#include <boost/asio.hpp>
#include <memory>
#include <string>
#include <thread>
#include <variant>

#include "agent/client.hpp"
#include "server/net/udp_server.hpp"
#include "server/simulation.hpp"
#include "server/timer/timer.hpp"

namespace fuzzball::agent {
namespace {

namespace msg = core::msg;

// What the client hands its brain, counted by kind.
struct Received {
    int inits = 0;
    int sense_bodies = 0;
    int sees = 0;
    int ok_synch_see = 0;
    int decisions = 0;
    std::optional<ShutdownReason> shutdown;
};

class CountingBrain : public Brain {
  public:
    explicit CountingBrain(Received& r) : r_(r) {}
    void onMessage(const core::ServerMessage& m) override {
        if (std::holds_alternative<msg::InitReply>(m)) ++r_.inits;
        if (std::holds_alternative<msg::SenseBodyMessage>(m)) ++r_.sense_bodies;
        if (std::holds_alternative<msg::SeeMessage>(m)) ++r_.sees;
        if (const auto* ok = std::get_if<msg::OkReply>(&m); ok && ok->command == "synch_see")
            ++r_.ok_synch_see;
    }
    void decide(ActionEffector& out) override {
        ++r_.decisions;
        out.setBody(core::cmd::Turn{10.0});
    }
    void commandsSent(const std::vector<core::PlayerCommand>&) override {}
    void shutdown(ShutdownReason reason) override { r_.shutdown = reason; }

  private:
    Received& r_;
};

struct ProtocolRun {
    ClientExit exit = ClientExit::NoServer;
    Received got;
    bool server_synch_see = false;  // the server's flag for the player at the end
    double server_version = 0.0;
};

// One game on a fresh in-process server: auto mode kicks off after 5 cycles, one half of 30
// cycles, then time_up_without_a_team (there is only one team).
ProtocolRun playAtProtocol(int version) {
    server::SimulationOptions o;
    o.write_logs = false;
    o.seed = 5;
    o.sp.synch_mode = true;
    o.sp.auto_mode = true;
    o.sp.connect_wait = 5;
    o.sp.half_time = 3;
    o.sp.nr_normal_halfs = 1;
    o.sp.nr_extra_halfs = 0;
    o.sp.penalty_shoot_outs = false;
    o.sp.game_over_wait = 5;
    boost::asio::io_context io;
    server::UdpServer net(io, "127.0.0.1", 0, 0, 0);
    server::Simulation sim(o, net);
    net.attach(&sim);
    net.start();
    server::SynchTimer timer(io, sim);
    std::thread server_thread([&] { timer.run(); });

    ClientOptions opt;
    opt.port = net.playerPort();
    opt.team = "Proto" + std::to_string(version);
    opt.version = version;
    opt.server_wait_seconds = 5;
    ProtocolRun run;
    run.exit = runClient(
        opt, [&](const msg::InitReply&) { return std::make_unique<CountingBrain>(run.got); });
    timer.stop();
    server_thread.join();
    const server::Player& p = sim.world().players[0];
    run.server_synch_see = p.synch_see;
    run.server_version = p.version;
    return run;
}

class ClientAtProtocol : public ::testing::TestWithParam<int> {};

TEST_P(ClientAtProtocol, ConnectsPlaysAndLeavesAtTimeOver) {
    const int version = GetParam();
    const ProtocolRun run = playAtProtocol(version);
    EXPECT_EQ(run.exit, ClientExit::Finished);
    ASSERT_TRUE(run.got.shutdown);
    EXPECT_EQ(*run.got.shutdown, ShutdownReason::TimeOver);
    EXPECT_EQ(run.server_version, version);
    EXPECT_EQ(run.got.inits, 1);
    EXPECT_GE(run.got.sense_bodies, 30);  // 33 cycles from the init to time over
    EXPECT_GE(run.got.decisions, 30);
    EXPECT_GE(run.got.sees, 14);  // every 2nd cycle at the normal view width
    // Once, whoever switched it on: the server at the init (18+) or the client's request.
    EXPECT_EQ(run.got.ok_synch_see, 1);
    EXPECT_TRUE(run.server_synch_see);
}

INSTANTIATE_TEST_SUITE_P(AgentClient, ClientAtProtocol, ::testing::Values(15, 16, 17, 18, 19));

}  // namespace
}  // namespace fuzzball::agent
