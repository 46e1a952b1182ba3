// Hand-built situations for the learned decision's tests: a team-frame WorldView (left
// side, so team frame = global) and the GameEvents of the same cycle, plus a temporary
// folder and hand-computed fuzzy memberships (independent of learning/'s code).
#pragma once

#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "agent/decision.hpp"
#include "agent/game_events.hpp"
#include "core/params.hpp"
#include "skills/world_view.hpp"

namespace fuzzball::test {

using core::Vec2;

struct Scene {
    core::ServerParams sp;
    core::PlayerType type;
    skills::WorldView view;
    agent::GameEvents events;

    Scene() {
        type = core::defaultPlayerType(sp);
        view.sp = &sp;
        view.self_type = &type;
        view.mode = core::PlayMode::PlayOn;
        view.side = core::msg::Side::Left;
        view.unum = 7;
        view.self.localized = true;
        view.ball.known = true;
        view.ball.pos_age_cycles = 0;
        events.mode = events.previous_mode = core::PlayMode::PlayOn;
        events.owner = agent::BallOwner::Self;
    }
    Scene(const Scene&) = delete;
    Scene& operator=(const Scene&) = delete;

    // Self and the ball at p (kickable).
    void at(const Vec2& p) {
        view.self.pos = p;
        view.ball.pos = p;
    }
    void teammate(int unum, const Vec2& p, int age = 0, bool goalie = false) {
        wm::PlayerState s;
        s.side = core::msg::Side::Left;
        s.unum = unum;
        s.pos = p;
        s.age_cycles = age;
        s.goalie = goalie;
        view.teammates.push_back(s);
    }
    void opponent(const Vec2& p, bool goalie = false) {
        wm::PlayerState s;
        s.side = core::msg::Side::Right;
        s.unum = static_cast<int>(view.opponents.size()) + 1;
        s.pos = p;
        s.age_cycles = 0;
        s.goalie = goalie;
        view.opponents.push_back(s);
    }
    void time(int t) {
        view.time = t;
        events.time = t;
    }
    // The ball is controlled by `who` from now on.
    void owner(agent::BallOwner who, int unum = 0) {
        events.owner = who;
        events.owner_unum = unum;
        events.owner_since = events.time;
    }
    void mode(core::PlayMode m) {
        events.previous_mode = events.mode;
        events.mode = m;
        events.mode_changed = true;
        view.mode = m;
    }
    agent::DecisionContext ctx() const { return agent::DecisionContext{view, events}; }
};

// Memberships of x in 3 evenly spaced triangular labels over [lo, hi], by hand.
inline std::array<double, 3> labels3(double x, double lo, double hi) {
    const double w = (hi - lo) / 2.0;
    std::array<double, 3> m{};
    for (int l = 0; l < 3; ++l) {
        const double c = lo + l * w;
        double v = 1.0 - std::abs(std::clamp(x, lo, hi) - c) / w;
        m[static_cast<size_t>(l)] = std::max(0.0, v);
    }
    return m;
}

// mu_k = mean over variables of the membership in k's label (variable 0 least significant).
inline std::vector<double> muOf(const std::vector<std::array<double, 3>>& vars) {
    size_t k_count = 1;
    for (size_t i = 0; i < vars.size(); ++i) k_count *= 3;
    std::vector<double> mu(k_count, 0.0);
    for (size_t k = 0; k < k_count; ++k) {
        size_t rest = k;
        double sum = 0.0;
        for (const auto& v : vars) {
            sum += v[rest % 3];
            rest /= 3;
        }
        mu[k] = sum / static_cast<double>(vars.size());
    }
    return mu;
}

inline double dot(const std::vector<double>& a, const std::vector<double>& b) {
    double s = 0.0;
    for (size_t i = 0; i < a.size(); ++i) s += a[i] * b[i];
    return s;
}

class TempDir {
public:
    explicit TempDir(const std::string& tag) {
        std::string t = (std::filesystem::temp_directory_path() / ("fuzzball-" + tag + "-XXXXXX")).string();
        if (!::mkdtemp(t.data())) throw std::runtime_error("mkdtemp failed");
        path_ = t;
    }
    ~TempDir() {
        std::error_code ec;
        std::filesystem::remove_all(path_, ec);
    }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
    std::string str() const { return path_.string(); }
    std::string file(const std::string& name) const { return (path_ / name).string(); }

private:
    std::filesystem::path path_;
};

}  // namespace fuzzball::test
