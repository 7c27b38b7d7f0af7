#pragma once
// The writer of the result files' JSON (summary.json, optimization.json, fit.json,
// statistics.json, provenance): a streaming interface over nlohmann::json (Debian
// nlohmann-json3-dev, issue #14 item 9), members kept in the order written, two-space
// indentation, numbers as nlohmann writes them (the shortest text that reads back to the same
// double; a NaN or infinity as null), strings as UTF-8 (an invalid byte replaced by U+FFFD).
// The library type stays out of this header: no include of nlohmann for a user of sixdof.

#include <memory>
#include <string>
#include <string_view>

namespace sixdof {

class JsonWriter {
 public:
  JsonWriter();
  ~JsonWriter();
  JsonWriter(JsonWriter&&) noexcept;
  JsonWriter& operator=(JsonWriter&&) noexcept;

  /// A member `key` of the open object, or the next element of the open array (key ignored),
  /// or the document itself when nothing is open yet.
  JsonWriter& BeginObject(std::string_view key = {});
  JsonWriter& EndObject();
  JsonWriter& BeginArray(std::string_view key = {});
  JsonWriter& EndArray();
  JsonWriter& Number(std::string_view key, double value);
  JsonWriter& Integer(std::string_view key, long long value);
  JsonWriter& String(std::string_view key, std::string_view value);
  JsonWriter& Bool(std::string_view key, bool value);
  JsonWriter& Null(std::string_view key);
  /// Array elements (key ignored inside arrays).
  JsonWriter& Number(double value) { return Number({}, value); }

  /// The document, with a final newline.
  std::string str() const;

 private:
  struct Tree;
  std::unique_ptr<Tree> tree_;
};

}  // namespace sixdof
