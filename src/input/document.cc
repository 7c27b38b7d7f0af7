#include "sixdof/input/document.h"

#include <algorithm>

namespace sixdof {

double InputNode::Number() const {
  return kind == NodeKind::kInteger ? static_cast<double>(integer_value) : float_value;
}

bool InputNode::IsArrayOfTables() const {
  return IsArray() && std::all_of(items.begin(), items.end(),
                                  [](const InputNode& item) { return item.IsTable(); });
}

const InputNode* InputNode::Find(std::string_view key) const {
  if (!IsTable()) return nullptr;
  for (const InputMember& member : members) {
    if (member.key == key) return &member.value;
  }
  return nullptr;
}

}  // namespace sixdof
