// UDP transport; see udp_server.hpp.
#include "server/net/udp_server.hpp"

#include <spdlog/spdlog.h>

#include "server/simulation.hpp"

namespace fuzzball::server {

namespace asio = boost::asio;
using asio::ip::udp;

UdpServer::UdpServer(asio::io_context& io, const std::string& address, int player_port,
                     int trainer_port, int coach_port)
    : io_(io), address_(asio::ip::make_address(address)) {
    const std::pair<PortKind, int> ports[] = {
        {PortKind::Player, player_port}, {PortKind::Trainer, trainer_port}, {PortKind::Coach, coach_port}};
    for (const auto& [kind, port] : ports) {
        auto l = std::make_unique<Listener>(io_, kind);
        l->socket.open(address_.is_v6() ? udp::v6() : udp::v4());
        l->socket.bind(udp::endpoint(address_, static_cast<unsigned short>(port)));
        listeners_.push_back(std::move(l));
    }
}

UdpServer::~UdpServer() = default;

int UdpServer::playerPort() const { return listeners_[0]->socket.local_endpoint().port(); }
int UdpServer::trainerPort() const { return listeners_[1]->socket.local_endpoint().port(); }

void UdpServer::start() {
    for (auto& l : listeners_) listen(*l);
}

void UdpServer::listen(Listener& l) {
    l.socket.async_receive_from(asio::buffer(l.buffer), l.from,
                                [this, &l](const boost::system::error_code& ec, size_t n) {
                                    if (ec == asio::error::operation_aborted) return;
                                    if (!ec) onListener(l, n);
                                    listen(l);
                                });
}

void UdpServer::sendRaw(udp::socket& s, const udp::endpoint& to, std::string_view msg) {
    scratch_.assign(msg.data(), msg.size());
    scratch_.push_back('\0');
    boost::system::error_code ec;
    s.send_to(asio::buffer(scratch_), to, 0, ec);
    if (ec) spdlog::get("net") ? spdlog::get("net")->debug("send failed: {}", ec.message()) : void();
}

void UdpServer::send(ClientId client, std::string_view message) {
    if (client == pending_id_) {
        pending_out_.emplace_back(message);
        return;
    }
    auto it = clients_.find(client);
    if (it == clients_.end()) return;
    sendRaw(it->second->socket, it->second->remote, message);
}

void UdpServer::onListener(Listener& l, size_t n) {
    ++stats_.datagrams;
    if (!sim_) return;
    if (n >= kMaxMessage) {
        // Longer than rcssserver's buffer: not a message we could have read whole.
        ++stats_.oversize;
        return;
    }
    const std::string_view text(l.buffer.data(), n);
    if (auto known = by_endpoint_.find(l.from); known != by_endpoint_.end()) {
        // A connected client on the port of first contact. A player's repeated init (its
        // reply was lost) is answered again; anything else gets rcssserver's error. Both go
        // out on the client's own socket, as rcssserver sends them.
        if (l.kind != PortKind::Player) return;
        if (sim_->repeatInit(known->second, text)) return;
        auto c = clients_.find(known->second);
        if (c != clients_.end())
            sendRaw(c->second->socket, c->second->remote, "(error only_init_allowed_on_init_port)");
        return;
    }
    const ClientId id = next_id_++;
    pending_id_ = id;
    pending_out_.clear();
    bool ok = false;
    switch (l.kind) {
        case PortKind::Player: ok = sim_->connectPlayer(id, text); break;
        case PortKind::Trainer: ok = sim_->connectTrainer(id, text); break;
        case PortKind::Coach: ok = sim_->connectOnlineCoach(id, text); break;
    }
    pending_id_ = kNoClient;
    if (!ok) {
        for (const std::string& m : pending_out_) sendRaw(l.socket, l.from, m);
        pending_out_.clear();
        return;
    }
    auto c = std::make_unique<Client>(io_);
    boost::system::error_code ec;
    c->socket.open(address_.is_v6() ? udp::v6() : udp::v4(), ec);
    if (!ec) c->socket.bind(udp::endpoint(address_, 0), ec);
    if (ec) {
        sendRaw(l.socket, l.from, "(error socket_open_failed)");
        return;
    }
    c->remote = l.from;
    by_endpoint_[l.from] = id;
    Client& ref = *c;
    clients_[id] = std::move(c);
    for (const std::string& m : pending_out_) sendRaw(ref.socket, ref.remote, m);
    pending_out_.clear();
    readClient(id);
}

void UdpServer::readClient(ClientId id) {
    auto it = clients_.find(id);
    if (it == clients_.end()) return;
    Client& c = *it->second;
    c.socket.async_receive_from(
        asio::buffer(c.buffer), c.from, [this, id](const boost::system::error_code& ec, size_t n) {
            if (ec == asio::error::operation_aborted) return;
            auto it2 = clients_.find(id);
            if (it2 == clients_.end()) return;
            Client& cl = *it2->second;
            if (!ec) {
                ++stats_.datagrams;
                if (cl.from != cl.remote) {
                    ++stats_.foreign;  // only the client itself may command its player
                } else if (n >= kMaxMessage) {
                    ++stats_.oversize;
                    sendRaw(cl.socket, cl.remote, "(error illegal_command_form)");
                } else if (sim_) {
                    sim_->receive(id, std::string_view(cl.buffer.data(), n));
                }
            }
            if (sim_ && !sim_->isClient(id)) {
                // (bye): the session is over, its socket closes.
                by_endpoint_.erase(cl.remote);
                clients_.erase(id);
                return;
            }
            readClient(id);
        });
}

}  // namespace fuzzball::server
