#pragma once
// Helpers of the input-file tests: the issues of a read that must fail, as the CLI prints
// them, and small text edits of a valid file.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "sixdof/core/error.h"

namespace sixdof::testing {

/// Whether `text` contains `part`, showing both when not.
inline ::testing::AssertionResult Contains(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "\"" << text << "\"\ndoes not contain\n\"" << part
                                       << "\"";
}

/// The issues of the InputError `read` throws; a test failure when it does not throw.
template <class F>
std::vector<InputIssue> IssuesOf(F&& read) {
  try {
    read();
  } catch (const InputError& e) {
    return e.issues();
  }
  ADD_FAILURE() << "no InputError";
  return {};
}

/// Every issue formatted, one per line (each line ending in '\n').
inline std::string FormatIssues(const std::vector<InputIssue>& issues) {
  std::string text;
  for (const InputIssue& issue : issues) text += issue.Format() + "\n";
  return text;
}

/// `text` with the first `from` replaced by `to`; a test failure when there is none.
inline std::string ReplaceFirst(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

/// "a b c " (each item followed by a blank): a list in one comparable string.
inline std::string JoinItems(const std::vector<std::string>& items) {
  std::string text;
  for (const std::string& item : items) text += item + " ";
  return text;
}

}  // namespace sixdof::testing
