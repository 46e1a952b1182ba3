// What our players say to each other (say messages of at most 10 characters), written and
// read in one place:
// - a claim "c<cycles>": the speaker reaches the ball in that many cycles (0: it is his);
// - a pass "p<unum>": the speaker's kick is a pass to that teammate, who goes for it;
// - a kick "b<7 characters>": where the speaker's kick sends the ball, its position and
//   velocity one cycle after the kick, global frame, base 62 (0.05 m and 0.01 m/cycle steps);
// - a claim with the ball "c<cycles><sigma><7 characters>" (10 characters, the say limit):
//   the claim's cycles as one base-62 digit (0..61), the ball's uncertainty as one digit (a
//   class of position and one of velocity sigma, rounded up), and the ball as in a kick, as
//   the speaker expects it in the cycle the message is heard (the next one);
// - a claim with opponents "C<cycles>" and then, for one or two opponents, the number (one
//   digit, 1..11) and the position (3 digits, 0.2 m steps), as the speaker expects them in
//   the cycle the message is heard.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/geometry.hpp"

namespace fuzzball::core::msg {

std::string encodeClaim(int cycles);
std::optional<int> decodeClaim(std::string_view text);

std::string encodePass(int receiver_unum);
std::optional<int> decodePass(std::string_view text);  // the receiver, 1..11

struct BallSay {
    Vec2 pos = Vec2::Zero();
    Vec2 vel = Vec2::Zero();
    double pos_sigma_m = 0.05;  // a kick's own noise unless the message says otherwise
    double vel_sigma = 0.05;    // m/cycle
};
std::string encodeBallSay(const BallSay& ball);
std::optional<BallSay> decodeBallSay(std::string_view text);

// decodeClaim reads this one's cycles too; a sigma beyond the largest class says that class.
std::string encodeClaimWithBall(int cycles, const BallSay& ball);
std::optional<BallSay> decodeClaimBall(std::string_view text);

struct PlayerSay {
    int unum = 0;  // 1..11
    Vec2 pos = Vec2::Zero();
};
// At most two players are written; decodeClaim reads this one's cycles too.
std::string encodeClaimWithOpponents(int cycles, const std::vector<PlayerSay>& opponents);
std::vector<PlayerSay> decodeClaimOpponents(std::string_view text);  // empty: not one

}  // namespace fuzzball::core::msg
