// Top-level command splitter; see command_split.hpp.
#include "core/commands/command_split.hpp"

#include <cctype>

namespace fuzzball::core {

namespace {

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

// True if the list starting at `open` is an unquoted say: "(say" followed by space and a
// character that is not a quote.
bool isUnquotedSay(std::string_view s, size_t open) {
    size_t i = open + 1;
    while (i < s.size() && isSpace(s[i])) ++i;
    if (s.compare(i, 3, "say") != 0) return false;
    i += 3;
    if (i >= s.size() || !isSpace(s[i])) return false;
    while (i < s.size() && isSpace(s[i])) ++i;
    return i < s.size() && s[i] != '"';
}

}  // namespace

SplitCommands splitCommands(std::string_view datagram) {
    SplitCommands out;
    const size_t nul = datagram.find('\0');
    const std::string_view s = nul == std::string_view::npos ? datagram : datagram.substr(0, nul);
    size_t i = 0;
    while (i < s.size()) {
        if (isSpace(s[i])) {
            ++i;
            continue;
        }
        if (s[i] != '(') {
            out.error = makeError("expected '('", i);
            return out;
        }
        if (isUnquotedSay(s, i)) {
            // The message runs to the end of the datagram; the last ')' closes the command.
            const size_t close = s.find_last_of(')');
            if (close == std::string_view::npos || close < i) {
                out.error = makeError("unterminated say", i);
                return out;
            }
            out.spans.push_back({s.substr(i, close - i + 1), i});
            return out;
        }
        int depth = 0;
        size_t j = i;
        bool closed = false;
        for (; j < s.size(); ++j) {
            const char c = s[j];
            if (c == '"') {
                const size_t q = s.find('"', j + 1);
                if (q == std::string_view::npos) break;
                j = q;
            } else if (c == '(') {
                ++depth;
            } else if (c == ')') {
                if (--depth == 0) {
                    closed = true;
                    break;
                }
            }
        }
        if (!closed) {
            out.error = makeError("unterminated command", i);
            return out;
        }
        out.spans.push_back({s.substr(i, j - i + 1), i});
        i = j + 1;
    }
    return out;
}

}  // namespace fuzzball::core
