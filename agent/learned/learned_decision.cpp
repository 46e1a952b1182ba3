// See learned_decision.hpp.
#include "agent/learned/learned_decision.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>

#include "agent/ball_fallback.hpp"
#include "agent/log.hpp"
#include "core/field.hpp"
#include "learning/learner_factory.hpp"

namespace fuzzball::agent::learned {

namespace fs = std::filesystem;
using learning::FuzzyStateSpace;
using learning::FuzzyVariable;

namespace {

FuzzyStateSpace spaceOf(Activity a, const LearningConfig& c) {
    const int l = c.labels;
    switch (a) {
        case Activity::Pass:
            return FuzzyStateSpace({FuzzyVariable("opponents", c.pass.opponents.min, c.pass.opponents.max, l),
                                    FuzzyVariable("distance_m", c.pass.distance_m.min, c.pass.distance_m.max, l),
                                    FuzzyVariable("forward_m", c.pass.forward_m.min, c.pass.forward_m.max, l)});
        case Activity::Dribble: {
            std::vector<FuzzyVariable> v{
                FuzzyVariable("opponents", c.dribble.opponents.min, c.dribble.opponents.max, l),
                FuzzyVariable("goal_angle_deg", c.dribble.goal_angle_deg.min, c.dribble.goal_angle_deg.max, l)};
            if (c.dribble.field_position)
                v.emplace_back("field_x_m", c.dribble.field_x_m.min, c.dribble.field_x_m.max, l);
            if (c.dribble.pressure)
                v.emplace_back("pressure_m", c.dribble.pressure_m.min, c.dribble.pressure_m.max, l);
            return FuzzyStateSpace(std::move(v));
        }
        default:
            return FuzzyStateSpace(
                {FuzzyVariable("opponents", c.shoot.opponents.min, c.shoot.opponents.max, l),
                 FuzzyVariable("goalie_dy_m", c.shoot.goalie_dy_m.min, c.shoot.goalie_dy_m.max, l),
                 FuzzyVariable("distance_m", c.shoot.distance_m.min, c.shoot.distance_m.max, l)});
    }
}

std::size_t actionsOf(Activity a) {
    return a == Activity::Pass ? kPassActions : a == Activity::Dribble ? kDribbleDirections : kShootPoints;
}

// Every crisp state's memberships add up to labels^(variables - 1) (mu_k is the mean of
// the variables' memberships), so Q(s,a) = sum_k q(k) mu_k(s,a) starts at initial_return for
// every candidate of every activity only if q(k) starts at initial_return over that mass.
learning::LearnerParams paramsFor(const FuzzyStateSpace& space, const LearningConfig& c) {
    learning::LearnerParams p = c.learner;
    p.initialQ = c.initial_return / std::pow(space.labels(), space.variables() - 1);
    return p;
}

// Equal up to rounding: fresh vectors give the same Q to every candidate, and the last bits
// of a sum must not decide between activities.
bool sameValue(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(a)); }

std::string twoDigits(int n) {
    char b[16];
    std::snprintf(b, sizeof b, "%02d", n);
    return b;
}

}  // namespace

LearnedDecision::LearnedDecision(const LearningConfig& config, int unum)
    : config_(config), unum_(unum), learning_(config.learning),
      models_{Model{Activity::Pass, spaceOf(Activity::Pass, config), nullptr, learning::CandidateSet(), {}},
              Model{Activity::Dribble, spaceOf(Activity::Dribble, config), nullptr, learning::CandidateSet(), {}},
              Model{Activity::Shoot, spaceOf(Activity::Shoot, config), nullptr, learning::CandidateSet(), {}}},
      heuristic_(config.team),
      rng_(static_cast<std::uint64_t>(config.seed) * 1000003u + static_cast<std::uint64_t>(unum)) {
    for (Model& m : models_) {
        m.learner = learning::makeLearner(config.algorithm, m.space.labels(), m.space.variables(),
                                          actionsOf(m.activity), paramsFor(m.space, config));
        m.set = learning::CandidateSet(m.space.size(), 0);
        m.candidates.reserve(16);
    }
    if (!config.vectors_dir.empty())
        vector_path_ = (fs::path(config.vectors_dir) / ("player_" + twoDigits(unum) + ".yaml")).string();
}

