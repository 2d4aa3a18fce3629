// Test helper of the chart tests: the size of a PNG file.
#pragma once

#include <cstdint>
#include <string>
#include <utility>

#include "model/file_io.h"

namespace dta::testing {

// width and height of a PNG from its IHDR chunk (bytes 16..23, big-endian); {0, 0} if not a PNG
inline std::pair<std::uint32_t, std::uint32_t> png_size(const std::string& path) {
  const std::string b = read_file_text(path);
  if (b.size() < 24 || b.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0 || b.compare(12, 4, "IHDR") != 0) return {0, 0};
  auto be = [&](std::size_t at) {
    std::uint32_t v = 0;
    for (std::size_t k = 0; k < 4; ++k) v = (v << 8) | static_cast<unsigned char>(b[at + k]);
    return v;
  };
  return {be(16), be(20)};
}

}  // namespace dta::testing
