#pragma once
// The FORMAT-page test of a file kind: its key tables regenerated from the registry must be
// what the page holds.

#include <gtest/gtest.h>

#include <string>

#include "sixdof/input/schema.h"

namespace sixdof::testing {

/// Success when the page (relative to the repository root) holds exactly the key tables
/// generated from `schema`, one marked block per table of keys. Otherwise a failure naming
/// what differs and how to regenerate: with SIXDOF_UPDATE_FORMAT_PAGES=1 in the environment
/// the page is rewritten instead (then review the diff and describe new keys in its prose).
::testing::AssertionResult FormatPageMatches(const std::string& page, const Schema& schema);

}  // namespace sixdof::testing
