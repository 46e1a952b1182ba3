// UDP transport (Boost.Asio) for one Simulation: the player, trainer and online-coach ports,
// and a fresh socket per client after a successful init, as rcssserver does. Datagrams are
// NUL-terminated on the way out; at most 8192 bytes are read per datagram; oversize, garbage
// and floods are answered or dropped, never crash or block.
#pragma once

#include <boost/asio.hpp>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "server/outbox.hpp"

namespace fuzzball::server {

class Simulation;

struct NetStats {
    long datagrams = 0;
    long oversize = 0;
    long foreign = 0;  // from an address that is not the socket's client
};

class UdpServer : public Outbox {
public:
    static constexpr size_t kMaxMessage = 8192;  // rcssserver's MaxMesg

    UdpServer(boost::asio::io_context& io, const std::string& address, int player_port,
              int trainer_port, int coach_port);
    ~UdpServer() override;
    void attach(Simulation* sim) { sim_ = sim; }
    void start();
    void send(ClientId client, std::string_view message) override;
    const NetStats& stats() const { return stats_; }
    // The ports actually bound (useful with port 0 in tests).
    int playerPort() const;
    int trainerPort() const;

private:
    enum class PortKind { Player, Trainer, Coach };
    struct Listener {
        PortKind kind;
        boost::asio::ip::udp::socket socket;
        boost::asio::ip::udp::endpoint from;
        std::vector<char> buffer;
        Listener(boost::asio::io_context& io, PortKind k) : kind(k), socket(io), buffer(kMaxMessage) {}
    };
    struct Client {
        boost::asio::ip::udp::socket socket;
        boost::asio::ip::udp::endpoint remote;
        boost::asio::ip::udp::endpoint from;
        std::vector<char> buffer;
        explicit Client(boost::asio::io_context& io) : socket(io), buffer(kMaxMessage) {}
    };

    void listen(Listener& l);
    void onListener(Listener& l, size_t n);
    void readClient(ClientId id);
    void sendRaw(boost::asio::ip::udp::socket& s, const boost::asio::ip::udp::endpoint& to,
                 std::string_view msg);

    boost::asio::io_context& io_;
    boost::asio::ip::address address_;
    std::vector<std::unique_ptr<Listener>> listeners_;
    std::map<ClientId, std::unique_ptr<Client>> clients_;
    std::map<boost::asio::ip::udp::endpoint, ClientId> by_endpoint_;
    Simulation* sim_ = nullptr;
    ClientId next_id_ = 1;
    // A connection being decided: its replies are held until we know which socket sends them.
    ClientId pending_id_ = kNoClient;
    std::vector<std::string> pending_out_;
    std::string scratch_;
    NetStats stats_;
};

}  // namespace fuzzball::server
