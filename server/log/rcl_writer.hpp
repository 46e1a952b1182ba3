// The text message log (.rcl, reference 7.3): "TIME,STOPPAGE<TAB>TEXT" per received message
// and referee announcement; incomplete.rcl renamed after the result unless text_log_fixed;
// gzip with text_log_compression.
#pragma once

#include <ctime>
#include <string>
#include <string_view>

#include "server/log/log_file.hpp"
#include "server/world/world.hpp"

namespace fuzzball::server {

class RclWriter {
public:
    RclWriter(const World& w, std::time_t start);
    RclWriter(const RclWriter&) = delete;
    RclWriter& operator=(const RclWriter&) = delete;

    void line(const World& w, std::string_view text);
    void close(const World& w);
    bool isOpen() const { return file_.isOpen(); }
    const std::string& path() const { return path_; }

private:
    LogFile file_;
    std::string path_, dir_, date_format_;
    std::time_t start_ = 0;
    bool fixed_ = false, dated_ = false;
    int compression_ = 0;
};

}  // namespace fuzzball::server
