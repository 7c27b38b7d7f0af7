#pragma once
// Checks of values already in a spec struct (built in code, or changed after reading):
// every number finite, every restricted string one of its allowed values.

#include <string>
#include <vector>

#include "sixdof/input/schema.h"

namespace sixdof {

/// One value of an object that its schema would not accept.
struct StoredValueProblem {
  std::string path;      ///< the key's path
  std::string value;     ///< its TOML text
  std::string expected;  ///< "a finite number", "finite numbers; element 2 is nan", `one of ...`
};

/// Non-finite numbers (of a list: the first such element) and strings outside their allowed
/// set, in key order. Table sections are not looked at.
std::vector<StoredValueProblem> CheckStoredValues(const Schema& schema, const void* object);

}  // namespace sixdof
