// See client.hpp.
#include "agent/client.hpp"

#include <spdlog/spdlog.h>
#include <sys/resource.h>

#include <array>
#include <boost/asio.hpp>
#include <chrono>
#include <ctime>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "agent/log.hpp"

namespace fuzzball::agent {

namespace {

using boost::asio::ip::udp;
using Clock = std::chrono::steady_clock;
namespace msg = core::msg;

uint64_t cpuNs(clockid_t clock) {
    timespec ts{};
    clock_gettime(clock, &ts);
    return static_cast<uint64_t>(ts.tv_sec) * 1000000000ull + static_cast<uint64_t>(ts.tv_nsec);
}
uint64_t processCpuNs() { return cpuNs(CLOCK_PROCESS_CPUTIME_ID); }
// CPU time of decide, not wall time: on a loaded machine (22 players and the server on two
// cores) wall time mostly measures the scheduler.
uint64_t threadCpuNs() { return cpuNs(CLOCK_THREAD_CPUTIME_ID); }

class Session {
public:
    Session(const ClientOptions& opt, const BrainFactory& factory, ClientStats* stats)
        : opt_(opt), factory_(factory), stats_(stats), socket_(io_), silence_(io_),
          deadline_(io_), signals_(io_, SIGINT, SIGTERM), log_(logger("net")) {}

    ClientExit run() {
        // Armed before the handshake, which polls it: a signal during the init retries ends
        // the client at once.
        signals_.async_wait([this](boost::system::error_code ec, int sig) {
            if (ec) return;
            if (!brain_) {
                log_->info("signal {} before the init reply: leaving", sig);
                interrupted_ = true;
                return;
            }
            log_->info("signal {}: leaving the game", sig);
            finish(ShutdownReason::Signal);
        });
        if (!connect()) {
            if (interrupted_) return ClientExit::Finished;
            return setup_failed_ ? ClientExit::SetupFailed : ClientExit::NoServer;
        }
        io_.restart();
        last_heard_ = Clock::now();
        armSilence();
        receive();
        io_.run();
        if (stats_) fillTotals();
        return exit_;
    }

private:
    // ---- handshake ---------------------------------------------------------------------
    bool connect() {
        boost::system::error_code ec;
        udp::resolver resolver(io_);
        auto results = resolver.resolve(udp::v4(), opt_.host, std::to_string(opt_.port), ec);
        if (ec || results.empty()) {
            log_->error("cannot resolve server host '{}': {}", opt_.host, ec.message());
            return false;
        }
        server_ = *results.begin();
        socket_.open(udp::v4(), ec);
        if (!ec) socket_.bind(udp::endpoint(udp::v4(), 0), ec);
        if (ec) {
            log_->error("cannot open a UDP socket: {}", ec.message());
            return false;
        }
        socket_.non_blocking(true, ec);
        return handshake();
    }

    // The outcome of one wait for the init reply.
    enum class Wait { Connected, Failed, NoReply, ServerSpeaks };

    // Sends the init until a reply comes. An unanswered attempt doubles the next wait and
    // counts towards init_attempts; but when the server already sends us our cycle's messages
    // (it took us, its reply was lost), the init goes again after init_first_wait_ms and that
    // attempt does not count: only the whole schedule's time bounds it then.
    bool handshake() {
        const std::string init = initCommand(opt_);
        const int first_ms = std::max(1, opt_.init_first_wait_ms);
        const auto deadline = Clock::now() + std::chrono::milliseconds(scheduleMs(first_ms));
        int wait_ms = first_ms;
        int unanswered = 0;
        for (bool first = true;; first = false) {
            if (!first) {
                log_->info("no init reply from {}:{} within {} ms; sending init again ({}/{})",
                           opt_.host, opt_.port, wait_ms, unanswered + 1, opt_.init_attempts);
            }
            sendTo(init, server_);
            const Wait w = awaitInitReply(wait_ms);
            if (w == Wait::Connected) return true;
            if (w == Wait::Failed || interrupted_) return false;
            if (w == Wait::ServerSpeaks) {
                wait_ms = first_ms;
            } else {
                ++unanswered;
                wait_ms = nextWaitMs(wait_ms);
            }
            if (unanswered >= std::max(1, opt_.init_attempts) || Clock::now() >= deadline) break;
        }
        log_->error("no answer from a server at {}:{} (UDP) after {} attempts of init; is the "
                    "server running on that host and port?",
                    opt_.host, opt_.port, opt_.init_attempts);
        return false;
    }