core::Result<std::unique_ptr<LearnedDecision>> LearnedDecision::create(const LearningConfig& config,
                                                                       int unum) {
    std::unique_ptr<LearnedDecision> d;
    try {
        d.reset(new LearnedDecision(config, unum));
    } catch (const std::exception& e) {
        return core::makeError(config.file + ": " + e.what());
    }
    if (!d->vector_path_.empty() && fs::exists(d->vector_path_)) {
        try {
            const learning::AgentVectors v = learning::loadVectors(d->vector_path_);
            for (Model& m : d->models_) {
                const std::string name(activityName(m.activity));
                const auto it = v.activities.find(name);
                if (it == v.activities.end())
                    return core::makeError(d->vector_path_ + ": no activity '" + name + "'");
                try {
                    m.learner->setVectors(it->second);
                } catch (const std::exception& e) {
                    return core::makeError(d->vector_path_ + ": activities." + name + ": " + e.what() +
                                           " (config " + config.file + " wants " + config.algorithm +
                                           " with " + std::to_string(config.labels) + " labels)");
                }
                // total_reward is this game's sum (the WSS expertness): it starts at 0.
                m.learner->resetTotalReward();
            }
            d->games_ = v.games;
        } catch (const std::exception& e) {
            return core::makeError(e.what());
        }
    }
    if (!config.decisions_dir.empty()) {
        std::error_code ec;
        fs::create_directories(config.decisions_dir, ec);
        const std::string path = (fs::path(config.decisions_dir) / ("player_" + twoDigits(unum) + ".csv")).string();
        const bool fresh = !fs::exists(path) || fs::file_size(path, ec) == 0;
        d->records_.open(path, std::ios::app);
        if (!d->records_) return core::makeError(path + ": cannot open for writing");
        if (fresh) d->records_ << kDecisionsHeader << '\n';
    }
    return d;
}

learning::AgentVectors LearnedDecision::vectors() const {
    learning::AgentVectors v;
    v.team = "Fuzzball";
    v.unum = unum_;
    v.games = games_;
    for (const Model& m : models_) v.activities[std::string(activityName(m.activity))] = m.learner->vectors();
    return v;
}

bool LearnedDecision::save(bool game_over) {
    if (!learning_ || vector_path_.empty()) return false;
    if (game_over) ++games_;
    try {
        std::error_code ec;
        fs::create_directories(fs::path(vector_path_).parent_path(), ec);
        learning::saveVectors(vector_path_, vectors());
        return true;
    } catch (const std::exception& e) {
        logger("agent")->error("learned {}: saving vectors failed: {}", unum_, e.what());
        return false;
    }
}

void LearnedDecision::buildCandidates(const skills::WorldView& w) {
    passCandidates(w, config_.pass, config_.team.options, models_[0].candidates);
    dribbleCandidates(w, config_.dribble, models_[1].candidates);
    shootCandidates(w, config_.shoot, models_[2].candidates);
    for (Model& m : models_) {
        m.set.resize(m.candidates.size());
        for (std::size_t i = 0; i < m.candidates.size(); ++i) {
            m.space.fill(m.set, i, m.candidates[i].crisp.data());
            m.set.setAction(i, m.candidates[i].action);
        }
    }
}

