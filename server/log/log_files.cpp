// Log file naming; see log_files.hpp.
#include "server/log/log_files.hpp"

#include <ctime>

namespace fuzzball::server {

std::string dateStamp(const std::string& format) {
    const std::time_t now = std::time(nullptr);
    std::tm tm{};
    localtime_r(&now, &tm);
    char buf[128];
    const size_t n = std::strftime(buf, sizeof buf, format.c_str(), &tm);
    return std::string(buf, n);
}

std::string matchName(const World& w) {
    auto side = [&](int i) {
        const Team& t = w.teams[i];
        return (t.name.empty() ? std::string("null") : t.name) + "_" + std::to_string(t.score);
    };
    if (w.teams[1].name.empty()) return side(0) + "-vs-null";
    return side(0) + "-vs-" + side(1);
}

std::string joinDir(const std::string& dir, const std::string& file) {
    if (dir.empty()) return file;
    if (dir.back() == '/') return dir + file;
    return dir + "/" + file;
}

}  // namespace fuzzball::server
