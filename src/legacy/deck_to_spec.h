#pragma once
// One run of a legacy deck (its KY and Y arrays, Tables 8-9, and the deck's tables) as a
// ProblemSpec in SI: the one place where the deck's English units are converted.

#include <string>
#include <vector>

#include "sixdof/core/error.h"
#include "sixdof/legacy/legacy_deck.h"

namespace sixdof::deck {

/// The report's symbol of NOL coefficient c (nol_aero.h order): "C_x", ..., "C_mdeltaA".
const char* CoefficientSymbol(int coefficient);
/// The report's meaning of Y(i) / KY(i), for messages and the listing ("m (slug)", "J").
std::string YName(int i);
std::string KyName(int i);

/// The equivalent problem; issues (card, columns, expectation) are appended to `issues`, and
/// the spec is checked with ValidateProblem (its issues then name the deck's cards).
ProblemSpec DeckRunToSpec(const LegacyDeck& deck, const DeckRun& run,
                          std::vector<InputIssue>* issues);

}  // namespace sixdof::deck
