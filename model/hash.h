// Text hashes for fingerprints and the checksums of log lines: 64-bit FNV-1a, written as 16
// lower-case hex digits. Every file that carries one (runs.log, evaluations.csv, bench.json)
// depends on these exact functions, so they live once, here.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

namespace dta {

// 64-bit FNV-1a of `text`, continuing from `hash` (chain calls to hash several pieces)
inline std::uint64_t fnv1a(std::string_view text, std::uint64_t hash = 0xcbf29ce484222325ULL) {
  for (unsigned char c : text) {
    hash ^= c;
    hash *= 0x100000001b3ULL;
  }
  return hash;
}

// "%016llx": 16 lower-case hex digits
inline std::string hex64(std::uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

}  // namespace dta
