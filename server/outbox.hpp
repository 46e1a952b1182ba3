// Where the simulation's messages go: the UDP layer in the real server, a recorder in tests.
#pragma once

#include <string_view>

#include "server/world/player.hpp"

namespace fuzzball::server {

class Outbox {
public:
    virtual ~Outbox() = default;
    // One datagram (the text without its terminating NUL) to a client.
    virtual void send(ClientId client, std::string_view message) = 0;
};

}  // namespace fuzzball::server
