// The game log (.rcg, reference 7.2) in rcssserver's formats: ULG6 (game_log_version 6, the
// default), ULG5 (5: monitor-v4 player bodies) and the JSON array of rcssserver 19 (-1).
// Header and parameters, then per logged cycle a playmode / team record when they changed
// and a show; (msg ...) records with record_messages; the result message and a final team
// record on close; incomplete.rcg renamed after the result unless game_log_fixed; gzip with
// game_log_compression.
#pragma once

#include <ctime>
#include <string>
#include <string_view>

#include "server/log/log_file.hpp"
#include "server/world/world.hpp"

namespace fuzzball::server {

class RcgWriter {
public:
    // Opens the file (if game_logging) and writes the header; `start` names the game.
    RcgWriter(const World& w, std::time_t start);
    RcgWriter(const RcgWriter&) = delete;
    RcgWriter& operator=(const RcgWriter&) = delete;

    void writeCycle(const World& w);  // after each step
    // A message board record (1 = MSG_BOARD, 2 = LOG_BOARD); only with record_messages
    // unless forced.
    void message(const World& w, int board, std::string_view text, bool force = false);
    void close(const World& w);  // result line, final team line, rename
    bool isOpen() const { return file_.isOpen(); }
    const std::string& path() const { return path_; }
    int version() const { return version_; }

private:
    void emit(const std::string& record);  // one record (line / JSON element)
    std::string teamRecord(const World& w) const;
    std::string playModeRecord(const World& w) const;
    std::string showRecord(const World& w) const;
    std::string msgRecord(const World& w, int board, std::string_view text) const;

    LogFile file_;
    std::string path_;
    int version_ = 6;
    bool json_ = false;
    bool first_element_ = true;
    bool fixed_ = false;
    bool dated_ = false;
    bool record_messages_ = false;
    int compression_ = 0;
    std::time_t start_ = 0;
    std::string dir_, date_format_;
    core::PlayMode last_mode_ = core::PlayMode::Null;
    std::string last_team_;
    bool wrote_final_ = false;
};

// One player in the monitor / rcg show form: `version` 5 is the monitor-v5 / ULG6 body
// (with (fp ...) and 12 counters), 4 the monitor-v4 / ULG5 body.
void appendShowPlayer(std::string& out, const World& w, const Player& p, int version = 5);
// The ball and the 22 players as in a show line: " ((b) X Y VX VY) ((l 1) ...) ...".
void appendShowBody(std::string& out, const World& w, int version);
// The player's state bits as the monitor shows them.
uint32_t displayState(const Player& p);
// A JSON string literal.
std::string jsonQuote(std::string_view s);
// `(server_param (a 1)(b "x")...)` and alike -> `{"server_param":{"a":1,"b":"x",...}}`;
// parameters of kind Bool (named in `bools`) become true/false.
std::string sexpParamsToJson(std::string_view sexp);

}  // namespace fuzzball::server
