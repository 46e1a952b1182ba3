// Monitor show lines; see monitor.hpp.
#include "server/monitor/monitor.hpp"

#include "server/log/rcg_writer.hpp"

namespace fuzzball::server {

std::string monitorShow(const World& w, int version) {
    const Team& l = w.teams[0];
    const Team& r = w.teams[1];
    std::string o = "(show " + std::to_string(w.time) + " (pm " + std::to_string(static_cast<int>(w.mode)) +
                    ") (tm " + (l.name.empty() ? "null" : l.name) + " " + (r.name.empty() ? "null" : r.name) +
                    " " + std::to_string(l.score) + " " + std::to_string(r.score);
    if (l.pen_score + l.pen_miss > 0 || r.pen_score + r.pen_miss > 0)
        o += " " + std::to_string(l.pen_score) + " " + std::to_string(l.pen_miss) + " " +
             std::to_string(r.pen_score) + " " + std::to_string(r.pen_miss);
    o += ")";
    appendShowBody(o, w, version >= 5 ? 5 : 4);
    return o + ")";
}

}  // namespace fuzzball::server
