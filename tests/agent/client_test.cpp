// The player client runtime (agent/client.cpp) against a fake server on loopback UDP: the
// init handshake through the per-client port, one decision per (think) answered with
// (done), (error ...) and (warning ...) replies counted and never fatal, time_over ending
// the client with (bye) and Brain::shutdown; in real-time mode the sense_body -> see wait.
#include <gtest/gtest.h>
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <future>
#include <thread>
#include <optional>
#include <string>
#include <vector>

#include "agent/client.hpp"

namespace fuzzball::agent {
namespace {

// A UDP socket on 127.0.0.1 with an ephemeral port and a receive timeout.
class UdpSocket {
public:
    UdpSocket() {
        fd_ = socket(AF_INET, SOCK_DGRAM, 0);
        sockaddr_in a{};
        a.sin_family = AF_INET;
        a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        a.sin_port = 0;
        ok_ = fd_ >= 0 && bind(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
        socklen_t len = sizeof a;
        ok_ = ok_ && getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len) == 0;
        port_ = ntohs(a.sin_port);
        timeval tv{5, 0};
        setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
    }
    ~UdpSocket() {
        if (fd_ >= 0) close(fd_);
    }
    bool ok() const { return ok_; }
    int port() const { return port_; }
    // The next datagram (and who sent it), or nothing after the timeout.
    std::optional<std::string> receive(sockaddr_in* from) {
        char buf[8192];
        socklen_t len = sizeof *from;
        const ssize_t n = recvfrom(fd_, buf, sizeof buf, 0, reinterpret_cast<sockaddr*>(from), &len);
        if (n < 0) return std::nullopt;
        return std::string(buf, static_cast<size_t>(n));
    }
    void send(const std::string& m, const sockaddr_in& to) {
        const std::string d = m + std::string(1, '\0');
        sendto(fd_, d.data(), d.size(), 0, reinterpret_cast<const sockaddr*>(&to), sizeof to);
    }

private:
    int fd_ = -1;
    int port_ = 0;
    bool ok_ = false;
};

// Counts what the runtime hands it; turns once per decision.
struct StubBrain : Brain {
    int* messages;
    int* decisions;
    std::optional<ShutdownReason>* reason;
    void onMessage(const core::ServerMessage&) override { ++*messages; }
    void decide(ActionEffector& out) override {
        ++*decisions;
        out.setBody(core::cmd::Turn{10.0});
    }
    void commandsSent(const std::vector<core::PlayerCommand>&) override {}
    void shutdown(ShutdownReason r) override { *reason = r; }
};

// What the stub brains of one client counted, and the factory that makes them.
struct Tally {
    int messages = 0;
    int decisions = 0;
    int unum = 0;  // from the init reply
    std::optional<ShutdownReason> reason;
};
BrainFactory stubs(Tally& t) {
    return [&t](const core::msg::InitReply& init) {
        t.unum = init.unum;
        auto b = std::make_unique<StubBrain>();
        b->messages = &t.messages;
        b->decisions = &t.decisions;
        b->reason = &t.reason;
        return b;
    };
}

bool endsWith(const std::string& s, const std::string& tail) {
    std::string t = s;
    while (!t.empty() && t.back() == '\0') t.pop_back();
    return t.size() >= tail.size() && t.compare(t.size() - tail.size(), tail.size(), tail) == 0;
}

TEST(AgentClient, ErrorAndWarningRepliesAreNotFatal) {
    UdpSocket init_port, peer;  // the server's init port and its port for this client
    ASSERT_TRUE(init_port.ok() && peer.ok());
    // The fake server: what it received from the client after the init, in order.
    auto server = std::async(std::launch::async, [&]() {
        std::vector<std::string> got;
        sockaddr_in client{};
        const auto init = init_port.receive(&client);
        if (!init || init->rfind("(init ", 0) != 0) return got;
        peer.send("(init l 2 before_kick_off)", client);
        const std::vector<std::string> script = {
            "(think)",
            "(error unknown_command)",
            "(think)",
            "(warning message_not_null_terminated)",
            "(think)",
            "(error illegal_command_form)",
            "(warning no_such_team_or_already_have_coach)",
            "(think)",
        };
        for (const auto& m : script) {
            peer.send(m, client);
            if (m != "(think)") continue;
            sockaddr_in from{};
            const auto reply = peer.receive(&from);
            got.push_back(reply.value_or("<nothing>"));
        }
        peer.send("(hear 0 referee time_over)", client);
        sockaddr_in from{};
        got.push_back(peer.receive(&from).value_or("<nothing>"));
        return got;
    });

    ClientOptions o;
    o.port = init_port.port();
    o.server_wait_seconds = 3;
    Tally t;
    ClientStats stats;
    const ClientExit exit = runClient(
        o,
        stubs(t),
        &stats);
    const std::vector<std::string> got = server.get();

    EXPECT_EQ(exit, ClientExit::Finished);
    ASSERT_EQ(got.size(), 5u);
    for (size_t i = 0; i < 4; ++i)
        EXPECT_TRUE(endsWith(got[i], "(turn 10)(done)")) << "answer to think " << i << ": " << got[i];
    EXPECT_TRUE(endsWith(got[4], "(bye)")) << got[4];
    EXPECT_EQ(t.decisions, 4);
    EXPECT_EQ(stats.errors, 2);
    EXPECT_EQ(stats.warnings, 2);
    // Every message reached the brain: the init reply, 4 thinks, 4 replies, the hear.
    EXPECT_EQ(t.messages, 10);
    ASSERT_TRUE(t.reason);
    EXPECT_EQ(*t.reason, ShutdownReason::TimeOver);
}

// Nobody answers the init (a socket that reads and never replies): the client sends its
// init init_attempts times, never builds a brain, and ends with NoServer (the player
// program's exit status 1, agent_exit_status).
TEST(AgentClient, NoServerListeningEndsWithNoServer) {
    UdpSocket deaf;
    ASSERT_TRUE(deaf.ok());
    ClientOptions o;
    o.port = deaf.port();
    o.init_attempts = 3;
    o.init_first_wait_ms = 50;
    o.init_max_wait_ms = 100;
    bool brain_built = false;
    const ClientExit exit = runClient(o, [&](const core::msg::InitReply&) {
        brain_built = true;
        return std::unique_ptr<Brain>();
    });
    EXPECT_EQ(exit, ClientExit::NoServer);
    EXPECT_EQ(static_cast<int>(exit), 1);
    EXPECT_FALSE(brain_built);
    int inits = 0;
    sockaddr_in from{};
    while (auto m = deaf.receive(&from)) {
        if (m->rfind("(init ", 0) == 0) ++inits;
        if (inits == 3) break;
    }
    EXPECT_EQ(inits, 3);
}

// The server took the client but its init replies are lost: it sends the client's cycle
// messages (here a referee hear) from its per-client port and answers only the 6th init. Three
// unanswered attempts would end the client; since the server speaks to it, the init goes
// again every init_first_wait_ms and does not count, and the client connects, with the
// messages that came before the reply handed to the brain.
TEST(AgentClient, AServerThatAlreadySpeaksToUsGetsTheInitUntilItsReplyComes) {
    UdpSocket init_port, peer;
    ASSERT_TRUE(init_port.ok() && peer.ok());
    auto server = std::async(std::launch::async, [&]() {
        sockaddr_in client{};
        int inits = 0;
        while (auto m = init_port.receive(&client)) {
            if (m->rfind("(init ", 0) != 0) continue;
            if (++inits == 6) break;
            peer.send("(hear " + std::to_string(inits) + " referee before_kick_off)", client);
        }
        if (inits == 6) peer.send("(init l 4 before_kick_off)", client);
        // The connected client's first datagram (its answer to the time_over below) ends it.
        peer.send("(hear 7 referee time_over)", client);
        return inits;
    });
    ClientOptions o;
    o.port = init_port.port();
    o.init_attempts = 3;
    o.init_first_wait_ms = 50;
    o.init_max_wait_ms = 1000;  // 3 unanswered attempts: 50 + 100 + 200 = 350 ms
    Tally t;
    const ClientExit exit = runClient(o, stubs(t));
    EXPECT_EQ(server.get(), 6);
    EXPECT_EQ(exit, ClientExit::Finished);
    EXPECT_EQ(t.unum, 4);
    // The init reply, the five hears before it, the time_over.
    EXPECT_EQ(t.messages, 7);
}

// The server answers the init, then falls silent: after server_wait_seconds the client
// shuts the brain down (ServerSilent) and ends with ServerSilent (exit status 2).
TEST(AgentClient, SilentServerEndsWithServerSilent) {
    UdpSocket init_port, peer;
    ASSERT_TRUE(init_port.ok() && peer.ok());
    auto server = std::async(std::launch::async, [&]() {
        sockaddr_in client{};
        const auto init = init_port.receive(&client);
        if (init && init->rfind("(init ", 0) == 0) peer.send("(init l 3 before_kick_off)", client);
    });
    ClientOptions o;
    o.port = init_port.port();
    o.server_wait_seconds = 1;
    Tally t;
    const ClientExit exit = runClient(o, stubs(t));
    server.get();
    EXPECT_EQ(exit, ClientExit::ServerSilent);
    EXPECT_EQ(static_cast<int>(exit), 2);
    ASSERT_TRUE(t.reason);
    EXPECT_EQ(*t.reason, ShutdownReason::ServerSilent);
    EXPECT_EQ(t.decisions, 0);
}

// A server that keeps talking is not silent, however long the game: with
// server_wait_seconds 1 it sends a hear every 200 ms for 2.4 s, then time_over. The client
// stays (its silence timer, armed once, finds the last datagram recent each time it fires)
// and ends with the time over, having handed the brain every message.
TEST(AgentClient, AServerThatKeepsTalkingIsNotSilent) {
    UdpSocket init_port, peer;
    ASSERT_TRUE(init_port.ok() && peer.ok());
    auto server = std::async(std::launch::async, [&]() {
        sockaddr_in client{};
        const auto init = init_port.receive(&client);
        if (!init || init->rfind("(init ", 0) != 0) return;
        peer.send("(init l 3 before_kick_off)", client);
        for (int i = 1; i <= 12; ++i) {
            std::this_thread::sleep_for(std::chrono::milliseconds(200));
            peer.send("(hear " + std::to_string(i) + " referee before_kick_off)", client);
        }
        peer.send("(hear 13 referee time_over)", client);
    });
    ClientOptions o;
    o.port = init_port.port();
    o.server_wait_seconds = 1;
    Tally t;
    const auto t0 = std::chrono::steady_clock::now();
    const ClientExit exit = runClient(o, stubs(t));
    server.get();
    EXPECT_EQ(exit, ClientExit::Finished);
    ASSERT_TRUE(t.reason);
    EXPECT_EQ(*t.reason, ShutdownReason::TimeOver);
    EXPECT_EQ(t.messages, 14);  // the init reply, 12 hears, the time_over
    EXPECT_GE(std::chrono::steady_clock::now() - t0, std::chrono::milliseconds(2400));
}

// A sense_body of cycle `time` (the fields the parser wants).
std::string senseBody(int time) {
    return "(sense_body " + std::to_string(time) +
           " (view_mode high normal) (stamina 8000 1 130600) (speed 0 0) (head_angle 0) (kick 0) "
           "(dash 0) (turn 0) (say 0) (turn_neck 0) (catch 0) (move 0) (change_view 0) "
           "(change_focus 0) (arm (movable 0) (expires 0) (target 0 0) (count 0)) (focus (target "
           "none) (count 0)) (tackle (expires 0) (count 0)) (collision none) (foul (charged 0) "
           "(card none)) (focus_point 0 0))";
}
std::string see(int time) { return "(see " + std::to_string(time) + " ((b) 10 0 0 0))"; }

// Notes the sense_body and see messages it got ("sb3", "see2"); at each decision, what it
// had got by then.
struct CycleBrain : Brain {
    std::vector<std::string> got;
    std::vector<std::vector<std::string>>* decisions;
    void onMessage(const core::ServerMessage& m) override {
        if (const auto* sb = std::get_if<core::msg::SenseBodyMessage>(&m)) got.push_back("sb" + std::to_string(sb->time));
        if (const auto* s = std::get_if<core::msg::SeeMessage>(&m)) got.push_back("see" + std::to_string(s->time));
    }
    void decide(ActionEffector& out) override {
        decisions->push_back(got);
        out.setBody(core::cmd::Turn{10.0});
    }
    void commandsSent(const std::vector<core::PlayerCommand>&) override {}
    void shutdown(ShutdownReason) override {}
};

// Real-time mode (no (think), no synch_mode): a sense_body opens the cycle; the client decides
// when that cycle's see arrives, or see_wait_ms after the sense_body without it; once a cycle,
// and a see of another cycle is no trigger. Datagrams sent back to back decide the order:
// a cycle whose next sense_body comes before its see or its deadline gets no decision.
TEST(AgentClient, RealTimeDecidesOnTheCyclesSeeOrAfterTheSeeWait) {
    using Clock = std::chrono::steady_clock;
    UdpSocket init_port, peer;
    ASSERT_TRUE(init_port.ok() && peer.ok());
    constexpr int kSeeWaitMs = 90;
    struct Replies {
        std::vector<std::string> text;
        Clock::duration after_sb2{};  // from sending sense_body 2 to the reply of cycle 2
    };
    auto server = std::async(std::launch::async, [&]() {
        Replies r;
        sockaddr_in client{}, from{};
        const auto init = init_port.receive(&client);
        if (!init || init->rfind("(init ", 0) != 0) return r;
        peer.send("(init l 2 play_on)", client);
        // Cycle 1 with its see (decided at once), cycle 2 without one.
        peer.send(senseBody(1), client);
        peer.send(see(1), client);
        peer.send(senseBody(2), client);
        const auto sb2 = Clock::now();
        r.text.push_back(peer.receive(&from).value_or("<nothing>"));
        r.text.push_back(peer.receive(&from).value_or("<nothing>"));
        r.after_sb2 = Clock::now() - sb2;
        // Cycle 2's see, too late: no second decision. Cycle 3 with a stale see, cut short
        // by cycle 4, which gets no see.
        std::this_thread::sleep_for(std::chrono::milliseconds(300));
        peer.send(see(2), client);
        peer.send(senseBody(3), client);
        peer.send(see(2), client);
        peer.send(senseBody(4), client);
        r.text.push_back(peer.receive(&from).value_or("<nothing>"));
        std::this_thread::sleep_for(std::chrono::milliseconds(300));
        peer.send("(hear 4 referee time_over)", client);
        r.text.push_back(peer.receive(&from).value_or("<nothing>"));
        return r;
    });
    ClientOptions o;
    o.port = init_port.port();
    o.server_wait_seconds = 3;
    o.see_wait_ms = kSeeWaitMs;
    std::vector<std::vector<std::string>> decisions;
    const ClientExit exit = runClient(o, [&](const core::msg::InitReply&) {
        auto b = std::make_unique<CycleBrain>();
        b->decisions = &decisions;
        return b;
    });
    const Replies r = server.get();
    EXPECT_EQ(exit, ClientExit::Finished);
    ASSERT_EQ(r.text.size(), 4u);
    for (size_t i = 0; i < 3; ++i) EXPECT_TRUE(endsWith(r.text[i], "(turn 10)")) << i << ": " << r.text[i];
    EXPECT_TRUE(endsWith(r.text[3], "(bye)")) << r.text[3];
    EXPECT_GE(r.after_sb2, std::chrono::milliseconds(kSeeWaitMs));
    const std::vector<std::vector<std::string>> expected = {
        {"sb1", "see1"},                                    // the see of the cycle
        {"sb1", "see1", "sb2"},                             // see_wait_ms without a see
        {"sb1", "see1", "sb2", "see2", "sb3", "see2", "sb4"},  // the same, after a stale see
    };
    EXPECT_EQ(decisions, expected);
}

}  // namespace
}  // namespace fuzzball::agent
