// Regression fingerprints of a folder of sixdof results (issue #10, item 5).
//
//   regression_fingerprint record DIR > MANIFEST
//   regression_fingerprint compare DIR MANIFEST
//
// `record` writes, for every file under DIR (sorted by path), its FNV-1a 64-bit hash and line
// count, and the text of the lines a later comparison reads: every line of a small text file,
// and for a large one lines 1-3, every 397th and the last (397 is prime, so the sample does not
// alias with output periods). Lines holding "wall_time_s" are left out of hash and sample (the
// one field that differs between identical runs), and so is the "provenance" object of a JSON
// result (the command line names this run's folders; the git description, the build). The
// checkout's absolute path (the working directory: run from the repository root), which a
// resolved file's absolute input paths hold, reads as "<checkout>". Images and gnuplot scripts
// are recorded by presence only: their bytes depend on the gnuplot build and on the plot
// scripts' wording.
//
// `compare` checks every recorded file: identical when the hashes agree; otherwise the line
// count must agree and every recorded line must agree token by token, text exactly and numbers
// to 1e-12 relative (the tolerance issue #10 allows where an evaluation order had to change).
// It prints one line per file that is not byte-identical, with its largest relative difference,
// and exits 1 on any disagreement or missing file. Files that are not in the manifest are listed
// (a change may add outputs) but do not fail the comparison.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

constexpr std::size_t kWholeFileBytes = 32 * 1024;
constexpr std::size_t kSamplePeriod = 397;
constexpr double kRelativeTolerance = 1e-12;

struct Content {
  std::vector<std::string> lines;  ///< normalized: without the wall_time_s lines
  std::uint64_t hash = 0;
  std::size_t bytes = 0;
};

bool PresenceOnly(const fs::path& file) {
  const std::string ext = file.extension().string();
  return ext == ".png" || ext == ".svg" || ext == ".gp";
}

/// `line` with the checkout's absolute path (plus '/') replaced by "<checkout>/".
std::string WithoutCheckout(std::string line) {
  static const std::string root = fs::current_path().generic_string() + "/";
  for (std::size_t at = line.find(root); at != std::string::npos; at = line.find(root, at)) {
    line.replace(at, root.size(), "<checkout>/");
  }
  return line;
}

Content Read(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  Content c;
  c.bytes = text.size();
  c.hash = 1469598103934665603ULL;
  std::istringstream lines(text);
  std::string provenance_end;  // while inside the "provenance" object: its closing line's start
  for (std::string raw; std::getline(lines, raw);) {
    const std::string line = WithoutCheckout(raw);
    if (!provenance_end.empty()) {  // the command line (paths of this run) and the build's git
      if (line.rfind(provenance_end, 0) == 0) provenance_end.clear();
      continue;
    }
    if (const std::size_t at = line.find("\"provenance\": {"); at != std::string::npos) {
      provenance_end = line.substr(0, at) + "}";
      continue;
    }
    if (line.find("\"wall_time_s\"") != std::string::npos ||
        line.find("\"version\":") != std::string::npos) {
      continue;
    }
    for (unsigned char ch : line + "\n") {
      c.hash ^= ch;
      c.hash *= 1099511628211ULL;
    }
    c.lines.push_back(line);
  }
  return c;
}

bool Sampled(std::size_t index, std::size_t count) {
  return index < 3 || index % kSamplePeriod == 0 || index + 1 == count;
}

std::vector<fs::path> Files(const fs::path& dir) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::recursive_directory_iterator(dir))
    if (entry.is_regular_file()) files.push_back(fs::relative(entry.path(), dir));
  std::sort(files.begin(), files.end());
  return files;
}

int Record(const fs::path& dir) {
  std::cout << "# sixdof regression fingerprint v1 (tests/regression/fingerprint.cc)\n";
  for (const fs::path& rel : Files(dir)) {
    if (PresenceOnly(rel)) {
      std::cout << "file " << rel.generic_string() << " presence\n";
      continue;
    }
    const Content c = Read(dir / rel);
    char hash[17];
    std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(c.hash));
    std::cout << "file " << rel.generic_string() << " " << hash << " " << c.lines.size() << "\n";
    const bool whole = c.bytes <= kWholeFileBytes;
    for (std::size_t i = 0; i < c.lines.size(); ++i)
      if (whole || Sampled(i, c.lines.size())) std::cout << "L " << i << " " << c.lines[i] << "\n";
  }
  return 0;
}

struct Entry {
  std::string hash;  ///< "presence": existence only
  std::size_t line_count = 0;
  std::map<std::size_t, std::string> lines;
};