    // The wait after an unanswered one: doubled, up to init_max_wait_ms.
    int nextWaitMs(int wait_ms) const {
        return std::min(2 * wait_ms, std::max(wait_ms, opt_.init_max_wait_ms));
    }
    // The time init_attempts unanswered attempts take.
    int scheduleMs(int first_ms) const {
        int total = 0;
        for (int a = 0, w = first_ms; a < std::max(1, opt_.init_attempts); ++a, w = nextWaitMs(w))
            total += w;
        return total;
    }

    // Waits up to wait_ms for the init reply; other server messages (they overtook the reply,
    // or the reply was lost) are kept for the brain.
    Wait awaitInitReply(int wait_ms) {
        bool spoke = false;
        const auto until = Clock::now() + std::chrono::milliseconds(wait_ms);
        while (Clock::now() < until) {
            io_.poll();
            if (interrupted_) return Wait::Failed;
            boost::system::error_code ec;
            udp::endpoint from;
            const size_t n = socket_.receive_from(boost::asio::buffer(buf_), from, 0, ec);
            if (ec == boost::asio::error::would_block || ec == boost::asio::error::try_again) {
                struct timespec ts{0, 2000000};
                nanosleep(&ts, nullptr);
                continue;
            }
            if (ec) continue;  // e.g. ICMP port unreachable: keep waiting until the timeout
            std::string_view text(buf_.data(), n);
            if (const size_t nul = text.find('\0'); nul != std::string_view::npos)
                text = text.substr(0, nul);
            auto parsed = core::parseServerMessage(text);
            if (!parsed) continue;
            if (const auto* reply = std::get_if<msg::InitReply>(&*parsed))
                return accept(*reply, *parsed, from) ? Wait::Connected : Wait::Failed;
            if (const auto* err = std::get_if<msg::ErrorReply>(&*parsed)) {
                refused(*err);
                return Wait::Failed;
            }
            spoke = true;
            if (early_.size() == 64) early_.erase(early_.begin());  // the newest matter
            early_.emplace_back(text);
        }
        return spoke ? Wait::ServerSpeaks : Wait::NoReply;
    }

    bool accept(const msg::InitReply& reply, const core::ServerMessage& parsed,
                const udp::endpoint& from) {
        peer_ = from;  // the server answers from this client's own port
        brain_ = factory_(reply);
        if (!brain_) {  // the factory said why; leave the game cleanly
            sendToPeer("(bye)");
            setup_failed_ = true;
            return false;
        }
        brain_->onMessage(parsed);
        for (const std::string& e : early_) {
            if (auto m = core::parseServerMessage(e)) brain_->onMessage(*m);
        }
        early_.clear();
        log_->info("{} connected to {}:{} as {} {}{}", opt_.team, opt_.host, opt_.port,
                   reply.side ? msg::sideText(*reply.side) : "?", reply.unum,
                   opt_.goalie ? " (goalie)" : "");
        if (reply.play_mode == core::PlayMode::TimeOver) time_over_ = true;
        writeReadyFile(reply);
        boost::system::error_code ec;
        socket_.non_blocking(false, ec);
        if (opt_.version < 18) sendToPeer("(synch_see)");
        for (const std::string& command : opt_.after_init) sendToPeer(command);
        return true;
    }

    void refused(const msg::ErrorReply& err) {
        if (err.reason == "only_init_allowed_on_init_port") {
            // A real rcssserver 19 does not repeat a lost init reply: the slot it gave us is
            // taken and we cannot learn its number. A new process (new address) gets a new
            // slot; scripts/start.sh retries.
            log_->error("the init reply from {}:{} was lost and this server does not repeat it "
                        "(only_init_allowed_on_init_port); start the player again",
                        opt_.host, opt_.port);
            return;
        }
        log_->error("the server at {}:{} refused (init): {}", opt_.host, opt_.port, err.reason);
    }

