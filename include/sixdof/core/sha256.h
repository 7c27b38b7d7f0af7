#pragma once
// SHA-256 (FIPS 180-4) of a byte string, for the provenance of results (core/provenance.h): the
// digest of every input file read. Plain, portable code; checked against the FIPS 180-2 examples.

#include <string>
#include <string_view>

namespace sixdof {

/// The digest as 64 lowercase hexadecimal digits.
std::string Sha256Hex(std::string_view bytes);

}  // namespace sixdof
