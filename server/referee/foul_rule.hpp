// Fouls and cards (rcssserver 19's FoulRef and checkFoul, reference 5.7): a successful tackle
// in a playable mode is judged against every opponent who has the ball kickable. An
// intentional foul charges him (foul_cycles) and is seen with the tackler's
// foul_detect_probability; an opponent who dashed into the tackle (in front of the tackler
// on his way to the ball, facing it) makes a seen intentional foul a yellow card (red with
// red_card_probability), and an unintentional one is seen with the same probability (yellow
// with red_card_probability). A seen foul stops the game: foul_charge_X with the ball at the
// tackler, then a free kick for the other team (indirect in the tackler's penalty area); two
// yellows make a red, which removes the player.
#pragma once

#include "server/referee/referee.hpp"

namespace fuzzball::server {

class FoulRule : public Rule {
public:
    void tackleTaken(GameControl& g, RefereeMemory& m, const Player& tackler, bool intentional) override;

private:
    // For the tackler at World::players index `index`.
    void callFoul(GameControl& g, int index);
    void yellowCard(GameControl& g, int index);
    void redCard(GameControl& g, int index);
};

}  // namespace fuzzball::server
