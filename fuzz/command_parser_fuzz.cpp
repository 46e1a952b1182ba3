// libFuzzer target: the player and trainer command parsers and builders must never crash,
// and whatever parses must print to something that parses to the same text again.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "core/commands/player_command.hpp"
#include "core/commands/trainer_command.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    const fuzzball::core::ParsedCommands p = fuzzball::core::parsePlayerCommands(text);
    if (p.error && p.error->offset != fuzzball::core::Error::npos && p.error->offset > size) std::abort();
    for (const auto& c : p.commands) {
        const std::string s = fuzzball::core::toString(c);
        const auto again = fuzzball::core::parsePlayerCommands(s);
        if (again.error || again.commands.size() != 1) std::abort();
        if (fuzzball::core::toString(again.commands[0]) != s) std::abort();
    }
    const auto t = fuzzball::core::parseTrainerCommands(text);
    for (const auto& c : t.commands) (void)fuzzball::core::toString(c);
    return 0;
}
