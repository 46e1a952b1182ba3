// Log file naming; see log_files.hpp.
#include "server/log/log_files.hpp"

namespace fuzzball::server {

std::string dateStamp(const std::string& format, std::time_t when) {
    std::tm tm{};
    localtime_r(&when, &tm);
    char buf[128];
    const size_t n = std::strftime(buf, sizeof buf, format.c_str(), &tm);
    return std::string(buf, n);
}

std::string matchName(const World& w) {
    const Team& l = w.teams[0];
    const Team& r = w.teams[1];
    const bool penalties = l.score == r.score && l.pen_score + l.pen_miss > 0 && r.pen_score + r.pen_miss > 0;
    auto side = [&](const Team& t) {
        if (t.name.empty()) return std::string("null");
        std::string s = t.name + "_";
        if (!t.coach_name.empty()) s += t.coach_name + "_";
        s += std::to_string(t.score);
        if (penalties) s += "_" + std::to_string(t.pen_score) + (t.pen_won ? "w" : "");
        return s;
    };
    return side(l) + "-vs-" + side(r);
}

std::string joinDir(const std::string& dir, const std::string& file) {
    if (dir.empty()) return file;
    if (dir.back() == '/') return dir + file;
    return dir + "/" + file;
}

}  // namespace fuzzball::server
