// The learned ball decision (thesis 3.5.2, 3.6). Each activity (pass, dribble, shoot) has a
// fuzzy state space and a learner; the learner picks the activity's candidate by its decision
// value (Pi(s,a) = sum_k pi q mu for the PHC family, eq. 3.1; Q(s,a) for Q-learning), and the
// activities are compared by that candidate's Q(s,a), the learned expected return, which is
// on one reward scale whatever the activity's candidate or variable count. Each possession's
// outcome (outcome.hpp) updates that activity's learner and adds to its total_reward.
// With heuristic_bonus > 0 the candidate nearest to what the if-else decision would play
// competes with Q(s,a) + heuristic_bonus (heuristically accelerated learning): the team
// starts from the if-else play (its kicks, and its clears) and departs from it where it has
// learned something better. What it learns is the nearest candidate's value.
// Vectors are loaded from DIR/player_NN.yaml at the start and saved atomically at time over,
// on a signal, when the server goes silent and every checkpoint_cycles; with learning off they
// are frozen and never written.
#pragma once

#include <array>
#include <fstream>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "agent/baseline_decision.hpp"
#include "agent/decision.hpp"
#include "agent/learned/ball_features.hpp"
#include "agent/learned/learning_config.hpp"
#include "agent/learned/outcome.hpp"
#include "core/result.hpp"
#include "learning/fuzzy_state_space.hpp"
#include "learning/learner.hpp"
#include "learning/vector_file.hpp"

namespace fuzzball::agent::learned {

// One resolved possession decision, as written to the decisions CSV.
struct PossessionRecord {
    int cycle = 0;
    int unum = 0;
    Activity activity = Activity::Dribble;
    int candidate = 0;
    double value = 0.0;
    Outcome outcome = Outcome::Unresolved;
    std::optional<double> reward;  // none for unresolved
    std::array<int, 3> options{};  // pass, dribble and shoot candidates there were to choose from
    std::optional<bool> heuristic; // played the if-else decision's choice; none without a bonus
};

inline constexpr const char* kDecisionsHeader =
    "cycle,unum,activity,candidate,value,outcome,reward,pass_options,dribble_options,shoot_options,heuristic";

class LearnedDecision : public Decision {
public:
    // Loads DIR/player_NN.yaml when it exists; an error if it is invalid or was learned
    // with another algorithm or label count (it is never overwritten then).
    static core::Result<std::unique_ptr<LearnedDecision>> create(const LearningConfig& config,
                                                                 int unum);

    std::string_view name() const override { return "learned"; }
    void observe(const DecisionContext& ctx) override;
    BallDecision decide(const DecisionContext& ctx) override;
    void executed(const BallDecision& choice, const DecisionContext& ctx) override;
    void shutdown(ShutdownReason reason) override;

    // The three activities' learners, vectors and fuzzy spaces, for tests and tools.
    static constexpr std::array<Activity, 3> kActivities{Activity::Pass, Activity::Dribble,
                                                         Activity::Shoot};
    const learning::Learner& learner(Activity a) const { return *model(a).learner; }
    const learning::FuzzyStateSpace& space(Activity a) const { return model(a).space; }
    learning::AgentVectors vectors() const;
    const std::optional<PossessionRecord>& lastRecord() const { return last_record_; }
    bool pending() const { return pending_.active; }
    bool learning() const { return learning_; }
    const std::string& vectorPath() const { return vector_path_; }
    // Saves now (games + 1 when a game ended); false (and an error logged) on failure.
    bool save(bool game_over);

private:
    struct Model {
        Activity activity;
        learning::FuzzyStateSpace space;
        std::unique_ptr<learning::Learner> learner;
        learning::CandidateSet set;
        std::vector<Candidate> candidates;
    };
    struct Possession {
        bool active = false;
        int model = 0;
        std::size_t index = 0;
        Candidate candidate;
        double value = 0.0;
        PossessionFacts facts;
        PendingMark mark;
        learning::CandidateSet set;
        std::array<int, 3> options{};
        std::optional<bool> heuristic;
    };

    LearnedDecision(const LearningConfig& config, int unum);
    Model& model(Activity a) { return models_[index(a)]; }
    const Model& model(Activity a) const { return models_[index(a)]; }
    static std::size_t index(Activity a) { return a == Activity::Pass ? 0 : a == Activity::Dribble ? 1 : 2; }
    struct Choice {
        std::size_t model = 0;
        std::size_t index = 0;
        double value = 0.0;  // Q(s,a) of the candidate
    };
    void buildCandidates(const skills::WorldView& w);
    std::optional<Choice> chooseActivity();
    // What the if-else decision plays, and the candidate nearest to it (none: no candidate is).
    struct Heuristic {
        BallDecision play;
        std::optional<Choice> choice;
    };
    Heuristic heuristic(const DecisionContext& ctx);
    std::optional<Candidate> candidateFor(const BallDecision& h, const skills::WorldView& w) const;
    static std::size_t addCandidate(Model& m, const Candidate& k);
    void stage(const Choice& choice, const skills::WorldView& w, const std::optional<BallDecision>& if_else);
    double maxNextQ() const;
    void resolve(Outcome o, double max_next_q, double receive_x);
    void record(const PossessionRecord& r);
    void writeSummary();

    LearningConfig config_;
    int unum_;
    bool learning_;
    std::string vector_path_;
    std::int64_t games_ = 0;
    std::array<Model, 3> models_;
    BaselineDecision heuristic_;  // the if-else decision, whose choice gets heuristic_bonus
    Possession staged_;   // chosen by decide(), becomes pending_ in executed()
    Possession pending_;  // waiting for its outcome
    std::mt19937_64 rng_;
    std::optional<PossessionRecord> last_record_;
    std::ofstream records_;
    int last_checkpoint_ = 0;
    long possession_ours_ = 0, possession_theirs_ = 0;
    bool shut_down_ = false;
};

}  // namespace fuzzball::agent::learned
