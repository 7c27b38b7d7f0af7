#pragma once
// Fortran fixed-column card fields (Iw and Ew.d input, an E12.7-compatible output field), as
// the report's card decks use them: MEMTAB tables (6E12.7, 14I5) and the legacy deck (10I7,
// 5E14.6). Reading follows Fortran's rules where they are unambiguous (leading blanks ignored,
// embedded blanks read as zeros) and rejects fields that Fortran would read differently from
// how they look (an E field without a decimal point, a number that is not right-justified).

#include <string>
#include <string_view>
#include <vector>

namespace sixdof {

/// Lines of `text` without their '\n' (and a '\r' before it); a final '\n' ends the last line.
std::vector<std::string_view> SplitLines(std::string_view text);

/// Columns [first, first + width) (1-based) of a card, padded with blanks.
std::string CardField(std::string_view card, int first, int width);

/// Leading blanks dropped, inner blanks read as zeros (Fortran); `trailing` receives the
/// number of blanks after the last character. False for an all-blank field.
bool CompactField(const std::string& field, std::string* out, int* trailing);

enum class FieldStatus { kOk, kBlank, kError };

/// The FORMAT item of a card field, for reading and for messages ("6E12.7 field: a number").
struct FortranEdit {
  std::string_view name;  ///< the item with its repeat count: "6E12.7", "14I5"
  int width = 0;          ///< w of Ew.d / Iw
  int decimals = 0;       ///< d of Ew.d
};

inline constexpr FortranEdit kMemtabReal{"6E12.7", 12, 7};  ///< MEMTAB table values
inline constexpr FortranEdit kMemtabInt{"14I5", 5, 0};      ///< MEMTAB table headers
inline constexpr FortranEdit kDeckReal{"5E14.6", 14, 6};    ///< the deck's Y cards
inline constexpr FortranEdit kDeckInt{"10I7", 7, 0};        ///< the deck's KY cards

/// An Ew.d input field. On kError `why` says what was expected.
FieldStatus ParseFortranReal(const std::string& field, const FortranEdit& edit, double* value,
                             std::string* why);

/// An Iw input field.
FieldStatus ParseFortranInt(const std::string& field, const FortranEdit& edit, long* value,
                            std::string* why);

/// A number in at most 12 columns, with a decimal point, readable by ParseFortranReal and by
/// Fortran's E12.7: the shortest exact form if it fits, else the closest that fits.
std::string FormatReal12(double v);

/// `text` right-justified in `width` columns.
std::string Pad(const std::string& text, int width);

}  // namespace sixdof
