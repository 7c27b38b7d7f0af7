#include "legacy/deck_cards.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <system_error>

#include "sixdof/core/error.h"
#include "sixdof/input/fortran_fields.h"

namespace sixdof::deck {
namespace {

/// A field of the deck; blank reads as 0. "" on success, else what was expected.
template <typename V, typename Parse>
std::string ParseField(const std::string& field, V* value, Parse parse) {
  std::string why;
  *value = V{};
  return parse(field, value, &why) == FieldStatus::kError ? why : std::string();
}

}  // namespace

std::string FieldName(const Field& field, const std::string& what) {
  std::string name = "card " + std::to_string(field.card) + " columns " +
                     std::to_string(field.first_column) + "-" + std::to_string(field.last_column);
  if (!what.empty()) name += " (" + what + ")";
  return name;
}

Cards::Cards(std::string_view text, std::string source) : source_(std::move(source)) {
  for (std::string_view line : SplitLines(text)) lines_.emplace_back(line);
}

std::string_view Cards::Card(int number) const {
  if (number < 1 || number > count()) return {};
  return lines_[static_cast<std::size_t>(number - 1)];
}

std::string Cards::TextUpTo(int last) const {
  std::string text;
  for (int i = 1; i <= std::min(last, count()); ++i) {
    text += Card(i);
    text += '\n';
  }
  return text;
}

bool Cards::IsBlank(int number) const {
  return Card(number).find_first_not_of(' ') == std::string_view::npos;
}

bool Cards::IsMonitor(int number) const {
  const std::string_view c = Card(number);
  return !c.empty() && c[0] == '$';
}

bool Cards::IsTermination(int number) const {
  const std::string_view c = Card(number);
  return !c.empty() && (c[0] == '~' || c[0] == '"');
}

void Cards::CheckColumns(int last) const {
  for (int n = 1; n <= std::min(last, count()); ++n) {
    const std::string_view c = Card(n);
    const std::size_t tab = c.find('\t');
    if (tab != std::string_view::npos) {
      const int column = static_cast<int>(tab) + 1;
      Fail(n, column, column, "",
           "blanks, not a tab character (card columns are fixed; a card has 80)");
    }
    if (static_cast<int>(c.size()) > kCardColumns) {
      Fail(n, kCardColumns + 1, static_cast<int>(c.size()), "",
           "nothing past column 80 (a card has 80 columns; this line has " +
               std::to_string(c.size()) + ")");
    }
  }
}

long Cards::ReadInt(int card, int k, const std::string& what, Field* where) const {
  const int first = 1 + k * kIntWidth;
  const std::string text = CardField(Card(card), first, kIntWidth);
  long value = 0;
  const std::string problem = ParseField(text, &value, [](const std::string& f, long* v, std::string* w) {
    return ParseFortranInt(f, kDeckInt, v, w);
  });
  if (!problem.empty()) Fail(card, first, first + kIntWidth - 1, what, problem);
  if (where != nullptr) *where = {card, first, first + kIntWidth - 1, text};
  return value;
}

double Cards::ReadReal(int card, int k, const std::string& what, Field* where) const {
  const int first = 1 + k * kRealWidth;
  const std::string text = CardField(Card(card), first, kRealWidth);
  double value = 0.0;
  const std::string problem = ParseField(text, &value, [](const std::string& f, double* v, std::string* w) {
    return ParseFortranReal(f, kDeckReal, v, w);
  });
  if (!problem.empty()) Fail(card, first, first + kRealWidth - 1, what, problem);
  if (where != nullptr) *where = {card, first, first + kRealWidth - 1, text};
  return value;
}

void Cards::RequireBlankAfter(int card, int width, int fields, int k_first,
                              const std::string& reason) const {
  const std::string_view c = Card(card);
  const int used_end = fields * width;  // 70 for both formats
  const int first = 1 + k_first * width;
  for (int column = first; column <= 72; ++column) {
    const std::size_t at = static_cast<std::size_t>(column - 1);
    if (at >= c.size() || c[at] == ' ') continue;
    const int field_first = column <= used_end ? first + (column - first) / width * width : 71;
    const int field_last = column <= used_end ? field_first + width - 1 : 72;
    Fail(card, field_first, field_last, "",
         "blank: " + reason + (column > used_end ? " (columns 73-80 may hold a sequence number)"
                                                 : ""));
  }
}

void Cards::Fail(int card, int first_column, int last_column, const std::string& what,
                 const std::string& expected) const {
  const std::string text = CardField(Card(card), first_column, last_column - first_column + 1);
  throw InputError(InputIssue{source_, FieldName({card, first_column, last_column, text}, what),
                              card, "'" + text + "'", expected});
}

void Cards::FailCard(int card, const std::string& expected) const {
  throw InputError(InputIssue{source_, "card " + std::to_string(card), card,
                              card <= count() ? "'" + std::string(Card(card)) + "'" : "",
                              expected});
}

}  // namespace sixdof::deck
