#include "sixdof/input/read_context.h"

#include <algorithm>

namespace sixdof {

const Origin* ReadContext::Find(std::string_view path) const {
  const auto it = origins_.find(path);
  return it == origins_.end() ? nullptr : &it->second;
}

std::string ReadScope::Path(std::string_view relative) const {
  if (!relative.empty()) return prefix_ + std::string(relative);
  return prefix_.ends_with('.') ? prefix_.substr(0, prefix_.size() - 1) : prefix_;
}

ReadScope ItemScope(ReadContext& context, std::string_view array, std::size_t index) {
  const std::string path = std::string(array) + "[" + std::to_string(index + 1) + "]";
  const Origin* origin = context.Find(path);
  return ReadScope(context, path + ".", origin != nullptr ? origin->line : 0);
}

void ThrowIfIssues(ReadContext& context) {
  std::vector<InputIssue>& issues = context.issues();
  if (issues.empty()) return;
  const auto located = [&](const InputIssue& i) { return i.file == context.file() && i.line > 0; };
  const auto end = std::stable_partition(issues.begin(), issues.end(), located);
  std::stable_sort(issues.begin(), end,
                   [](const InputIssue& a, const InputIssue& b) { return a.line < b.line; });
  throw InputError(std::move(issues));
}

int ReadScope::LineOf(std::string_view relative) const {
  const Origin* origin = Find(relative);
  return origin != nullptr && origin->line > 0 ? origin->line : line_;
}

void ReadScope::Issue(std::string_view relative, std::string expected,
                      std::optional<std::string> value) {
  const Origin* origin = Find(relative);
  std::string text = value ? std::move(*value) : (origin ? origin->text : std::string());
  if (origin != nullptr && origin->line == 0) {
    context_.AddIssue(
        InputIssue{"", std::string(kSetIssuePrefix) + std::string(relative), 0, std::move(text), std::move(expected)});
    return;
  }
  IssueAt(LineOf(relative), relative, std::move(text), std::move(expected));
}

void ReadScope::IssueAt(int line, std::string_view relative, std::string value,
                        std::string expected) {
  context_.AddIssue(
      InputIssue{context_.file(), Path(relative), line, std::move(value), std::move(expected)});
}

}  // namespace sixdof
