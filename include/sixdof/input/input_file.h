#pragma once
// Reading an input file's text, with the one message format for files that cannot be read.

#include <filesystem>
#include <string>
#include <string_view>

namespace sixdof {

/// The whole file as bytes. Throws InputError naming the file: "expected an existing
/// <what>", "a readable <what> (reason)", "a <what>, not a directory".
std::string ReadInputFile(const std::filesystem::path& file, std::string_view what);

}  // namespace sixdof
