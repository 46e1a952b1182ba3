// The text message log (.rcl, reference 7.3): "TIME,STOPPAGE<TAB>TEXT" per received message
// and referee announcement.
#pragma once

#include <cstdio>
#include <string>
#include <string_view>

#include "server/world/world.hpp"

namespace fuzzball::server {

class RclWriter {
public:
    explicit RclWriter(const World& w);
    ~RclWriter();
    RclWriter(const RclWriter&) = delete;
    RclWriter& operator=(const RclWriter&) = delete;

    void line(const World& w, std::string_view text);
    void close(const World& w);

private:
    std::FILE* file_ = nullptr;
    std::string path_, dir_, date_format_;
    bool fixed_ = false, dated_ = false;
};

}  // namespace fuzzball::server
