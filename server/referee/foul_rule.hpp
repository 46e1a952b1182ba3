// Fouls and cards (rcssserver's FoulRef, reference 5.7): every tackle is judged against the
// opponents who have the ball kickable. An intentional foul charges the victim and may earn
// the tackler a card (two yellows make a red, which removes him); an unintentional one, if
// seen, stops the game with foul_charge_X and a free kick for the other team.
#pragma once

#include "server/referee/referee.hpp"

namespace fuzzball::server {

class FoulRule : public Rule {
public:
    void tackleTaken(GameControl& g, RefereeMemory& m, const Player& tackler, bool intentional) override;

private:
    // Yellow (or red) card for the player at World::players index `index`.
    void card(GameControl& g, int index);
};

}  // namespace fuzzball::server
