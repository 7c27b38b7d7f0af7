#pragma once
// Card images of a legacy deck (NOLTR 64-225 "Input"): one card per line of the text, card
// number = line number. Fixed-column fields of the FORMATs MAIN reads, 10I7 (integers) and
// 5E14.6 (reals), with Fortran's reading and the deck reader's error messages: every problem
// is an InputError naming the file, the card, the column range, the text and what was
// expected.
//
// Fortran's reading, and where the reader is stricter:
//  - a blank field reads as 0 (MAIN's READ), so it is accepted as 0;
//  - leading blanks are ignored, blanks between characters read as zeros (" 1 5" is 105);
//  - a number with trailing blanks is rejected: Fortran reads them as zeros (I7 "12     " is
//    1200000), which is never what the card looks like;
//  - an E field without a decimal point is rejected: Fortran scales its digits by 10^-6;
//  - columns after the format's last field (71-72) must be blank; columns 73-80 are the
//    card's identification/sequence field and are ignored; a card has at most 80 columns and
//    no tab characters (columns are fixed).
// The MEMTAB tables are read by problem/table_io.h (ParseMemtabTable).

#include <string>
#include <string_view>
#include <vector>

#include "sixdof/legacy/legacy_deck.h"

namespace sixdof::deck {

inline constexpr int kCardColumns = 80;
inline constexpr int kIntWidth = 7;    // 10I7
inline constexpr int kIntFields = 10;
inline constexpr int kRealWidth = 14;  // 5E14.6
inline constexpr int kRealFields = 5;
inline constexpr int kRealDecimals = 6;

using Field = DeckField;

class Cards {
 public:
  Cards(std::string_view text, std::string source);

  const std::string& source() const { return source_; }
  int count() const { return static_cast<int>(lines_.size()); }
  /// Card `number` (1-based) without its line ending; "" past the end.
  std::string_view Card(int number) const;
  /// The text of cards 1..last joined by '\n' (for ParseMemtabTable, whose line numbers then
  /// are card numbers and which then cannot read past card `last`).
  std::string TextUpTo(int last) const;

  bool IsBlank(int number) const;
  bool IsMonitor(int number) const;      ///< '$' in column 1: $JOB, $EXECUTE, $IBJOB, $DATA
  /// The termination card: a 7-8 multiple punch in column 1, written in a text deck as '~'
  /// (the SIMH card reader's end-of-file convention) or '"' (the 026 keypunch code of 7-8).
  bool IsTermination(int number) const;

  /// Rejects cards longer than 80 columns or with tab characters, among cards 1..last.
  void CheckColumns(int last) const;

  /// Integer field k (0-based) of a 10I7 card; blank reads as 0.
  long ReadInt(int card, int k, const std::string& what, Field* where = nullptr) const;
  /// Real field k (0-based) of a 5E14.6 card; blank reads as 0.
  double ReadReal(int card, int k, const std::string& what, Field* where = nullptr) const;
  /// Fields k_first.. of a 10I7 or 5E14.6 card, and columns 71-72, must be blank (Fortran would
  /// not read them). `reason` says why.
  void RequireBlankAfter(int card, int width, int fields, int k_first,
                         const std::string& reason) const;

  /// Throws the InputError of one field: "file:card: card N columns a-b (what) = 'text':
  /// expected ...".
  [[noreturn]] void Fail(int card, int first_column, int last_column, const std::string& what,
                         const std::string& expected) const;
  /// Throws for a missing card ("card N: expected ...").
  [[noreturn]] void FailCard(int card, const std::string& expected) const;

 private:
  std::string source_;
  std::vector<std::string> lines_;
};

/// The InputIssue text "card N columns a-b (what)" used by Fail, for issues collected later.
std::string FieldName(const Field& field, const std::string& what);

}  // namespace sixdof::deck