    void writeReadyFile(const msg::InitReply& reply) {
        if (opt_.ready_file.empty()) return;
        std::ofstream f(opt_.ready_file);
        f << (reply.side ? msg::sideText(*reply.side) : "?") << ' ' << reply.unum << '\n';
    }

    // ---- io ----------------------------------------------------------------------------
    void sendTo(const std::string& text, const udp::endpoint& to) {
        boost::system::error_code ec;
        socket_.send_to(boost::asio::buffer(text.c_str(), text.size() + 1), to, 0, ec);
        if (ec) log_->warn("send failed: {}", ec.message());
    }
    void sendToPeer(const std::string& text) { sendTo(text, peer_); }

    void receive() {
        socket_.async_receive_from(
            boost::asio::buffer(buf_), from_, [this](boost::system::error_code ec, size_t n) {
                if (done_) return;
                if (ec == boost::asio::error::operation_aborted) return;
                if (!ec) handle(std::string_view(buf_.data(), n));
                if (!done_) receive();
            });
    }

    // The silence timer is armed once and, when it fires, re-armed for the rest of the wait
    // after the last datagram: re-arming it for every datagram would cost a timerfd system
    // call each (a player gets 5-6 datagrams a cycle).
    void armSilence() { armSilenceUntil(Clock::now() + silenceWait()); }
    Clock::duration silenceWait() const {
        return std::chrono::seconds(std::max(1, opt_.server_wait_seconds));
    }
    void armSilenceUntil(Clock::time_point when) {
        silence_.expires_at(when);
        silence_.async_wait([this](boost::system::error_code ec) {
            if (ec || done_) return;
            const Clock::time_point quiet_until = last_heard_ + silenceWait();
            if (Clock::now() < quiet_until) {
                armSilenceUntil(quiet_until);
                return;
            }
            log_->error("the server at {}:{} has sent nothing for {} s (client.server_wait_seconds): "
                        "it has gone away; saving and leaving",
                        opt_.host, opt_.port, opt_.server_wait_seconds);
            exit_ = ClientExit::ServerSilent;
            finish(ShutdownReason::ServerSilent);
        });
    }

    // ---- the cycle loop ----------------------------------------------------------------
    void handle(std::string_view datagram) {
        last_heard_ = Clock::now();
        const size_t nul = datagram.find('\0');
        if (nul != std::string_view::npos) datagram = datagram.substr(0, nul);
        auto parsed = core::parseServerMessage(datagram);
        if (!parsed) {
            if (stats_) ++stats_->unparsable;
            log_->warn("unparsable message ({}): {:.80}", parsed.error().describe(), datagram);
            return;
        }
        const core::ServerMessage& m = *parsed;
        // A second init reply answers a repeated init whose first reply came late: we are
        // connected already.
        if (std::holds_alternative<msg::InitReply>(m)) return;
        if (const auto* e = std::get_if<msg::ErrorReply>(&m)) {
            if (stats_) ++stats_->errors;
            log_->warn("server error: {}", e->reason);
        } else if (const auto* w = std::get_if<msg::WarningReply>(&m)) {
            if (stats_) ++stats_->warnings;
            log_->warn("server warning: {}", w->reason);
        } else if (const auto* sp = std::get_if<msg::ServerParamMessage>(&m)) {
            synch_ = sp->params.synch_mode;
        } else if (const auto* h = std::get_if<msg::HearMessage>(&m)) {
            if (h->referee && h->referee->play_mode == core::PlayMode::TimeOver) time_over_ = true;
        }
        brain_->onMessage(m);

        if (std::holds_alternative<msg::ThinkMessage>(m)) {
            synch_ = true;
            deadline_.cancel();
            decideAndSend(true);
        } else if (!synch_) {
            if (const auto* sb = std::get_if<msg::SenseBodyMessage>(&m)) {
                pending_time_ = sb->time;
                deadline_.expires_after(std::chrono::milliseconds(opt_.see_wait_ms));
                deadline_.async_wait([this](boost::system::error_code ec) {
                    if (ec || done_ || !pending_time_) return;
                    decideAndSend(false);
                });
            } else if (opt_.decide_on_see_global && std::holds_alternative<msg::SeeGlobalMessage>(m)) {
                decideAndSend(false);
            } else if (const auto* see = std::get_if<msg::SeeMessage>(&m)) {
                if (pending_time_ && *pending_time_ == see->time) {
                    deadline_.cancel();
                    decideAndSend(false);
                }
            }
        }
        if (time_over_ && !done_) {
            log_->info("time over: leaving the game");
            finish(ShutdownReason::TimeOver);
        }
    }

