// See rcg_stats.hpp.
#include "tools/rcg_stats/rcg_stats.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "core/field.hpp"

namespace fuzzball::tools {

namespace {

using core::PlayMode;
using core::msg::Side;
namespace rcg = core::rcg;

// A touch must be near the ball: kick/tackle/catch bits of players farther away are faults.
constexpr double kTouchRangeM = 2.5;
// A kick counts as a shot when it heads for the goal line within this of the centre ...
constexpr double kShotHalfWidthM = 10.0;
// ... from no farther than this.
constexpr double kShotRangeM = 35.0;

struct Touch {
    const rcg::ShowPlayer* who = nullptr;
};

// The player of this show who kicked, tackled or caught the ball (nearest to it), if any.
// A show is written after the step: the ball was kicked where it was before this cycle's
// move, pos - vel / decay.
Touch touchOf(const rcg::Show& s, double decay) {
    Touch t;
    double best = kTouchRangeM;
    const double bx = s.ball.x_m - s.ball.vx_m_per_cycle / decay;
    const double by = s.ball.y_m - s.ball.vy_m_per_cycle / decay;
    for (const auto& p : s.players) {
        if (!p.connected()) continue;
        if (!p.has(rcg::kKick) && !p.has(rcg::kTackle) && !p.has(rcg::kCatch)) continue;
        const double d = std::min(std::hypot(p.x_m - bx, p.y_m - by),
                                  std::hypot(p.x_m - s.ball.x_m, p.y_m - s.ball.y_m));
        if (d <= best) {
            best = d;
            t.who = &p;
        }
    }
    return t;
}

// Where the ball, as it moves now, crosses the goal line `side` attacks (nothing: it does
// not get there or is too far away).
std::optional<double> goalCrossing(const rcg::ShowBall& b, Side attacker, double decay) {
    const double sign = core::msg::sign(attacker);
    const double x = sign * b.x_m, y = sign * b.y_m, vx = sign * b.vx_m_per_cycle,
                 vy = sign * b.vy_m_per_cycle;
    const double dx = core::field::kHalfLength - x;
    if (vx <= 1e-3 || dx < 0.0 || dx > kShotRangeM) return std::nullopt;
    if (vx / (1.0 - decay) < dx) return std::nullopt;
    return y + vy * dx / vx;
}

PlayMode goalFor(Side s) { return s == Side::Left ? PlayMode::AfterGoal_L : PlayMode::AfterGoal_R; }

// Play mode in force at each show time (the latest record at or before it).
class ModeAt {
public:
    explicit ModeAt(const std::vector<rcg::PlayModeRecord>& m) : modes_(m) {}
    PlayMode at(int time) {
        while (next_ < modes_.size() && modes_[next_].time <= time) current_ = modes_[next_++].mode;
        return current_;
    }

private:
    const std::vector<rcg::PlayModeRecord>& modes_;
    size_t next_ = 0;
    PlayMode current_ = PlayMode::BeforeKickOff;
};

struct Accumulator {
    Accumulator(const StatsOptions& o, GameStats& s, Side side, const core::ServerParams& sp)
        : opt(o), st(s), us(side), decay(sp.ball_decay), goal_half_width(sp.goal_width / 2.0),
          recover_thr(sp.recover_dec_thr * sp.stamina_max) {}
    const StatsOptions& opt;
    GameStats& st;
    Side us;
    double decay;
    double goal_half_width;
    double recover_thr;
    std::optional<Side> last_touch;
    std::optional<Side> pending_shot;  // an on-target shot still under way, by this side
    int possession_cycles = 0, own = 0, mid = 0, their = 0;
    std::map<std::pair<int, int>, int> close_runs;  // our field-player pairs: cycles close

