// The ULG6 text game log (.rcg, reference 7.2): header, then per cycle a playmode / team line
// when they changed and a show line; a result message and final team line on close.
#pragma once

#include <cstdio>
#include <string>

#include "server/world/world.hpp"

namespace fuzzball::server {

class RcgWriter {
public:
    explicit RcgWriter(const World& w);  // opens the file (if game_logging) and writes the header
    ~RcgWriter();
    RcgWriter(const RcgWriter&) = delete;
    RcgWriter& operator=(const RcgWriter&) = delete;

    void writeCycle(const World& w);  // after each step
    void close(const World& w);       // result line, final team line, rename
    bool isOpen() const { return file_ != nullptr; }

private:
    void teamLine(const World& w);
    std::FILE* file_ = nullptr;
    std::string path_;
    bool fixed_ = false;
    bool dated_ = false;
    std::string dir_, date_format_;
    core::PlayMode last_mode_ = core::PlayMode::Null;
    std::string last_team_;
    std::string buf_;
};

// One player in the monitor v5 / rcg show form.
void appendShowPlayer(std::string& out, const World& w, const Player& p);

}  // namespace fuzzball::server
