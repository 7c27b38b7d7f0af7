// libFuzzer target: legacy card decks of the 1964 program (and their conversion to problems).
#include "fuzz_support.h"
#include "sixdof/legacy/legacy_deck.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  sixdof::fuzz::ExpectInputErrorAtMost(
      [&] { (void)sixdof::ParseLegacyDeck(sixdof::fuzz::Text(data, size), "deck.dat"); });
  return 0;
}
