// See team_say.hpp.
#include "core/messages/team_say.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace fuzzball::core::msg {

namespace {

constexpr std::string_view kDigits = "0123456789abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ";
constexpr int kBallDigits = 7;

// A value on a grid of `step` from `lo`, with `count` points.
struct Grid {
    double lo;
    double step;
    std::int64_t count;
    std::int64_t index(double v) const {
        return std::clamp<std::int64_t>(std::llround((v - lo) / step), 0, count - 1);
    }
    double value(std::int64_t i) const { return lo + step * static_cast<double>(i); }
};
constexpr Grid kX{-53.0, 0.05, 2121};
constexpr Grid kY{-35.0, 0.05, 1401};
constexpr Grid kV{-3.0, 0.01, 601};
// The uncertainty classes of a claim's ball: position (m) and velocity (m/cycle) sigma.
constexpr double kPosSigmas[] = {0.05, 0.1, 0.2, 0.4, 0.8, 1.6, 3.2, 6.4};
constexpr double kVelSigmas[] = {0.02, 0.04, 0.08, 0.16, 0.32, 0.64, 1.28};
constexpr int kPosClasses = 8, kVelClasses = 7;
constexpr int kClaimBallSize = 3 + kBallDigits;
constexpr Grid kPX{-53.0, 0.2, 531};
constexpr Grid kPY{-35.0, 0.2, 351};
constexpr int kPlayerDigits = 4;  // the number, then 3 for the position (531 x 351 < 62^3)

template <int N>
int classOf(const double (&sigmas)[N], double sigma) {
    for (int i = 0; i < N; ++i)
        if (sigma <= sigmas[i]) return i;
    return N - 1;
}

int digitValue(char c) {
    const size_t d = kDigits.find(c);
    return d == std::string_view::npos ? -1 : static_cast<int>(d);
}

// n as `count` base-62 digits, most significant first; and back (nothing on a non-digit).
std::string toDigits(std::int64_t n, int count) {
    std::string digits(static_cast<size_t>(count), '0');
    for (int i = count - 1; i >= 0; --i) {
        digits[static_cast<size_t>(i)] = kDigits[static_cast<size_t>(n % 62)];
        n /= 62;
    }
    return digits;
}

std::optional<std::int64_t> fromDigits(std::string_view digits) {
    std::int64_t n = 0;
    for (const char c : digits) {
        const int d = digitValue(c);
        if (d < 0) return std::nullopt;
        n = n * 62 + d;
    }
    return n;
}

std::string packBall(const BallSay& ball) {
    std::int64_t n = kX.index(ball.pos.x());
    n = n * kY.count + kY.index(ball.pos.y());
    n = n * kV.count + kV.index(ball.vel.x());
    n = n * kV.count + kV.index(ball.vel.y());
    return toDigits(n, kBallDigits);
}

std::optional<BallSay> unpackBall(std::string_view digits) {
    if (digits.size() != kBallDigits) return std::nullopt;
    const std::optional<std::int64_t> packed = fromDigits(digits);
    if (!packed || *packed >= kX.count * kY.count * kV.count * kV.count) return std::nullopt;
    std::int64_t n = *packed;
    BallSay b;
    const double vy = kV.value(n % kV.count);
    n /= kV.count;
    const double vx = kV.value(n % kV.count);
    n /= kV.count;
    const double y = kY.value(n % kY.count);
    b.pos = Vec2(kX.value(n / kY.count), y);
    b.vel = Vec2(vx, vy);
    return b;
}

// The number after a one-letter tag ("c12", "p7"): one or two digits and nothing else.
std::optional<int> taggedNumber(std::string_view text, char tag) {
    if (text.size() < 2 || text.size() > 3 || text[0] != tag) return std::nullopt;
    int n = 0;
    for (const char c : text.substr(1)) {
        if (c < '0' || c > '9') return std::nullopt;
        n = n * 10 + (c - '0');
    }
    return n;
}

}  // namespace

