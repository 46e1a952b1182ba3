// Feeding a recorded player log (`CYCLE<TAB>RECV|SEND<TAB>message`, the format of
// ../shared/rcss-traces) into a WorldModel, as the player would have: received messages go to
// onMessage, the commands of a round are noted when its `(done)` is sent.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "worldmodel/world_model.hpp"

namespace fuzzball::wm {

struct TraceLine {
    int cycle = 0;
    bool recv = true;  // false: SEND
    std::string_view text;
};

std::optional<TraceLine> parseTraceLine(std::string_view line);

class TraceReplayer {
public:
    explicit TraceReplayer(WorldModel& wm) : wm_(wm) {}
    // Feeds one line. Returns true when the line is a received `(think)`: the sensing phase
    // of a cycle is over and the model holds that cycle's estimate.
    bool feed(std::string_view line);
    int malformedLines() const { return malformed_; }
    int rejectedMessages() const { return rejected_; }
    std::string lastError() const { return last_error_; }

private:
    WorldModel& wm_;
    std::string pending_;  // commands of the current round, concatenated
    bool have_pending_ = false;
    int malformed_ = 0;
    int rejected_ = 0;
    std::string last_error_;
};

}  // namespace fuzzball::wm
