#include "sixdof/montecarlo/sample_record.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace sixdof {
namespace {

constexpr PointStatus kStatuses[] = {
    PointStatus::kOk,          PointStatus::kInvalidPoint,        PointStatus::kSimulationFailed,
    PointStatus::kMissingSample, PointStatus::kNonFiniteMetric, PointStatus::kNonFiniteDerivative,
    PointStatus::kError};

template <class T>
void Put(std::string& out, T value) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  out.append(bytes, sizeof(T));
}

template <class T>
bool Get(std::string_view& in, T* value) {
  if (in.size() < sizeof(T)) return false;
  std::memcpy(value, in.data(), sizeof(T));
  in.remove_prefix(sizeof(T));
  return true;
}

/// The message on one journal line: backslash, tab and newline escaped.
std::string Escape(std::string_view text) {
  std::string out;
  for (const char c : text) {
    if (c == '\\') out += "\\\\";
    else if (c == '\t') out += "\\t";
    else if (c == '\n') out += "\\n";
    else if (c == '\r') out += "\\r";
    else out += c;
  }
  return out;
}

std::string Unescape(std::string_view text) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '\\' || i + 1 == text.size()) {
      out += text[i];
      continue;
    }
    const char c = text[++i];
    out += c == 't' ? '\t' : c == 'n' ? '\n' : c == 'r' ? '\r' : c;
  }
  return out;
}

std::vector<std::string_view> SplitTabs(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  for (std::size_t i = 0; i <= line.size(); ++i) {
    if (i == line.size() || line[i] == '\t') {
      fields.push_back(line.substr(start, i - start));
      start = i + 1;
    }
  }
  return fields;
}

bool ParseUnsigned(std::string_view text, std::uint64_t* value) {
  if (text.empty() || text.size() > 19) return false;
  std::uint64_t v = 0;
  for (const char c : text) {
    if (c < '0' || c > '9') return false;
    v = 10 * v + static_cast<std::uint64_t>(c - '0');
  }
  *value = v;
  return true;
}

}  // namespace

std::optional<PointStatus> PointStatusFromString(std::string_view name) {
  for (const PointStatus s : kStatuses) {
    if (name == ToString(s)) return s;
  }
  return std::nullopt;
}

std::string EncodeRecord(const SampleRecord& r) {
  std::string out;
  Put<std::uint64_t>(out, r.index);
  Put<std::int32_t>(out, static_cast<std::int32_t>(r.status));
  Put<std::int64_t>(out, r.steps);
  Put<std::uint32_t>(out, static_cast<std::uint32_t>(r.metrics.size()));
  for (const double m : r.metrics) Put<double>(out, m);
  out += r.message;
  return out;
}

std::optional<SampleRecord> DecodeRecord(std::string_view in) {
  SampleRecord r;
  std::int32_t status = 0;
  std::int64_t steps = 0;
  std::uint32_t count = 0;
  if (!Get(in, &r.index) || !Get(in, &status) || !Get(in, &steps) || !Get(in, &count)) {
    return std::nullopt;
  }
  if (status < 0 || status >= static_cast<std::int32_t>(std::size(kStatuses))) return std::nullopt;
  if (in.size() < static_cast<std::size_t>(count) * sizeof(double)) return std::nullopt;
  r.status = static_cast<PointStatus>(status);
  r.steps = static_cast<long>(steps);
  r.metrics.resize(count);
  for (double& m : r.metrics) Get(in, &m);
  r.message = std::string(in);
  return r;
}

std::string JournalLine(const SampleRecord& r) {
  std::string line = std::to_string(r.index) + '\t' + ToString(r.status) + '\t' +
                     std::to_string(r.steps);
  char buffer[40];
  for (const double m : r.metrics) {
    std::snprintf(buffer, sizeof buffer, "%a", m);  // exact: the value's bits
    line += '\t';
    line += buffer;
  }
  return line + '\t' + Escape(r.message) + "\t.";  // "." ends a complete line
}

std::optional<SampleRecord> ParseJournalLine(std::string_view line, std::size_t metric_count) {
  const std::vector<std::string_view> f = SplitTabs(line);
  if (f.size() != metric_count + 5 || f.back() != ".") return std::nullopt;
  SampleRecord r;
  std::uint64_t steps = 0;
  const auto status = PointStatusFromString(f[1]);
  if (!ParseUnsigned(f[0], &r.index) || !status || !ParseUnsigned(f[2], &steps)) return std::nullopt;
  r.status = *status;
  r.steps = static_cast<long>(steps);
  for (std::size_t k = 0; k < metric_count; ++k) {
    const std::string text(f[3 + k]);
    char* end = nullptr;
    const double value = std::strtod(text.c_str(), &end);
    if (text.empty() || end != text.c_str() + text.size()) return std::nullopt;
    r.metrics.push_back(value);
  }
  r.message = Unescape(f[3 + metric_count]);
  return r;
}

}  // namespace sixdof