    void shot(const rcg::Show& s, Side by) {
        const auto y = goalCrossing(s.ball, by, decay);
        if (!y || std::abs(*y) > kShotHalfWidthM) return;
        const bool ours = by == us;
        (ours ? st.shots_for : st.shots_against)++;
        if (std::abs(*y) < goal_half_width) {
            (ours ? st.on_target_for : st.on_target_against)++;
            pending_shot = by;
        }
    }
    void resolveShot(PlayMode mode, bool touched) {
        if (!pending_shot) return;
        if (mode == goalFor(*pending_shot)) {
            pending_shot.reset();
            return;
        }
        if (mode != PlayMode::PlayOn || touched) {
            if (*pending_shot != us) ++st.saves;
            pending_shot.reset();
        }
    }
    void clumping(const rcg::Show& s);
    void cycle(const rcg::Show& s, PlayMode mode);
};

void Accumulator::clumping(const rcg::Show& s) {
    std::vector<const rcg::ShowPlayer*> field;
    for (const auto& p : s.players)
        if (p.connected() && p.side == us && !p.has(rcg::kGoalie)) field.push_back(&p);
    for (size_t i = 0; i < field.size(); ++i) {
        for (size_t j = i + 1; j < field.size(); ++j) {
            int& run = close_runs[{field[i]->unum, field[j]->unum}];
            const double d = std::hypot(field[i]->x_m - field[j]->x_m, field[i]->y_m - field[j]->y_m);
            run = d < opt.clump_distance_m ? run + 1 : 0;
            if (run == opt.clump_cycles + 1) ++st.clumps;
        }
    }
}

void Accumulator::cycle(const rcg::Show& s, PlayMode mode) {
    const Touch t = touchOf(s, decay);
    // A shot that just ended: at this show a goal, a stoppage or another player's touch.
    resolveShot(mode, t.who != nullptr);
    if (mode != PlayMode::PlayOn) {
        for (auto& [pair, run] : close_runs) run = 0;
        return;
    }
    ++st.play_on_cycles;
    if (t.who) {
        last_touch = t.who->side;
        if (!t.who->has(rcg::kCatch)) shot(s, t.who->side);
    }
    if (last_touch == us) ++possession_cycles;
    const double x = us == Side::Left ? s.ball.x_m : -s.ball.x_m;
    const double third = core::field::kHalfLength / 3.0;  // thirds of the pitch: +-17.5 m
    (x < -third ? own : x > third ? their : mid)++;
    clumping(s);
    for (const auto& p : s.players) {
        if (!p.connected() || p.side != us || p.has(rcg::kGoalie)) continue;
        st.min_stamina = std::min(st.min_stamina, p.stamina);
        if (p.stamina < recover_thr) ++st.low_stamina_cycles;
    }
}

}  // namespace

core::Result<GameStats> computeStats(const rcg::GameLog& log, const StatsOptions& opt) {
    if (log.teams.empty()) return core::Error{"the log has no team record"};
    const rcg::TeamRecord& final = log.teams.back();
    GameStats st;
    if (final.left == opt.team) st.left = true;
    else if (final.right == opt.team) st.left = false;
    else return core::Error{"team '" + opt.team + "' played neither side (" + final.left + ", " + final.right + ")"};
    st.us = opt.team;
    st.them = st.left ? final.right : final.left;
    st.goals_for = st.left ? final.left_score : final.right_score;
    st.goals_against = st.left ? final.right_score : final.left_score;
    const core::ServerParams sp = log.server_params.value_or(core::ServerParams{});
    st.min_stamina = sp.stamina_max;
    Accumulator acc(opt, st, st.left ? Side::Left : Side::Right, sp);
    ModeAt modes(log.play_modes);
    for (const rcg::Show& s : log.shows) {
        st.cycles = std::max(st.cycles, s.time);
        acc.cycle(s, modes.at(s.time));
    }
    const double n = std::max(1, st.play_on_cycles);
    st.possession = acc.possession_cycles / n;
    st.ball_own_third = acc.own / n;
    st.ball_mid_third = acc.mid / n;
    st.ball_their_third = acc.their / n;
    return st;
}

std::string csvHeader() {
    return "us,them,side,cycles,goals_for,goals_against,shots_for,shots_against,on_target_for,"
           "on_target_against,saves,save_rate,possession,ball_own_third,ball_mid_third,"
           "ball_their_third,clumps,min_stamina,low_stamina_cycles";
}

std::string csvRow(const GameStats& s) {
    std::ostringstream o;
    o.precision(3);
    o << s.us << ',' << s.them << ',' << (s.left ? 'l' : 'r') << ',' << s.cycles << ','
      << s.goals_for << ',' << s.goals_against << ',' << s.shots_for << ',' << s.shots_against
      << ',' << s.on_target_for << ',' << s.on_target_against << ',' << s.saves << ','
      << s.saveRate() << ',' << s.possession << ',' << s.ball_own_third << ','
      << s.ball_mid_third << ',' << s.ball_their_third << ',' << s.clumps << ','
      << std::lround(s.min_stamina) << ',' << s.low_stamina_cycles;
    return o.str();
}

}  // namespace fuzzball::tools
