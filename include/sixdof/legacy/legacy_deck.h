#pragma once
// The card deck of the 1964 program (NOLTR 64-225, "Input"; Tables 8-11), read into one
// ProblemSpec per run. English units (ft, slug, lb, deg) are converted to SI here and nowhere
// else; the frames are the problem file's (the report's inertial X_R is polar, ours z).
//
// A deck is one or two jobs, each ending with a termination card (7-8 punch in column 1,
// written '~' or '"' in a text deck); monitor cards ($JOB, $EXECUTE, $IBJOB, $DATA: '$' in
// column 1) may open each job and are skipped.
//
//   ITAB = 0 (tables read by MEMTAB, deck "a" of the report):
//     ITAB, JO                         10I7
//     KY(21)-KY(JO)                    10I7 (10 per card)
//     tables, MEMTAB format            (Appendix A item 7), up to a blank card
//     per run: INT                     10I7
//              KY(1)-KY(20)            10I7, 2 cards
//              Y(200)-Y(INT)           5E14.6 (5 per card)
//     a blank INT card, the termination card
//   ITAB != 0 (tables from the special tape, deck "b"): the TAPER job first (its tables up to a
//   blank card, then its termination card) -- or the tape given separately (--tape) -- then
//     ITAB, JO; per run: INT, KY(1)-KY(JO), Y(200)-Y(INT); a blank INT card; termination.
//
// Tables are numbered in the order they appear (on the tape, or after the KY(21)-KY(JO) cards),
// and KY(21)-KY(35) select them by number for C_x, C_xp, C_y, C_z, C_l, C_ldelta, C_lp, C_m,
// C_n, C_mq, C_np, C_mdeltaA, D, V_W, A_W. A deck may carry more tables than a run uses (the
// tape mode's selection); in the tape mode every run gives its own KY(21)-KY(JO), so runs may
// select different tables. Winds (KY(7) = 1) need JO >= 35.
//
// Every malformed card is an InputError naming the file, the card (= line), its columns, the
// text and what was expected; values that are well formed but physically wrong are collected
// and reported together, each at its card and columns. Nothing is run before the whole deck
// has been read and checked.

#include <array>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "sixdof/math/table.h"
#include "sixdof/problem/problem_spec.h"

namespace sixdof {

/// Where a value of the deck was punched (card = line of its file) and its text.
struct DeckField {
  int card = 0;  ///< 0: not read from a card
  int first_column = 0;
  int last_column = 0;
  std::string text;
};

/// A MEMTAB table of the deck or tape, as read (English units).
struct DeckTable {
  int number = 0;      ///< 1-based, in order of appearance
  std::string source;  ///< the file it was read from
  int card = 0;        ///< its control card
  Table table;
};

inline constexpr int kDeckMinInt = 238;  ///< Y(200)-Y(238) are the program's input
inline constexpr int kDeckMaxInt = 297;  ///< Y(239)-Y(297) "available for input"

struct DeckRun {
  int index = 0;     ///< 1-based position in the deck
  int int_card = 0;  ///< card of its INT card
  int int_value = 0; ///< INT: Y(200)-Y(INT) were read
  std::array<long, 51> ky{};  ///< KY(1)-KY(50) (KY(0) unused); 0 when not read
  std::array<DeckField, 51> ky_field;
  std::array<double, kDeckMaxInt + 1> y{};  ///< Y(200)-Y(INT); 0 elsewhere
  std::array<DeckField, kDeckMaxInt + 1> y_field;
  ProblemSpec spec;  ///< the equivalent problem in SI, validated
};

struct LegacyDeck {
  std::string source;  ///< the deck's file
  int itab = 0;
  int jo = 0;
  std::vector<DeckTable> tables;
  std::vector<DeckRun> runs;
};

/// Reads a deck from text. `tape_text` (with `tape_name`) is a TAPER job (tables, a blank card,
/// the termination card) for an ITAB != 0 deck without its own TAPER job. Throws InputError.
LegacyDeck ParseLegacyDeck(std::string_view deck_text, const std::string& deck_name,
                           std::string_view tape_text = {}, const std::string& tape_name = {});

/// Reads the files (an empty `tape` path: none). Throws InputError, also for a file that
/// cannot be read.
LegacyDeck LoadLegacyDeck(const std::filesystem::path& deck, const std::filesystem::path& tape = {});

}  // namespace sixdof
