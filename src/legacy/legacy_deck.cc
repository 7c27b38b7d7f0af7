// The deck's structure: jobs, the ITAB/JO card, the KY table numbers, the MEMTAB tables, the
// runs (MAIN, Table 1, labels 98, 1-8 and 100). The KY/Y meanings are deck_to_spec.cc's.

#include "sixdof/legacy/legacy_deck.h"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <utility>

#include "sixdof/core/error.h"
#include "sixdof/input/input_file.h"
#include "sixdof/problem/table_io.h"
#include "legacy/deck_cards.h"
#include "legacy/deck_to_spec.h"

namespace sixdof {
namespace {

using deck::Cards;

/// Cards [first, last] of one job (its termination card is last + 1).
struct Job {
  int first = 0;
  int last = 0;
};

/// Splits the cards into jobs at the termination cards; nothing but blank cards may follow
/// the last one.
std::vector<Job> SplitJobs(const Cards& cards) {
  std::vector<Job> jobs;
  int first = 1;
  for (int n = 1; n <= cards.count(); ++n) {
    if (!cards.IsTermination(n)) continue;
    jobs.push_back({first, n - 1});
    first = n + 1;
  }
  if (jobs.empty()) {
    cards.FailCard(cards.count() + 1,
                   "the termination card (a 7-8 punch in column 1, written '~' or '\"' in a text "
                   "deck) after the blank INT card; the deck ends after card " +
                       std::to_string(cards.count()));
  }
  for (int n = first; n <= cards.count(); ++n) {
    if (!cards.IsBlank(n)) {
      cards.FailCard(n, "nothing after the termination card on card " + std::to_string(first - 1) +
                            " (the end of the deck)");
    }
  }
  if (jobs.size() > 2) {
    cards.FailCard(jobs[2].first,
                   "the end of the deck: a deck holds at most a TAPER job and the trajectory job "
                   "(termination cards " + std::to_string(jobs[0].last + 1) + " and " +
                       std::to_string(jobs[1].last + 1) + ")");
  }
  return jobs;
}

/// The first data card of a job (after its monitor cards).
int FirstDataCard(const Cards& cards, const Job& job) {
  int n = job.first;
  while (n <= job.last && cards.IsMonitor(n)) ++n;
  return n;
}

/// MEMTAB tables from card `first` up to a blank card; returns the blank card's number.
int ReadTables(const Cards& cards, const Job& job, int first, std::vector<DeckTable>* tables) {
  const std::string text = cards.TextUpTo(job.last);
  int n = first;
  for (;;) {
    if (n > job.last) {
      cards.FailCard(n, "a MEMTAB control card (L, N, M, n_1..n_N in 14I5) or the blank card "
                        "that ends the tables; the job ends at card " +
                            std::to_string(job.last) + " (its termination card is " +
                            std::to_string(job.last + 1) + ")");
    }
    if (cards.IsBlank(n)) return n;
    DeckTable table;
    table.number = static_cast<int>(tables->size()) + 1;
    table.source = cards.source();
    table.card = n;
    table.table = ParseMemtabTable(text, cards.source(), &n,
                                   "table " + std::to_string(table.number));
    tables->push_back(std::move(table));
  }
}

/// A TAPER job: its tables, a blank card, nothing else.
std::vector<DeckTable> ReadTaperJob(const Cards& cards, const Job& job) {
  std::vector<DeckTable> tables;
  const int blank = ReadTables(cards, job, FirstDataCard(cards, job), &tables);
  if (tables.empty()) cards.FailCard(blank, "at least one MEMTAB table in the TAPER job");
  for (int n = blank + 1; n <= job.last; ++n) {
    if (!cards.IsBlank(n)) {
      cards.FailCard(n, "the termination card after the blank card " + std::to_string(blank) +
                            " that ends the TAPER job's tables");
    }
  }
  return tables;
}

/// Reads `count` integers into KY(first_index)... from 10I7 cards starting at `card`; returns
/// the card after them.
int ReadKyCards(const Cards& cards, const Job& job, int card, int first_index, int count,
                const std::string& context, DeckRun* run) {
  for (int i = 0; i < count; ++i) {
    const int n = card + i / deck::kIntFields;
    const int k = i % deck::kIntFields;
    const int index = first_index + i;
    if (k == 0 && n > job.last) {
      cards.FailCard(n, "a 10I7 card of KY(" + std::to_string(index) + ")-KY(" +
                            std::to_string(first_index + count - 1) + ") " + context +
                            "; the job ends at card " + std::to_string(job.last));
    }
    run->ky[static_cast<std::size_t>(index)] =
        cards.ReadInt(n, k, "KY(" + std::to_string(index) + ")",
                      &run->ky_field[static_cast<std::size_t>(index)]);
    if (i == count - 1) {
      cards.RequireBlankAfter(n, deck::kIntWidth, deck::kIntFields, k + 1,
                              "the last field is KY(" + std::to_string(index) +
                                  ") (MAIN reads no more from this card)");
    }
  }
  return card + (count + deck::kIntFields - 1) / deck::kIntFields;
}

/// Y(200)-Y(INT) from 5E14.6 cards starting at `card`; returns the card after them.
int ReadYCards(const Cards& cards, const Job& job, int card, DeckRun* run) {
  const int count = run->int_value - 199;
  for (int i = 0; i < count; ++i) {
    const int n = card + i / deck::kRealFields;
    const int k = i % deck::kRealFields;
    const int index = 200 + i;
    if (k == 0 && n > job.last) {
      cards.FailCard(n, "a 5E14.6 card of Y(" + std::to_string(index) + ")-Y(" +
                            std::to_string(std::min(index + 4, run->int_value)) + ") of run " +
                            std::to_string(run->index) + " (INT = " +
                            std::to_string(run->int_value) + " on card " +
                            std::to_string(run->int_card) + "); the job ends at card " +
                            std::to_string(job.last));
    }
    run->y[static_cast<std::size_t>(index)] =
        cards.ReadReal(n, k, "Y(" + std::to_string(index) + ")",
                       &run->y_field[static_cast<std::size_t>(index)]);
    if (i == count - 1) {
      cards.RequireBlankAfter(n, deck::kRealWidth, deck::kRealFields, k + 1,
                              "the last field is Y(" + std::to_string(index) + "), INT = " +
                                  std::to_string(run->int_value));
    }
  }
  return card + (count + deck::kRealFields - 1) / deck::kRealFields;
}

std::string ReadFileText(const std::filesystem::path& path, const char* what) {
  return ReadInputFile(path, what);
}

/// The tables of the TAPER job (deck "b", cards 1-6) or of the tape given separately; false
/// when there are none.
bool ReadTape(const Cards& cards, const std::vector<Job>& jobs, std::string_view tape_text,
              const std::string& tape_name, LegacyDeck* deck) {
  if (jobs.size() == 2) {
    if (!tape_name.empty()) {
      cards.FailCard(jobs[0].first, "no TAPER job in the deck when a tape file is given (" +
                                        tape_name + ")");
    }
    deck->tables = ReadTaperJob(cards, jobs[0]);
    return true;
  }
  if (tape_name.empty()) return false;
  const Cards tape(tape_text, tape_name);
  tape.CheckColumns(tape.count());
  const std::vector<Job> tape_jobs = SplitJobs(tape);
  if (tape_jobs.size() != 1) {
    tape.FailCard(tape_jobs[1].first, "one TAPER job (tables, a blank card, the termination "
                                      "card) in the tape file");
  }
  deck->tables = ReadTaperJob(tape, tape_jobs[0]);
  return true;
}

/// Card 5 (deck a) / 11 (deck b): ITAB, JO. Returns the next card; *itab_field and its card
/// are kept for later messages.
int ReadItabCard(const Cards& cards, const Job& job, LegacyDeck* deck, DeckField* itab_field,
                 int* itab_card) {
  int n = FirstDataCard(cards, job);
  if (n > job.last) cards.FailCard(n, "the ITAB, JO card (10I7) of the trajectory job");
  *itab_card = n;
  DeckField jo_field;
  deck->itab = static_cast<int>(cards.ReadInt(n, 0, "ITAB", itab_field));
  deck->jo = static_cast<int>(cards.ReadInt(n, 1, "JO", &jo_field));
  cards.RequireBlankAfter(n, deck::kIntWidth, deck::kIntFields, 2,
                          "this card holds ITAB and JO only (columns 1-14)");
  if (deck->jo < 33 || deck->jo > 50) {
    cards.Fail(n, jo_field.first_column, jo_field.last_column, "JO",
               "the number of KY inputs, 33 to 50: 33 without winds, 35 with (KY(34), KY(35))");
  }
  return n + 1;
}

/// The runs (cards 9-19 / 12-24, repeated) from card n until a blank INT card (label 1:
/// IF(INT) 100,100,2); each starts from `header`.
void ReadRuns(const Cards& cards, const Job& job, int n, const DeckRun& header, LegacyDeck* deck) {
  for (;;) {
    if (n > job.last) {
      cards.FailCard(n, "an INT card (10I7), or the blank INT card that ends the runs; the job "
                        "ends at card " + std::to_string(job.last));
    }
    DeckRun run = header;
    run.index = static_cast<int>(deck->runs.size()) + 1;
    run.int_card = n;
    DeckField int_field;
    const long int_value = cards.ReadInt(n, 0, "INT", &int_field);
    cards.RequireBlankAfter(n, deck::kIntWidth, deck::kIntFields, 1,
                            "this card holds INT only (columns 1-7)");
    if (int_value <= 0) {  // label 100: STOP
      if (deck->runs.empty()) {
        cards.Fail(n, 1, 7, "INT", "INT > 0 for the first run (a blank or zero INT ends the "
                                   "deck, and this deck has no run)");
      }
      for (int rest = n + 1; rest <= job.last; ++rest) {
        if (!cards.IsBlank(rest)) {
          cards.FailCard(rest, "the termination card after the blank INT card on card " +
                                   std::to_string(n));
        }
      }
      return;
    }
    if (int_value < kDeckMinInt || int_value > kDeckMaxInt) {
      cards.Fail(n, 1, 7, "INT",
                 "INT from 238 to 297: Y(200)-Y(INT) are read, the program uses Y(200)-Y(238) "
                 "(\"for this program INT = 238\") and Y(239)-Y(297) are available for input");
    }
    run.int_value = static_cast<int>(int_value);
    const std::string context = "of run " + std::to_string(run.index);
    n = deck->itab == 0 ? ReadKyCards(cards, job, n + 1, 1, 20, context, &run)
                        : ReadKyCards(cards, job, n + 1, 1, deck->jo, context, &run);
    n = ReadYCards(cards, job, n, &run);
    deck->runs.push_back(std::move(run));
  }
}

}  // namespace

LegacyDeck ParseLegacyDeck(std::string_view deck_text, const std::string& deck_name,
                           std::string_view tape_text, const std::string& tape_name) {
  const Cards cards(deck_text, deck_name);
  cards.CheckColumns(cards.count());
  const std::vector<Job> jobs = SplitJobs(cards);
  LegacyDeck deck;
  deck.source = deck_name;
  const bool have_tape = ReadTape(cards, jobs, tape_text, tape_name, &deck);
  const Job& job = jobs.back();
  DeckField itab_field;
  int itab_card = 0;
  int n = ReadItabCard(cards, job, &deck, &itab_field, &itab_card);
  DeckRun header;  // KY(21)-KY(JO) of an ITAB = 0 deck, shared by its runs
  if (deck.itab == 0) {
    if (have_tape) {
      cards.Fail(itab_card, itab_field.first_column, itab_field.last_column, "ITAB",
                 "ITAB != 0 when the tables come from a TAPER job or tape (ITAB = 0 reads them "
                 "from the cards after KY(21)-KY(JO))");
    }
    n = ReadKyCards(cards, job, n, 21, deck.jo - 20, "(table numbers)", &header);
    const int blank = ReadTables(cards, job, n, &deck.tables);
    if (deck.tables.empty()) cards.FailCard(blank, "the MEMTAB tables before the blank card");
    n = blank + 1;
  } else if (!have_tape) {
    cards.Fail(itab_card, itab_field.first_column, itab_field.last_column, "ITAB",
               "0 (tables on cards after KY(21)-KY(JO)); ITAB != 0 reads them from the special "
               "tape: put the TAPER job (tables, a blank card, its termination card) before the "
               "trajectory job, or give the tape with --tape FILE");
  }

  ReadRuns(cards, job, n, header, &deck);
  std::vector<InputIssue> issues;
  for (DeckRun& run : deck.runs) run.spec = deck::DeckRunToSpec(deck, run, &issues);
  if (!issues.empty()) throw InputError(std::move(issues));
  return deck;
}

LegacyDeck LoadLegacyDeck(const std::filesystem::path& deck, const std::filesystem::path& tape) {
  const std::string deck_text = ReadFileText(deck, "card deck");
  const std::string tape_text = tape.empty() ? std::string() : ReadFileText(tape, "tape file");
  return ParseLegacyDeck(deck_text, deck.string(), tape_text, tape.empty() ? "" : tape.string());
}

}  // namespace sixdof
