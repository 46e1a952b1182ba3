// Splits a datagram into its top-level commands `(a ...)(b ...)` without parsing them, so a
// malformed later command does not hide the earlier ones. Shared by player and trainer parsers.
#pragma once

#include <optional>
#include <string_view>
#include <vector>

#include "core/result.hpp"

namespace fuzzball::core {

struct CommandSpan {
    std::string_view text;  // "(dash 100)"
    size_t offset = 0;      // position in the datagram
};

struct SplitCommands {
    std::vector<CommandSpan> spans;
    std::optional<Error> error;  // first unbalanced/garbage position, after the good spans
};

// Stops at the first NUL. An unquoted `(say ...` consumes the rest of the datagram, as the
// rcssserver lexer does.
SplitCommands splitCommands(std::string_view datagram);

}  // namespace fuzzball::core