void LearnedDecision::observe(const DecisionContext& ctx) {
    const GameEvents& e = ctx.events;
    if (ctx.view.goalie) learning_ = false;  // the goalie does not learn (thesis 4.2)
    if (e.mode == core::PlayMode::PlayOn) {
        if (e.owner == BallOwner::Self || e.owner == BallOwner::Teammate) ++possession_ours_;
        else if (e.owner == BallOwner::Opponent) ++possession_theirs_;
    }
    if (pending_.active) {
        if (auto o = detectOutcome(pending_.mark, e, ctx.view.side, config_.outcome_timeout_cycles)) {
            const double x = *o == Outcome::GoalFor ? core::field::kHalfLength : ctx.view.ball.pos.x();
            resolve(*o, 0.0, x);
        }
    }
    if (learning_ && config_.checkpoint_cycles > 0 && e.time - last_checkpoint_ >= config_.checkpoint_cycles) {
        last_checkpoint_ = e.time;
        save(false);
        if (records_) records_.flush();
    }
}

BallDecision LearnedDecision::decide(const DecisionContext& ctx) {
    const skills::WorldView& w = ctx.view;
    buildCandidates(w);
    if (pending_.active) resolve(Outcome::Self, maxNextQ(), w.ball.pos.x());

    // Pressed in our third with no safe pass, or with no safe option at all: clear or hold,
    // as the if-else decision does. Not a learned choice, so no possession starts.
    const bool must_clear = models_[0].set.empty() && w.ball.pos.x() < config_.team.own_area_clear_x &&
                            isPressed(w, config_.team.pressed_m);
    std::optional<Choice> choice = must_clear ? std::nullopt : chooseActivity();
    std::optional<bool> followed;
    std::optional<BallDecision> if_else;
    if (!must_clear && config_.heuristic_bonus > 0.0) {
        const Heuristic h = heuristic(ctx);
        // The if-else decision's clears (pressed in our third with nothing safe) are kept: they
        // are not a learned choice, as above.
        if (h.play.activity == Activity::Clear) {
            staged_.active = false;
            return h.play;
        }
        if (h.choice && (!choice || h.choice->value + config_.heuristic_bonus > choice->value)) choice = h.choice;
        followed = h.choice && choice && h.choice->model == choice->model && h.choice->index == choice->index;
        if (*followed) if_else = h.play;
    }
    if (!choice) {
        staged_.active = false;
        return must_clear ? clearDecision(w) : nothingSafeDecision(w);
    }
    stage(*choice, w, if_else);
    staged_.heuristic = followed;
    const Model& m = models_[choice->model];
    BallDecision d;
    d.activity = m.activity;
    d.candidate = staged_.candidate.id;
    d.target = staged_.candidate.target;
    d.end_speed = staged_.candidate.end_speed;
    d.value = choice->value;
    return d;
}

// Keeps the choice for executed(). When it is the if-else decision's, the kick is that
// decision's own (its target and speed: a through pass, one of its 16 dribble directions),
// learned as the nearest candidate.
void LearnedDecision::stage(const Choice& choice, const skills::WorldView& w,
                            const std::optional<BallDecision>& if_else) {
    const Model& m = models_[choice.model];
    staged_.active = true;
    staged_.model = static_cast<int>(choice.model);
    staged_.index = choice.index;
    staged_.candidate = m.candidates[choice.index];
    if (if_else) {
        staged_.candidate.target = if_else->target;
        staged_.candidate.end_speed = if_else->end_speed;
        staged_.candidate.dir_rad = core::angleOf(if_else->target - w.ball.pos);
    }
    staged_.value = choice.value;
    staged_.facts.activity = m.activity;
    staged_.facts.kick_x = w.ball.pos.x();
    const double to_goal = core::angleOf(skills::WorldView::theirGoal() - w.self.pos);
    staged_.facts.goal_cos = std::cos(core::normalizeAngle(staged_.candidate.dir_rad - to_goal));
    staged_.set = m.set;  // the decision's candidates, kept for the update (reuses capacity)
    for (std::size_t i = 0; i < models_.size(); ++i) staged_.options[i] = static_cast<int>(models_[i].set.size());
}

