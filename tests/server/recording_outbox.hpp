// An Outbox for in-process server tests: keeps every message per client, in order.
#pragma once

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "server/outbox.hpp"

namespace fuzzball::server::testing {

struct Recorder : Outbox {
    std::map<ClientId, std::vector<std::string>> got;
    void send(ClientId c, std::string_view m) override { got[c].emplace_back(m); }
    // The messages for `c` since the last take.
    std::vector<std::string> take(ClientId c) {
        auto v = std::move(got[c]);
        got[c].clear();
        return v;
    }
};

}  // namespace fuzzball::server::testing
