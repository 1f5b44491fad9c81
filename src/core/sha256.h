#pragma once
// SHA-256 (FIPS 180-4) of a byte string, as lowercase hex: the content digest of an input file
// a configuration names (a resource layout CSV, a density mask PNG), so that the configuration
// hash changes when the file does and `sha256sum FILE` shows the same text.
#include <string>
#include <string_view>

namespace sf {

std::string sha256_hex(std::string_view bytes);

}  // namespace sf