double LearnedDecision::maxNextQ() const {
    double best = -std::numeric_limits<double>::infinity();
    for (const Model& m : models_)
        if (!m.set.empty()) best = std::max(best, m.learner->maxQ(m.set));
    return std::isfinite(best) ? best : 0.0;
}

// Each activity's learner picks its candidate (PHC by Pi(s,a), eq. 3.1; Q-learning by Q);
// the activities are then compared by that candidate's Q(s,a), the learned expected return
// in reward units. Pi is not comparable across activities: it is normalised over however
// many candidates the activity has. Ties go to a draw, so no activity is preferred by rank.
std::optional<LearnedDecision::Choice> LearnedDecision::chooseActivity() {
    std::optional<Choice> best;
    int tied = 0;
    for (std::size_t mi = 0; mi < models_.size(); ++mi) {
        Model& m = models_[mi];
        if (m.set.empty()) continue;
        const std::size_t i = m.learner->choose(m.set, rng_);
        const Choice c{mi, i, m.learner->qValue(m.set.mu(i))};
        if (!best || (!sameValue(c.value, best->value) && c.value > best->value)) {
            best = c;
            tied = 1;
        } else if (sameValue(c.value, best->value) &&
                   std::uniform_int_distribution<int>(0, tied++)(rng_) == 0) {
            best = c;  // reservoir draw: each of the tied activities equally likely
        }
    }
    return best;
}

namespace {

// The candidate of `candidates` nearest to the if-else decision's choice `h`: the same
// receiver, the nearest goal point, the nearest of the 8 dribble directions (the if-else
// decision dribbles in 16, relative to the goal). None when nothing is near enough.
std::optional<std::size_t> nearestCandidate(const std::vector<Candidate>& candidates, const BallDecision& h,
                                            const core::Vec2& me, double point_spacing_m) {
    std::optional<std::size_t> best;
    double best_gap = 0.0;
    const double h_dir = core::angleOf(h.target - me);
    for (std::size_t i = 0; i < candidates.size(); ++i) {
        const Candidate& c = candidates[i];
        double gap = 0.0, limit = 0.0;
        if (h.activity == Activity::Pass) {
            gap = c.id == h.candidate ? 0.0 : 1.0;
        } else if (h.activity == Activity::Shoot) {
            gap = std::abs(c.target.y() - h.target.y());
            limit = point_spacing_m / 2.0 + 1e-9;
        } else {
            gap = std::abs(core::normalizeAngle(c.dir_rad - h_dir));
            limit = core::deg2rad(22.5) + 1e-9;
        }
        if (gap <= limit && (!best || gap < best_gap)) {
            best = i;
            best_gap = gap;
        }
    }
    return best;
}

}  // namespace

// The if-else decision's kick as a candidate of its activity, with its own state variables.
std::optional<Candidate> LearnedDecision::candidateFor(const BallDecision& h, const skills::WorldView& w) const {
    switch (h.activity) {
        case Activity::Pass:
            if (h.candidate < 2 || h.candidate > 1 + kPassActions) return std::nullopt;
            return passCandidate(w, config_.pass, h.candidate, h.target, h.end_speed);
        case Activity::Dribble: {
            const double dir = core::angleOf(h.target - w.self.pos);
            return dribbleCandidate(w, config_.dribble, dir, nearestDribbleIndex(dir));
        }
        case Activity::Shoot:
            return shotCandidate(w, config_.shoot, h.target,
                                 nearestShootIndex(h.target.y(), config_.shoot.point_spacing_m));
        default:
            return std::nullopt;
    }
}

std::size_t LearnedDecision::addCandidate(Model& m, const Candidate& k) {
    m.candidates.push_back(k);
    const std::size_t n = m.candidates.size();
    m.set.resize(n);  // keeps the rows' memberships, resets their action ids
    for (std::size_t i = 0; i < n; ++i) m.set.setAction(i, m.candidates[i].action);
    m.space.fill(m.set, n - 1, k.crisp.data());
    return n - 1;
}

