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

}  // namespace

std::string encodeClaim(int cycles) { return "c" + std::to_string(std::clamp(cycles, 0, 99)); }

std::optional<int> decodeClaim(std::string_view text) {
    if (text.size() < 2 || text.size() > 3 || text[0] != 'c') return std::nullopt;
    int cycles = 0;
    for (const char c : text.substr(1)) {
        if (c < '0' || c > '9') return std::nullopt;
        cycles = cycles * 10 + (c - '0');
    }
    return cycles;
}

std::string encodePass(int receiver_unum) {
    return "p" + std::to_string(std::clamp(receiver_unum, 1, 11));
}

std::optional<int> decodePass(std::string_view text) {
    if (text.size() < 2 || text.size() > 3 || text[0] != 'p') return std::nullopt;
    int unum = 0;
    for (const char c : text.substr(1)) {
        if (c < '0' || c > '9') return std::nullopt;
        unum = unum * 10 + (c - '0');
    }
    if (unum < 1 || unum > 11 || (text.size() == 3 && text[1] == '0')) return std::nullopt;
    return unum;
}

std::string encodeBallSay(const BallSay& ball) {
    std::int64_t n = kX.index(ball.pos.x());
    n = n * kY.count + kY.index(ball.pos.y());
    n = n * kV.count + kV.index(ball.vel.x());
    n = n * kV.count + kV.index(ball.vel.y());
    std::string digits(kBallDigits, '0');
    for (int i = kBallDigits - 1; i >= 0; --i) {
        digits[static_cast<size_t>(i)] = kDigits[static_cast<size_t>(n % 62)];
        n /= 62;
    }
    return "b" + digits;
}

std::optional<BallSay> decodeBallSay(std::string_view text) {
    if (text.size() != 1 + kBallDigits || text[0] != 'b') return std::nullopt;
    std::int64_t n = 0;
    for (const char c : text.substr(1)) {
        const size_t d = kDigits.find(c);
        if (d == std::string_view::npos) return std::nullopt;
        n = n * 62 + static_cast<std::int64_t>(d);
    }
    if (n >= kX.count * kY.count * kV.count * kV.count) return std::nullopt;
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

}  // namespace fuzzball::core::msg
