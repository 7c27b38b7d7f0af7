#pragma once
// `sixdof deck DECK.dat [--out DIR] [--tape FILE] [--to-toml]`: runs a card deck of the 1964
// program (legacy/legacy_deck.h) unchanged, one output folder per run, or writes the
// equivalent problem files.

#include <string>

#include <CLI/CLI.hpp>

#include "cli/validators.h"

namespace sixdof::cli {

struct DeckOptions {
  InputPolicyFlags input;  ///< --allow-outside-paths, --max-input-bytes
  std::string deck_file;
  std::string out_dir;    ///< default results/<deck file stem>/
  std::string tape_file;  ///< TAPER job for an ITAB != 0 deck without its own
  bool to_toml = false;
  bool quiet = false;
  bool verbose = false;  ///< --verbose: a progress line per run
};

void SetUpDeckCommand(CLI::App& app, DeckOptions& options);
int RunDeckCommand(const DeckOptions& options);

}  // namespace sixdof::cli