LearnedDecision::Heuristic LearnedDecision::heuristic(const DecisionContext& ctx) {
    Heuristic h{heuristic_.decide(ctx), std::nullopt};
    const Activity a = h.play.activity;
    if (a != Activity::Pass && a != Activity::Dribble && a != Activity::Shoot) return h;
    const std::size_t mi = index(a);
    Model& m = models_[mi];
    std::optional<std::size_t> i =
        nearestCandidate(m.candidates, h.play, ctx.view.self.pos, config_.shoot.point_spacing_m);
    // No candidate is near it (the candidate filters are not the if-else decision's): the
    // kick joins its activity's candidates, so that its outcome is learned too.
    if (!i) {
        if (const std::optional<Candidate> k = candidateFor(h.play, ctx.view)) i = addCandidate(m, *k);
    }
    if (i) h.choice = Choice{mi, *i, m.learner->qValue(m.set.mu(*i))};
    return h;
}

void LearnedDecision::executed(const BallDecision& choice, const DecisionContext& ctx) {
    if (!staged_.active) return;
    const Model& m = models_[static_cast<std::size_t>(staged_.model)];
    if (choice.activity != m.activity || choice.candidate != staged_.candidate.id) {
        staged_.active = false;  // the brain carried out something else
        return;
    }
    staged_.mark.kick_time = ctx.view.time;
    staged_.mark.our_score = ctx.events.our_score;
    staged_.mark.their_score = ctx.events.their_score;
    std::swap(pending_.active, staged_.active);
    pending_.model = staged_.model;
    pending_.index = staged_.index;
    pending_.candidate = staged_.candidate;
    pending_.value = staged_.value;
    pending_.facts = staged_.facts;
    pending_.mark = staged_.mark;
    pending_.options = staged_.options;
    pending_.heuristic = staged_.heuristic;
    std::swap(pending_.set, staged_.set);
    staged_.active = false;
}

void LearnedDecision::resolve(Outcome o, double max_next_q, double receive_x) {
    if (!pending_.active) return;
    pending_.active = false;
    Model& m = models_[static_cast<std::size_t>(pending_.model)];
    PossessionRecord r;
    r.cycle = pending_.mark.kick_time;
    r.unum = unum_;
    r.activity = m.activity;
    r.candidate = pending_.candidate.id;
    r.value = pending_.value;
    r.outcome = o;
    r.reward = rewardFor(pending_.facts, o, receive_x, config_.rewards);
    r.options = pending_.options;
    r.heuristic = pending_.heuristic;
    if (r.reward && learning_)
        m.learner->update(pending_.set, pending_.index, *r.reward, isTerminal(o) ? 0.0 : max_next_q);
    record(r);
}

void LearnedDecision::record(const PossessionRecord& r) {
    last_record_ = r;
    if (!records_) return;
    records_ << r.cycle << ',' << r.unum << ',' << activityName(r.activity) << ',' << r.candidate << ','
             << r.value << ',' << outcomeName(r.outcome) << ',';
    if (r.reward) records_ << *r.reward;
    records_ << ',' << r.options[0] << ',' << r.options[1] << ',' << r.options[2] << ',';
    if (r.heuristic) records_ << (*r.heuristic ? 1 : 0);
    records_ << '\n';
}

void LearnedDecision::writeSummary() {
    if (config_.decisions_dir.empty()) return;
    const std::string path =
        (fs::path(config_.decisions_dir) / ("player_" + twoDigits(unum_) + ".possession")).string();
    std::ofstream f(path, std::ios::trunc);
    f << possession_ours_ << ' ' << possession_theirs_ << '\n';
}

void LearnedDecision::shutdown(ShutdownReason reason) {
    if (shut_down_) return;
    shut_down_ = true;
    resolve(Outcome::Unresolved, 0.0, 0.0);
    save(reason == ShutdownReason::TimeOver);
    if (records_) records_.flush();
    writeSummary();
}

}  // namespace fuzzball::agent::learned