std::vector<std::string> Tokens(const std::string& line) {
  std::vector<std::string> tokens;
  std::string current;
  for (char ch : line) {
    if (std::string_view(" ,\t:=[]{}\"()").find(ch) != std::string_view::npos) {
      if (!current.empty()) tokens.push_back(current);
      current.clear();
      tokens.push_back(std::string(1, ch));
    } else {
      current += ch;
    }
  }
  if (!current.empty()) tokens.push_back(current);
  return tokens;
}

bool Number(const std::string& token, double* value) {
  if (token.empty()) return false;
  char* end = nullptr;
  *value = std::strtod(token.c_str(), &end);
  return end == token.c_str() + token.size();
}

/// Largest relative difference of the numbers of two lines; -1 if their text differs.
double LineDifference(const std::string& a, const std::string& b) {
  const auto ta = Tokens(a), tb = Tokens(b);
  if (ta.size() != tb.size()) return -1.0;
  double worst = 0.0;
  for (std::size_t i = 0; i < ta.size(); ++i) {
    if (ta[i] == tb[i]) continue;
    double x, y;
    if (!Number(ta[i], &x) || !Number(tb[i], &y)) return -1.0;
    if (std::isnan(x) && std::isnan(y)) continue;
    const double scale = std::max(std::abs(x), std::abs(y));
    worst = std::max(worst, scale == 0.0 ? 0.0 : std::abs(x - y) / scale);
  }
  return worst;
}

int Compare(const fs::path& dir, const fs::path& manifest_file) {
  std::ifstream in(manifest_file);
  if (!in) {
    std::cerr << manifest_file.string() << ": cannot read the manifest\n";
    return 2;
  }
  std::map<std::string, Entry> manifest;
  Entry* current = nullptr;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("file ", 0) == 0) {
      std::istringstream s(line.substr(5));
      std::string path;
      Entry e;
      s >> path >> e.hash >> e.line_count;
      current = &(manifest[path] = e);
    } else if (line.rfind("L ", 0) == 0 && current != nullptr) {
      const std::size_t space = line.find(' ', 2);
      current->lines[std::stoul(line.substr(2, space - 2))] =
          space == std::string::npos ? "" : line.substr(space + 1);
    }
  }
  int failures = 0, identical = 0, within = 0;
  for (const auto& [path, e] : manifest) {
    const fs::path file = dir / path;
    if (!fs::is_regular_file(file)) {
      std::cout << "MISSING  " << path << "\n";
      ++failures;
      continue;
    }
    if (e.hash == "presence") {
      ++identical;
      continue;
    }
    const Content c = Read(file);
    char hash[17];
    std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(c.hash));
    if (e.hash == hash) {
      ++identical;
      continue;
    }
    if (c.lines.size() != e.line_count) {
      std::cout << "DIFFERS  " << path << ": " << c.lines.size() << " lines, recorded "
                << e.line_count << "\n";
      ++failures;
      continue;
    }
    double worst = 0.0;
    std::size_t bad_line = 0;
    for (const auto& [index, text] : e.lines) {
      const double d = LineDifference(text, c.lines[index]);
      if (d < 0.0 || d > worst) {
        worst = d < 0.0 ? INFINITY : d;
        bad_line = index + 1;
      }
      if (d < 0.0) break;
    }
    if (worst > kRelativeTolerance) {
      std::cout << "DIFFERS  " << path << ": line " << bad_line << " "
                << (std::isinf(worst) ? std::string("text differs")
                                      : "numbers differ by " + std::to_string(worst) + " relative")
                << "\n  recorded: " << e.lines.at(bad_line - 1) << "\n  now:      "
                << c.lines[bad_line - 1] << "\n";
      ++failures;
    } else {
      std::printf("WITHIN   %s: not byte-identical; recorded lines agree to %.3g relative\n",
                  path.c_str(), worst);
      ++within;
    }
  }
  int added = 0;
  for (const fs::path& rel : Files(dir)) {
    if (!manifest.contains(rel.generic_string())) {
      std::cout << "NEW      " << rel.generic_string() << " (not in the manifest)\n";
      ++added;
    }
  }
  std::cout << manifest.size() << " recorded files: " << identical << " identical, " << within
            << " within 1e-12 relative, " << failures << " failing; " << added << " new\n";
  return failures == 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  if (args.size() == 2 && args[0] == "record") return Record(args[1]);
  if (args.size() == 3 && args[0] == "compare") return Compare(args[1], args[2]);
  std::cerr << "usage: regression_fingerprint record DIR > MANIFEST\n"
               "       regression_fingerprint compare DIR MANIFEST\n";
  return 2;
}
