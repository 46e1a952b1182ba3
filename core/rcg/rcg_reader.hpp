// Reader of rcssserver's text game logs, ULG5 and ULG6 (reference section 7.2): header,
// parameter lines, playmode, team, msg and show lines with every player field. Errors name
// the line ("line 17: ...") and carry the byte offset in the whole log.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/messages/common.hpp"
#include "core/params.hpp"
#include "core/play_mode.hpp"
#include "core/result.hpp"

namespace fuzzball::core::rcg {

// Player state bits of a show line (rcssserver's PlayerState, printed in hex).
enum PlayerStateBit : uint32_t {
    kStand = 0x1, kKick = 0x2, kKickFault = 0x4, kGoalie = 0x8, kCatch = 0x10,
    kCatchFault = 0x20, kBallToPlayer = 0x40, kPlayerToBall = 0x80, kDiscard = 0x100,
    kLost = 0x200, kBallCollide = 0x400, kPlayerCollide = 0x800, kTackle = 0x1000,
    kTackleFault = 0x2000, kBackPass = 0x4000, kFreeKickFault = 0x8000,
    kPostCollide = 0x10000, kFoulCharged = 0x20000, kYellowCard = 0x40000,
    kRedCard = 0x80000, kIllegalDefense = 0x100000,
};

struct ShowBall {
    double x_m = 0.0;
    double y_m = 0.0;
    double vx_m_per_cycle = 0.0;
    double vy_m_per_cycle = 0.0;
};

// `((SIDE UNUM) TYPE STATE X Y VX VY BODY NECK [PX PY] (v Q W) [(fp D DIR)] (s S E R [CAP])
//   [(f SIDE UNUM)] (c N...))`
struct ShowPlayer {
    msg::Side side = msg::Side::Left;
    int unum = 0;
    int type = 0;
    uint32_t state = 0;  // 0: not connected
    double x_m = 0.0;
    double y_m = 0.0;
    double vx_m_per_cycle = 0.0;
    double vy_m_per_cycle = 0.0;
    double body_deg = 0.0;
    double neck_deg = 0.0;  // relative to the body
    std::optional<double> point_x_m;  // global point the arm points at
    std::optional<double> point_y_m;
    msg::ViewQuality view_quality = msg::ViewQuality::High;
    double view_width_deg = 0.0;
    std::optional<double> focus_point_dist_m;  // ULG6
    std::optional<double> focus_point_dir_deg;
    double stamina = 0.0;
    double effort = 0.0;
    double recovery = 0.0;
    std::optional<double> capacity;
    std::optional<msg::Side> attention_side;  // (f SIDE UNUM): attentionto target
    int attention_unum = 0;
    // (c ...): kick dash turn catch move turn_neck change_view say tackle pointto attentionto
    // [change_focus] (ULG6: 12 counters, ULG5: 11).
    std::array<int, 12> counts{};
    int count_size = 0;

    bool connected() const { return state != 0; }
    bool has(PlayerStateBit bit) const { return (state & bit) != 0; }
};

struct Show {
    int time = 0;
    ShowBall ball;
    std::vector<ShowPlayer> players;  // all 22 slots in the server's order
};

struct PlayModeRecord {
    int time = 0;
    PlayMode mode = PlayMode::Null;
};

// `(team T LEFT RIGHT LSCORE RSCORE [LPEN_SCORE LPEN_MISS RPEN_SCORE RPEN_MISS])`; a side
// without a team is written as "null" and read as an empty name.
struct TeamRecord {
    int time = 0;
    std::string left;
    std::string right;
    int left_score = 0;
    int right_score = 0;
    std::optional<std::array<int, 4>> penalties;
};

// `(msg T BOARD "TEXT")`: TEXT as written (the server does not escape it reliably).
struct MsgRecord {
    int time = 0;
    int board = 0;
    std::string text;
};

struct GameLog {
    int version = 0;  // 5 or 6
    std::optional<ServerParams> server_params;
    std::optional<PlayerParams> player_params;
    std::vector<PlayerType> player_types;
    std::vector<PlayModeRecord> play_modes;
    std::vector<TeamRecord> teams;
    std::vector<MsgRecord> messages;
    std::vector<Show> shows;
    int line_count = 0;
};

// Parses one body line of a ULG5/ULG6 log (without the newline) and appends its record to
// `log` (log.version selects the show format). Offsets are within the line.
Result<bool> parseLine(std::string_view line, GameLog& log);

// A whole log (text, not gzip). Errors: "line N: ...", offset within `text`.
Result<GameLog> readGameLog(std::string_view text);
Result<GameLog> readGameLogFile(const std::string& path);

}  // namespace fuzzball::core::rcg
