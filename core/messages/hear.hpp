// `(hear ...)`: the aural sensor (reference section 2.8) in every form a player or the
// trainer receives: referee (play mode or event), self, teammate / opponent (complete and
// partial), trainer ("coach"), online coaches (freeform or CLANG as raw text), the
// unquoted form of protocol <= 6, and the trainer's own forms `(hear referee T MSG)` and
// `(hear T (p "TEAM" UNUM) "MSG")`.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "core/messages/common.hpp"
#include "core/play_mode.hpp"
#include "core/result.hpp"
#include "core/sexp.hpp"

namespace fuzzball::core::msg {

enum class HearSender {
    Referee,
    Self,
    Teammate,          // `DIR our UNUM "MSG"` or partial `our UNUM`
    Opponent,          // `DIR opp "MSG"` or partial `opp`
    Player,            // protocol <= 7 `DIR MSG` (team unknown) or trainer form (p "TEAM" UNUM)
    Trainer,           // `coach "MSG"`
    OnlineCoachLeft,   // `online_coach_left`
    OnlineCoachRight,  // `online_coach_right`
};

enum class RefereeEvent {
    PlayMode,            // the message is a play-mode name (play_mode is set)
    Goal,                // goal_l_N: side, number = new score of that side
    GoalieCatchBall,     // goalie_catch_ball_l|r
    Foul,                // foul_l|r
    YellowCard,          // yellow_card_l_UNUM: side, number = unum
    RedCard,             // red_card_r_UNUM
    HalfTime,
    TimeExtended,
    TimeUp,
    TimeUpWithoutATeam,
    PenaltyOnfield,      // penalty_onfield_l|r
    PenaltyFoul,         // penalty_foul_l|r
    PenaltyWinner,       // penalty_winner_l|r
    PenaltyDraw,
    Training,            // `training Keepaway 1`
    Other,               // anything else: see text
};

struct RefereeMessage {
    std::string text;  // the raw message, e.g. "goal_l_1"
    RefereeEvent event = RefereeEvent::Other;
    std::optional<PlayMode> play_mode;
    std::optional<Side> side;
    int number = 0;
};

struct HearMessage {
    int time = 0;
    HearSender sender = HearSender::Referee;
    // The trainer's forms: `(hear referee T MSG)`, `(hear T (p "TEAM" UNUM) "MSG")`.
    bool trainer_form = false;
    std::optional<double> dir_deg;  // players (complete), relative to the listener's body
    int unum = 0;                   // teammate; trainer-form player
    std::string team;               // trainer-form player
    bool partial = false;           // `our UNUM` / `opp`: who spoke, not what
    std::string message;            // unquoted content; CLANG: the raw S-expression text
    bool quoted = false;
    bool clang = false;
    std::optional<RefereeMessage> referee;  // sender == Referee
};

Result<HearMessage> parseHear(const Sexp& message);

// Classifies a referee message text ("kick_off_l", "goal_r_2", "yellow_card_l_5", ...).
RefereeMessage classifyRefereeMessage(std::string_view text);

}  // namespace fuzzball::core::msg
