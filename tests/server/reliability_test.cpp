// Hostile traffic over real UDP sockets against an in-process server (synch mode): oversize
// datagrams, binary garbage, unterminated and absurd commands, a flood, commands for another
// player, trainer commands on the player port. Afterwards a well-behaved client must still
// get its sensors every cycle and its dash must move it. A player whose init reply was lost
// sends its init again and gets the same reply (and the parameters) again.
#include <gtest/gtest.h>

#include <boost/asio.hpp>
#include <chrono>
#include <optional>
#include <random>
#include <thread>

#include "core/sexp.hpp"
#include "server/net/udp_server.hpp"
#include "server/simulation.hpp"
#include "server/timer/timer.hpp"

namespace fuzzball::server {
namespace {

namespace asio = boost::asio;
using asio::ip::udp;
using Clock = std::chrono::steady_clock;

class TestClient {
public:
    TestClient(asio::io_context& io, int port) : socket_(io, udp::endpoint(udp::v4(), 0)) {
        dest_ = udp::endpoint(asio::ip::make_address("127.0.0.1"), static_cast<unsigned short>(port));
        socket_.non_blocking(true);
    }
    void send(const std::string& text, bool nul = true) {
        std::string d = text;
        if (nul) d.push_back('\0');
        boost::system::error_code ec;
        socket_.send_to(asio::buffer(d), dest_, 0, ec);
    }
    void sendTo(const std::string& text, const udp::endpoint& to) {
        std::string d = text + '\0';
        boost::system::error_code ec;
        socket_.send_to(asio::buffer(d), to, 0, ec);
    }
    // Next datagram within the timeout; after an init reply, later sends go to its port.
    std::optional<std::string> receive(std::chrono::milliseconds timeout = std::chrono::milliseconds(3000)) {
        const auto end = Clock::now() + timeout;
        std::vector<char> buf(65536);
        while (Clock::now() < end) {
            udp::endpoint from;
            boost::system::error_code ec;
            const size_t n = socket_.receive_from(asio::buffer(buf), from, 0, ec);
            if (!ec) {
                std::string s(buf.data(), n);
                if (!s.empty() && s.back() == '\0') s.pop_back();
                if (s.rfind("(init ", 0) == 0 || s.rfind("(reconnect ", 0) == 0) dest_ = from;
                return s;
            }
            std::this_thread::sleep_for(std::chrono::microseconds(200));
        }
        return std::nullopt;
    }
    // Receives until a message starting with `prefix`.
    std::optional<std::string> waitFor(const std::string& prefix,
                                       std::chrono::milliseconds timeout = std::chrono::milliseconds(5000)) {
        const auto end = Clock::now() + timeout;
        while (Clock::now() < end) {
            auto m = receive(std::chrono::duration_cast<std::chrono::milliseconds>(end - Clock::now()));
            if (m && m->rfind(prefix, 0) == 0) return m;
        }
        return std::nullopt;
    }
    const udp::endpoint& dest() const { return dest_; }

private:
    udp::socket socket_;
    udp::endpoint dest_;
};

double fullstateX(const std::string& fs) {
    auto doc = core::SexpDocument::parse(fs);
    if (!doc) return 1e9;
    for (const core::Sexp& e : doc->roots()[0]) {
        if (e.isList() && e.size() > 1 && e[0].isList() && e[0].head() == "p") return *e[1].toDouble();
    }
    return 1e9;
}

TEST(ServerReliability, HostileTrafficDoesNotDisturbAWellBehavedClient) {
    SimulationOptions o;
    o.write_logs = false;
    o.seed = 3;
    o.sp.synch_mode = true;
    o.sp.coach = true;
    o.sp.coach_w_referee = true;
    o.sp.fullstate_l = true;
    o.sp.player_rand = 0;
    asio::io_context io;
    UdpServer net(io, "127.0.0.1", 0, 0, 0);
    Simulation sim(o, net);
    net.attach(&sim);
    net.start();
    SynchTimer timer(io, sim);
    std::thread server([&] { timer.run(); });

    asio::io_context cio;
    TestClient good(cio, net.playerPort()), bad(cio, net.playerPort()), trainer(cio, net.trainerPort());
    good.send("(init Good (version 19))");
    ASSERT_EQ(good.waitFor("(init ").value_or(""), "(init l 1 before_kick_off)");
    bad.send("(init Bad (version 19))");
    ASSERT_EQ(bad.waitFor("(init ").value_or(""), "(init r 1 before_kick_off)");
    trainer.send("(init (version 19))");
    ASSERT_TRUE(trainer.waitFor("(init ok)"));
    trainer.send("(change_mode play_on)");
    ASSERT_TRUE(trainer.waitFor("(ok change_mode)"));

    // The attack, on the bad client's own socket ...
    bad.send(std::string(9000, 'x'), false);
    bad.send(std::string(8192, '('), false);
    bad.send("(dash " + std::string(8180, '9') + ")");
    std::mt19937 rng(9);
    std::uniform_int_distribution<int> byte(0, 255);
    for (int i = 0; i < 200; ++i) {
        std::string g(1 + i * 7 % 500, '\0');
        for (char& c : g) c = static_cast<char>(byte(rng));
        bad.send(g, i % 2 == 0);
    }
    for (const char* s : {"(dash 100", "(dash 1e999)", "(dash nan)", "(turn -inf)", "(kick 1e308 1e308)",
                          "(move 1e300 -1e300)", "(change_focus 1e308 1e308)", "(pointto 1e308 nan)",
                          "(((((((((((((((((((((((((((", "))))", "(say \"", "(move (player Good 1) 50 0)",
                          "(change_mode play_on)", "(start)", "(init Good (version 19))"})
        bad.send(s);
    for (int i = 0; i < 20000; ++i) bad.send(i % 2 ? "(turn 10)" : "(dash 100 90)");
    // ... to the good client's socket from the bad client's address (commands for another player)
    for (int i = 0; i < 50; ++i) bad.sendTo("(move -50 0)(turn 180)(bye)", good.dest());
    // ... and trainer commands on the player (init) port from a new address
    TestClient intruder(cio, net.playerPort());
    intruder.send("(change_mode goal_l)");
    EXPECT_EQ(intruder.receive().value_or(""), "(error unknown_command)");
    intruder.send("(move (ball) 0 0)");
    EXPECT_EQ(intruder.receive().value_or(""), "(error unknown_command)");
    bad.send("(bye)");

    // The well-behaved client plays on: sense_body and fullstate every cycle, dash moves it.
    std::optional<double> x0;
    double x_last = 0;
    int cycles = 0;
    const auto end = Clock::now() + std::chrono::seconds(20);
    while (cycles < 15 && Clock::now() < end) {
        auto m = good.receive();
        ASSERT_TRUE(m) << "no message for the good client";
        if (m->rfind("(fullstate ", 0) == 0) {
            x_last = fullstateX(*m);
            if (!x0) x0 = x_last;
        }
        if (*m == "(think)") {
            ++cycles;
            good.send("(dash 100)(done)");
        }
    }
    timer.stop();
    server.join();
    EXPECT_EQ(cycles, 15);
    ASSERT_TRUE(x0);
    EXPECT_GT(x_last - *x0, 3.0);  // ~0.6 m per cycle at full speed after acceleration
    EXPECT_GT(net.stats().oversize, 0);
    EXPECT_GT(net.stats().foreign, 0);
    EXPECT_TRUE(sim.world().players[0].enabled);
    EXPECT_EQ(sim.world().mode, core::PlayMode::PlayOn);
}

// The init reply can be lost on the way: the client's second (init ...) from the same
// address is answered with the same reply from the client's own port, plus the parameter
// burst, and no second player appears. Other datagrams on the init port from that address,
// or an init for another team, still get rcssserver's error.
TEST(ServerReliability, RepeatedInitGetsTheReplyAgain) {
    SimulationOptions o;
    o.write_logs = false;
    o.sp.synch_mode = true;
    asio::io_context io;
    UdpServer net(io, "127.0.0.1", 0, 0, 0);
    Simulation sim(o, net);
    net.attach(&sim);
    net.start();
    SynchTimer timer(io, sim);
    std::thread server([&] { timer.run(); });

    asio::io_context cio;
    TestClient a(cio, net.playerPort());
    const udp::endpoint init_port(asio::ip::make_address("127.0.0.1"),
                                  static_cast<unsigned short>(net.playerPort()));
    a.send("(init Lossy (version 19) (goalie))");
    ASSERT_EQ(a.waitFor("(init ").value_or(""), "(init l 1 before_kick_off)");
    const udp::endpoint own = a.dest();
    ASSERT_NE(own.port(), init_port.port());
    a.sendTo("(init Lossy (version 19) (goalie))", init_port);
    EXPECT_EQ(a.waitFor("(init ").value_or(""), "(init l 1 before_kick_off)");
    EXPECT_EQ(a.dest(), own) << "the repeated reply must come from the client's own port";
    EXPECT_TRUE(a.waitFor("(server_param "));
    a.sendTo("(dash 100)", init_port);
    EXPECT_EQ(a.waitFor("(error ").value_or(""), "(error only_init_allowed_on_init_port)");
    a.sendTo("(init Other (version 19))", init_port);
    EXPECT_EQ(a.waitFor("(error ").value_or(""), "(error only_init_allowed_on_init_port)");
    timer.stop();
    server.join();
    EXPECT_EQ(sim.connectedPlayers(), 1);
}

}  // namespace
}  // namespace fuzzball::server
