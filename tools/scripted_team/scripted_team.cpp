// See scripted_team.hpp.
#include "tools/scripted_team/scripted_team.hpp"

#include <spdlog/spdlog.h>

#include <array>
#include <boost/asio.hpp>
#include <chrono>
#include <functional>
#include <memory>
#include <thread>
#include <vector>

#include "tools/scripted_team/scripted_player.hpp"

namespace fuzzball::tools {

namespace {

using boost::asio::ip::udp;
namespace msg = core::msg;

class Connection {
public:
    Connection(boost::asio::io_context& io, udp::endpoint server, const ScriptedTeamOptions& opt,
               bool goalie)
        : socket_(io, udp::endpoint(udp::v4(), 0)), server_(server), opt_(opt), goalie_(goalie) {}

    // Sends (init ...) and blocks until the reply: unums are handed out in connection order.
    bool connect() {
        std::string init = "(init " + opt_.team + " (version " + std::to_string(opt_.version) + ")";
        if (goalie_) init += " (goalie)";
        init += ")";
        send(init, server_);
        socket_.non_blocking(true);
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
        while (std::chrono::steady_clock::now() < deadline) {
            boost::system::error_code ec;
            udp::endpoint from;
            const size_t n = socket_.receive_from(boost::asio::buffer(buf_), from, 0, ec);
            if (ec == boost::asio::error::would_block) {
                std::this_thread::sleep_for(std::chrono::milliseconds(2));
                continue;
            }
            if (ec) break;
            auto parsed = core::parseServerMessage(std::string_view(buf_.data(), n));
            if (!parsed) continue;
            if (auto* reply = std::get_if<msg::InitReply>(&*parsed)) {
                peer_ = from;  // the server answers from the client's own new port
                player_ = std::make_unique<ScriptedPlayer>(reply->unum, goalie_,
                                                           reply->side.value_or(msg::Side::Left));
                player_->observe(*parsed);
                unum_ = reply->unum;
                return true;
            }
            if (std::holds_alternative<msg::ErrorReply>(*parsed)) {
                spdlog::error("{}: server refused init: {}", opt_.team, std::string(buf_.data(), n));
                return false;
            }
        }
        spdlog::error("{}: no answer to (init) from {}:{}", opt_.team, opt_.host, opt_.port);
        return false;
    }

    void startReceiving(std::function<void()> on_message) {
        on_message_ = std::move(on_message);
        socket_.non_blocking(false);
        receive();
    }

    bool finished() const { return finished_; }
    int unum() const { return unum_; }

private:
    void send(const std::string& text, const udp::endpoint& to) {
        boost::system::error_code ec;
        socket_.send_to(boost::asio::buffer(text.c_str(), text.size() + 1), to, 0, ec);
    }

    void receive() {
        socket_.async_receive_from(boost::asio::buffer(buf_), from_,
                                   [this](boost::system::error_code ec, size_t n) {
                                       if (ec) return;
                                       handle(std::string_view(buf_.data(), n));
                                       if (!finished_) receive();
                                   });
    }

    void handle(std::string_view datagram) {
        on_message_();
        auto parsed = core::parseServerMessage(datagram);
        if (!parsed) {
            spdlog::warn("{} {}: unparsable message: {}", opt_.team, unum_, parsed.error().describe());
            return;
        }
        if (auto* sp = std::get_if<msg::ServerParamMessage>(&*parsed)) synch_ = sp->params.synch_mode;
        player_->observe(*parsed);
        const bool think = std::holds_alternative<msg::ThinkMessage>(*parsed);
        const bool sense = std::holds_alternative<msg::SenseBodyMessage>(*parsed);
        if (player_->timeOver()) {
            if (opt_.bye) send("(bye)", peer_);
            finished_ = true;
            return;
        }
        if (think) {
            send(player_->decide() + "(done)", peer_);
        } else if (sense && !synch_) {
            const std::string c = player_->decide();
            if (!c.empty()) send(c, peer_);
        }
    }

    udp::socket socket_;
    udp::endpoint server_;
    udp::endpoint peer_;
    udp::endpoint from_;
    const ScriptedTeamOptions& opt_;
    bool goalie_;
    bool synch_ = false;
    bool finished_ = false;
    int unum_ = 0;
    std::array<char, 8192> buf_{};
    std::unique_ptr<ScriptedPlayer> player_;
    std::function<void()> on_message_;
};

}  // namespace

int runScriptedTeam(const ScriptedTeamOptions& opt) {
    boost::asio::io_context io;
    boost::system::error_code ec;
    udp::resolver resolver(io);
    auto results = resolver.resolve(udp::v4(), opt.host, std::to_string(opt.port), ec);
    if (ec || results.empty()) {
        spdlog::error("cannot resolve {}: {}", opt.host, ec.message());
        return 1;
    }
    const udp::endpoint server = *results.begin();

    std::vector<std::unique_ptr<Connection>> players;
    for (int i = 0; i < opt.players; ++i) {
        auto c = std::make_unique<Connection>(io, server, opt, opt.goalie && i == 0);
        if (!c->connect()) return 1;
        players.push_back(std::move(c));
    }
    spdlog::info("{}: {} players connected to {}:{}", opt.team, players.size(), opt.host, opt.port);

    boost::asio::steady_timer silence(io);
    const auto timeout = std::chrono::milliseconds(static_cast<int>(opt.silence_timeout_s * 1000));
    bool vanished = false;
    std::function<void()> arm = [&] {
        silence.expires_after(timeout);
        silence.async_wait([&](boost::system::error_code e) {
            if (e) return;
            spdlog::error("{}: the server has been silent for {} s; giving up", opt.team,
                          opt.silence_timeout_s);
            vanished = true;
            io.stop();
        });
    };
    auto all_finished = [&] {
        for (auto& p : players) {
            if (!p->finished()) return false;
        }
        return true;
    };
    for (auto& p : players) {
        p->startReceiving([&] {
            arm();
            if (all_finished()) io.stop();
        });
    }
    arm();
    while (!io.stopped()) {
        io.run_one();
        if (all_finished()) break;
    }
    if (vanished) return 1;
    spdlog::info("{}: game over", opt.team);
    return 0;
}

}  // namespace fuzzball::tools
