// libFuzzer target for the server-message dispatcher parseServerMessage() and, on the same
// bytes, the game-log line reader. Invariants: no crash / exception / sanitizer report,
// errors carry a position inside the input, and every parsed message has a known type name.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "core/messages/server_message.hpp"
#include "core/rcg/rcg_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string_view input(reinterpret_cast<const char*>(data), size);
    auto m = fuzzball::core::parseServerMessage(input);
    if (m) {
        if (fuzzball::core::messageTypeName(*m).empty()) __builtin_trap();
    } else if (m.error().offset != fuzzball::core::Error::npos && m.error().offset > size) {
        __builtin_trap();
    }
    // The same bytes as the body line of a game log (show / playmode / team / msg ...).
    fuzzball::core::rcg::GameLog log;
    log.version = 6;
    const auto line = input.substr(0, input.find('\n'));
    auto r = fuzzball::core::rcg::parseLine(line, log);
    if (!r && r.error().offset != fuzzball::core::Error::npos && r.error().offset > line.size()) {
        __builtin_trap();
    }
    return 0;
}