    void decideAndSend(bool with_done) {
        pending_time_.reset();
        effector_.clear();
        // The CPU clocks are system calls (no vDSO): read only when measuring.
        const uint64_t t0 = stats_ ? threadCpuNs() : 0;
        if (!time_over_) brain_->decide(effector_);
        const uint64_t t1 = stats_ ? threadCpuNs() : 0;
        for (const std::string& alone : effector_.aloneDatagrams()) sendToPeer(alone);
        std::string out = effector_.datagram();
        if (with_done) out += "(done)";
        if (!out.empty()) sendToPeer(out);
        brain_->commandsSent(effector_.commands());
        if (stats_) {
            const uint64_t cpu = processCpuNs();
            ++stats_->cycles;
            stats_->decide_ns.push_back(static_cast<uint32_t>(t1 - t0));
            if (last_cpu_ns_) stats_->cycle_cpu_ns.push_back(static_cast<uint32_t>(cpu - last_cpu_ns_));
            last_cpu_ns_ = cpu;
        }
    }

    void finish(ShutdownReason reason) {
        if (done_) return;
        done_ = true;
        if (brain_) brain_->shutdown(reason);
        if (reason != ShutdownReason::ServerSilent) sendToPeer("(bye)");
        boost::system::error_code ec;
        silence_.cancel();
        deadline_.cancel();
        signals_.cancel(ec);
        socket_.close(ec);
        io_.stop();
    }

    void fillTotals() {
        rusage ru{};
        getrusage(RUSAGE_SELF, &ru);
        stats_->peak_rss_kb = ru.ru_maxrss;
        stats_->total_cpu_s = ru.ru_utime.tv_sec + ru.ru_utime.tv_usec * 1e-6 + ru.ru_stime.tv_sec +
                              ru.ru_stime.tv_usec * 1e-6;
    }

    const ClientOptions& opt_;
    const BrainFactory& factory_;
    bool setup_failed_ = false;
    bool interrupted_ = false;
    std::vector<std::string> early_;  // datagrams that arrived before the init reply
    ClientStats* stats_;
    boost::asio::io_context io_;
    udp::socket socket_;
    boost::asio::steady_timer silence_;
    boost::asio::steady_timer deadline_;
    boost::asio::signal_set signals_;
    std::shared_ptr<spdlog::logger> log_;
    udp::endpoint server_, peer_, from_;
    std::array<char, 8192> buf_{};
    std::unique_ptr<Brain> brain_;
    ActionEffector effector_;
    bool synch_ = false;
    bool time_over_ = false;
    bool done_ = false;
    std::optional<int> pending_time_;
    uint64_t last_cpu_ns_ = 0;
    Clock::time_point last_heard_ = Clock::now();
    ClientExit exit_ = ClientExit::Finished;
};

}  // namespace

std::string initCommand(const ClientOptions& o) {
    std::string s = "(init " + o.team + " (version " + std::to_string(o.version) + ")";
    if (o.goalie) s += " (goalie)";
    return s + ")";
}

std::string_view shutdownReasonName(ShutdownReason r) {
    switch (r) {
        case ShutdownReason::TimeOver: return "time_over";
        case ShutdownReason::Signal: return "signal";
        case ShutdownReason::ServerSilent: return "server_silent";
    }
    return "?";
}

ClientExit runClient(const ClientOptions& options, const BrainFactory& factory, ClientStats* stats) {
    Session s(options, factory, stats);
    return s.run();
}

}  // namespace fuzzball::agent
