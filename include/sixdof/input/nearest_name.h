#pragma once
// "Did you mean ...?": the known name nearest to a misspelt one.

#include <optional>
#include <string_view>
#include <vector>

namespace sixdof {

/// The candidate closest to `name` by edit distance, if it is close enough to be a likely
/// typo (or one is a prefix of the other); std::nullopt otherwise.
std::optional<std::string_view> NearestName(std::string_view name,
                                            const std::vector<std::string_view>& candidates);

}  // namespace sixdof
