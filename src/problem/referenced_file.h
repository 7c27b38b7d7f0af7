#pragma once
// Private to problem/: reading a file that a key of the problem file names (a thrust curve, a
// sounding, a wind table) with the one rule for references (input/input_file.h).

#include <filesystem>
#include <string>
#include <string_view>

#include "sixdof/core/error.h"
#include "sixdof/input/input_file.h"
#include "sixdof/input/read_context.h"

namespace sixdof {

/// Resolves `reference` (the value of `key`, as written) against the file being read and calls
/// `read(path)`. A reference the policy refuses is an issue at `key`; the InputError `read`
/// throws becomes the scope's issues (they name the file read). Returns whether it was read.
template <class Read>
bool ReadReferencedFile(ReadScope& scope, std::string_view key, const std::string& reference,
                        Read&& read) {
  const ResolvedReference ref = ResolveInputReference(scope.context().file(), reference);
  if (ref.refused) {
    scope.Issue(key, *ref.refused);
    return false;
  }
  try {
    read(ref.path);
    return true;
  } catch (const InputError& error) {
    for (const InputIssue& issue : error.issues()) scope.context().AddIssue(issue);
    return false;
  }
}

}  // namespace sixdof
