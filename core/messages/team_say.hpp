// What our players say to each other (say messages of at most 10 characters), written and
// read in one place:
// - a claim "c<cycles>": the speaker reaches the ball in that many cycles (0: it is his);
// - a pass "p<unum>": the speaker's kick is a pass to that teammate, who goes for it;
// - a kick "b<7 characters>": where the speaker's kick sends the ball, its position and
//   velocity one cycle after the kick, global frame, base 62 (0.05 m and 0.01 m/cycle steps).
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "core/geometry.hpp"

namespace fuzzball::core::msg {

std::string encodeClaim(int cycles);
std::optional<int> decodeClaim(std::string_view text);

std::string encodePass(int receiver_unum);
std::optional<int> decodePass(std::string_view text);  // the receiver, 1..11

struct BallSay {
    Vec2 pos = Vec2::Zero();
    Vec2 vel = Vec2::Zero();
};
std::string encodeBallSay(const BallSay& ball);
std::optional<BallSay> decodeBallSay(std::string_view text);

}  // namespace fuzzball::core::msg
