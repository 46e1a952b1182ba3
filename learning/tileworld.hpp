// The simplified Tileworld of thesis section 3.4: a 20 x 20 grid, one agent, reward
// spikes with short lives and drifting penalty deformations. Each decision is "pursue
// reward i", described by four state variables (distance, value, life expectancy,
// roughness of the path).
#pragma once

#include <array>
#include <cstddef>
#include <random>
#include <vector>

#include "learning/fuzzy_variable.hpp"

namespace fuzzball::learning {

struct TileworldConfig {
    int size = 20;                  // cells per side
    int rewards = 5;
    int deformations = 5;
    double rewardMin = 20.0;        // reward value, uniform
    double rewardMax = 100.0;
    int lifeMin = 5;                // reward life span in steps, uniform integer
    int lifeMax = 15;
    double penaltyMin = -20.0;      // deformation value, uniform
    double penaltyMax = -5.0;
    double driftProbability = 0.1;  // per deformation per step
    double meanLife = 10.0;         // m of L = m - t(r) (3.15)
};

struct Cell {
    int x = 0;
    int y = 0;
    bool operator==(const Cell& o) const { return x == o.x && y == o.y; }
};

struct TileReward {
    Cell pos;
    double value = 0.0;
    int lifespan = 0;
    int age = 0;  // steps it has existed
};

struct Deformation {
    Cell pos;
    double value = 0.0;  // negative
};

class Tileworld {
public:
    static constexpr int kVariables = 4;  // distance, value, life expectancy, roughness
    // Lower end of the roughness labels' range; see fuzzyVariables().
    static constexpr double kRoughnessMin = -6.0;

    // Places agent, rewards and deformations at random cells drawn from rng.
    Tileworld(const TileworldConfig& config, std::mt19937_64& rng);

    const TileworldConfig& config() const { return config_; }
    std::size_t rewardCount() const { return rewards_.size(); }
    const TileReward& reward(std::size_t i) const { return rewards_[i]; }
    const std::vector<Deformation>& deformations() const { return deformations_; }
    Cell agent() const { return agent_; }

    // The crisp state of "pursue reward i": out[0..4) = distance (cells, Euclidean),
    // value, life expectancy m - age, roughness (mean cost of the rectangle spanned by
    // the agent and the reward).
    void observe(std::size_t i, double* out) const;

    // Moves one cell toward reward `target` (the cheapest of the up to three cells in
    // its direction that bring the agent strictly closer), collects any reward it
    // steps on, ages and renews rewards, drifts deformations. Returns the
    // reinforcement: cost of the entered cell plus the value of a reward reached.
    double step(std::size_t target, std::mt19937_64& rng);

    // Sum over deformations of v / (d + 1)^2 (3.14) at a cell: a penalty, <= 0; the
    // reinforcement for entering the cell.
    double cellCost(Cell c) const { return cost_[index(c)]; }
    // Mean cell cost over the rectangle with corners a and b (inclusive).
    double roughness(Cell a, Cell b) const;

    // Testing and replay: put the world into a chosen state (costs are recomputed).
    void setState(Cell agent, std::vector<TileReward> rewards, std::vector<Deformation> deformations);

    // The four fuzzy variables with `labels` labels over the ranges the state
    // variables can take in this world (see tileworld.cpp for the reasoning).
    static std::vector<FuzzyVariable> fuzzyVariables(int labels, const TileworldConfig& config = {});

private:
    std::size_t index(Cell c) const {
        return static_cast<std::size_t>(c.y) * static_cast<std::size_t>(config_.size) +
               static_cast<std::size_t>(c.x);
    }
    bool inside(Cell c) const { return c.x >= 0 && c.y >= 0 && c.x < config_.size && c.y < config_.size; }
    bool occupied(Cell c) const;
    Cell freeCell(std::mt19937_64& rng) const;
    TileReward newReward(std::mt19937_64& rng) const;
    void recomputeCosts();

    TileworldConfig config_;
    Cell agent_;
    std::vector<TileReward> rewards_;
    std::vector<Deformation> deformations_;
    std::vector<double> falloff_;  // 1 / (d + 1)^2 by |dx|, |dy|
    std::vector<double> cost_;     // per cell
    std::vector<double> sat_;      // summed-area table of cost_, (size+1)^2
};

}  // namespace fuzzball::learning
