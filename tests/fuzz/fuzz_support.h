#pragma once
// Shared by the libFuzzer targets (tests/fuzz/*_fuzz.cc): an input is bad input or good input,
// never a crash. InputError (a message for the user) is the expected outcome of bad input;
// any other exception escapes and libFuzzer reports it as a crash.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "sixdof/core/error.h"

namespace sixdof::fuzz {

inline std::string_view Text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

/// Runs `f`, accepting InputError; every message must be non-empty.
template <typename F>
void ExpectInputErrorAtMost(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    if (std::string(e.what()).empty()) __builtin_trap();
  }
}

}  // namespace sixdof::fuzz
