// The online coach's (say ...) as rcssserver 19 takes it (coach.cpp, OnlineCoach::parse_command,
// and its CLANG grammar): from protocol 7 on a say is CLANG, and freeform text is
// (say (freeform "TEXT")). Pure functions, so that the rules can be tested on their own.
#pragma once

#include <string>
#include <string_view>

#include "core/play_mode.hpp"

namespace fuzzball::server {

enum class CoachSayKind {
    Freeform,    // (say (freeform "TEXT")): `text` holds TEXT
    OtherClang,  // (say (info ...)) and the other CLANG messages, not parsed here
    Unparsable,  // could_not_parse_say: the classic (say "TEXT"), (say TEXT), TEXT too long, ...
};

struct CoachSay {
    CoachSayKind kind = CoachSayKind::Unparsable;
    std::string text;
};

// A v7+ coach's say datagram. TEXT takes only the characters of rcssserver's CLANG string
// token ([0-9A-Za-z().+-*/?<>_ ], at least one) and at most `max_size` (say_coach_msg_size).
CoachSay parseCoachSay(std::string_view datagram, int max_size);

// Whether a freeform say is allowed now: outside play_on always; in play_on only when more
// than `wait_period` cycles have passed since the last play_on began, in the first
// `send_period` cycles of every `wait_period` (OnlineCoach::canSendFreeform).
bool freeformAllowed(core::PlayMode mode, int time, int last_play_on_start, int wait_period,
                     int send_period);

// Whether a player who announced CLANG versions [min, max] ((clang (ver MIN MAX)); 0 0 if he
// did not) hears a freeform message, whose versions rcssserver's builder sets to min 8, max 7:
// the range must hold 7 or 8 (clang::Msg::isSupported). Others hear (unsupported_clang).
bool hearsFreeform(int clang_min, int clang_max);

}  // namespace fuzzball::server
