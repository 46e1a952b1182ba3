// Recorded log replay; see trace_replay.hpp.
#include "worldmodel/trace_replay.hpp"

#include <charconv>

namespace fuzzball::wm {

std::optional<TraceLine> parseTraceLine(std::string_view line) {
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    const size_t t1 = line.find('\t');
    if (t1 == std::string_view::npos) return std::nullopt;
    const size_t t2 = line.find('\t', t1 + 1);
    if (t2 == std::string_view::npos) return std::nullopt;
    TraceLine out;
    const auto r = std::from_chars(line.data(), line.data() + t1, out.cycle);
    if (r.ec != std::errc() || r.ptr != line.data() + t1) return std::nullopt;
    const std::string_view dir = line.substr(t1 + 1, t2 - t1 - 1);
    if (dir == "RECV") out.recv = true;
    else if (dir == "SEND") out.recv = false;
    else return std::nullopt;
    out.text = line.substr(t2 + 1);
    return out;
}

bool TraceReplayer::feed(std::string_view line) {
    const auto tl = parseTraceLine(line);
    if (!tl) {
        if (!line.empty()) ++malformed_;
        return false;
    }
    if (!tl->recv) {
        if (tl->text.rfind("(init ", 0) == 0) {
            wm_.noteCommandsSent(tl->text);
        } else if (tl->text == "(done)") {
            wm_.noteCommandsSent(pending_);
            pending_.clear();
            have_pending_ = false;
        } else {
            pending_ += tl->text;
            have_pending_ = true;
        }
        return false;
    }
    if (tl->text == "(think)") return true;
    // A log without (done): the commands belong to the cycle before this sense_body.
    if (have_pending_ && tl->text.rfind("(sense_body", 0) == 0) {
        wm_.noteCommandsSent(pending_);
        pending_.clear();
        have_pending_ = false;
    }
    const auto r = wm_.onMessage(tl->text);
    if (!r) {
        ++rejected_;
        last_error_ = r.error().describe();
    }
    return false;
}

}  // namespace fuzzball::wm
