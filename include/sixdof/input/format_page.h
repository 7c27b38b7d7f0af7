#pragma once
// FORMAT pages from registries: each table of keys of a file kind (a section, a sub-table, an
// array item, an open table) is a markdown table generated from its schema, between the
// markers
//     <!-- keys: vehicle -->
//     | key | type | default | unit | meaning |
//     ...
//     <!-- end keys -->
// in the page's prose. A test per file kind regenerates the blocks and fails when the page
// differs (a key added to the registry and not documented, or the reverse); with
// SIXDOF_UPDATE_FORMAT_PAGES=1 it rewrites the page instead.

#include <string>
#include <string_view>
#include <vector>

#include "sixdof/input/schema.h"

namespace sixdof {

/// One generated table: its name ("vehicle", "aero.<coefficient>", "variables",
/// "solver.options") and its markdown (header and one row per key).
struct FormatBlock {
  std::string name;
  std::string markdown;
};

/// Every block of a schema, in schema order.
std::vector<FormatBlock> FormatBlocks(const Schema& schema);

/// `page` with every marked block regenerated from `schema`, and any block the page lacks
/// appended at the end under a heading. Blocks the page names that the schema has not,
/// and blocks it lacks, are described in *problems (empty: the page matched the registry in
/// its names; compare the returned text with the page for its contents).
std::string RegenerateFormatPage(std::string_view page, const Schema& schema,
                                 std::vector<std::string>* problems);

}  // namespace sixdof