std::string encodeClaim(int cycles) { return "c" + std::to_string(std::clamp(cycles, 0, 99)); }

std::optional<int> decodeClaim(std::string_view text) {
    if (text.size() == kClaimBallSize && text[0] == 'c') {
        if (!decodeClaimBall(text)) return std::nullopt;
        return digitValue(text[1]);
    }
    if (!text.empty() && text[0] == 'C') {
        if (decodeClaimOpponents(text).empty()) return std::nullopt;
        return digitValue(text[1]);
    }
    return taggedNumber(text, 'c');
}

std::string encodePass(int receiver_unum) {
    return "p" + std::to_string(std::clamp(receiver_unum, 1, 11));
}

std::optional<int> decodePass(std::string_view text) {
    const std::optional<int> unum = taggedNumber(text, 'p');
    if (!unum || *unum < 1 || *unum > 11 || (text.size() == 3 && text[1] == '0')) return std::nullopt;
    return unum;
}

std::string encodeBallSay(const BallSay& ball) { return "b" + packBall(ball); }

std::optional<BallSay> decodeBallSay(std::string_view text) {
    if (text.size() != 1 + kBallDigits || text[0] != 'b') return std::nullopt;
    return unpackBall(text.substr(1));
}

std::string encodeClaimWithBall(int cycles, const BallSay& ball) {
    const int sigma = classOf(kPosSigmas, ball.pos_sigma_m) * kVelClasses + classOf(kVelSigmas, ball.vel_sigma);
    std::string text = "c";
    text += kDigits[static_cast<size_t>(std::clamp(cycles, 0, 61))];
    text += kDigits[static_cast<size_t>(sigma)];
    return text + packBall(ball);
}

std::optional<BallSay> decodeClaimBall(std::string_view text) {
    if (text.size() != kClaimBallSize || text[0] != 'c' || digitValue(text[1]) < 0) return std::nullopt;
    const int sigma = digitValue(text[2]);
    if (sigma < 0 || sigma >= kPosClasses * kVelClasses) return std::nullopt;
    std::optional<BallSay> b = unpackBall(text.substr(3));
    if (!b) return std::nullopt;
    b->pos_sigma_m = kPosSigmas[sigma / kVelClasses];
    b->vel_sigma = kVelSigmas[sigma % kVelClasses];
    return b;
}

std::string encodeClaimWithOpponents(int cycles, const std::vector<PlayerSay>& opponents) {
    std::string text = "C";
    text += kDigits[static_cast<size_t>(std::clamp(cycles, 0, 61))];
    for (size_t i = 0; i < opponents.size() && i < 2; ++i) {
        const PlayerSay& p = opponents[i];
        text += kDigits[static_cast<size_t>(std::clamp(p.unum, 1, 11))];
        text += toDigits(kPX.index(p.pos.x()) * kPY.count + kPY.index(p.pos.y()), kPlayerDigits - 1);
    }
    return text;
}

std::vector<PlayerSay> decodeClaimOpponents(std::string_view text) {
    const size_t n_players = text.size() < 2 ? 0 : (text.size() - 2) / kPlayerDigits;
    if (text.size() < 2 || text[0] != 'C' || digitValue(text[1]) < 0 || n_players < 1 || n_players > 2 ||
        text.size() != 2 + n_players * kPlayerDigits)
        return {};
    std::vector<PlayerSay> out;
    for (size_t i = 0; i < n_players; ++i) {
        const std::string_view f = text.substr(2 + i * kPlayerDigits, kPlayerDigits);
        PlayerSay p;
        p.unum = digitValue(f[0]);
        if (p.unum < 1 || p.unum > 11) return {};
        const std::optional<std::int64_t> n = fromDigits(f.substr(1));
        if (!n || *n >= kPX.count * kPY.count) return {};
        p.pos = Vec2(kPX.value(*n / kPY.count), kPY.value(*n % kPY.count));
        out.push_back(p);
    }
    return out;
}

}  // namespace fuzzball::core::msg
