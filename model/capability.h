// The seven capabilities of docs/model.md#entities with their file names and short names, and a small set type.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace dta {

enum class Capability : std::uint8_t {
  ElectroOptical = 0,  // ELECTRO_OPTICAL, EO
  InfraRed,            // INFRA_RED, IR
  SarRadar,            // SAR_RADAR, SAR
  Chemical,            // CHEMICAL, C
  Radiation,           // RADIATION, N
  Bomb,                // BOMB, B
  Missile,             // MISSILE, M
};

inline constexpr int kCapabilityCount = 7;

inline constexpr std::array<Capability, kCapabilityCount> kAllCapabilities = {
    Capability::ElectroOptical, Capability::InfraRed, Capability::SarRadar, Capability::Chemical,
    Capability::Radiation,      Capability::Bomb,     Capability::Missile};

inline constexpr int index_of(Capability c) { return static_cast<int>(c); }

// The name used in scenario files, e.g. "ELECTRO_OPTICAL".
std::string_view file_name(Capability c);
// The short name of docs/model.md#capabilities, e.g. "EO".
std::string_view short_name(Capability c);
// Parses a file name or a short name (exact, upper case); nullopt if it is neither.
std::optional<Capability> parse_capability(std::string_view name);

// A set of capabilities, one bit per capability.
class CapabilitySet {
 public:
  constexpr CapabilitySet() = default;
  constexpr CapabilitySet(std::initializer_list<Capability> caps) {
    for (Capability c : caps) insert(c);
  }
  static constexpr CapabilitySet from_bits(std::uint8_t bits) {
    CapabilitySet s;
    s.bits_ = static_cast<std::uint8_t>(bits & 0x7f);
    return s;
  }
  constexpr void insert(Capability c) { bits_ = static_cast<std::uint8_t>(bits_ | (1u << index_of(c))); }
  constexpr bool contains(Capability c) const { return (bits_ >> index_of(c)) & 1u; }
  constexpr bool empty() const { return bits_ == 0; }
  constexpr int size() const { return __builtin_popcount(bits_); }
  constexpr std::uint8_t bits() const { return bits_; }
  // members in enum order
  std::vector<Capability> members() const;
  friend constexpr bool operator==(CapabilitySet, CapabilitySet) = default;

 private:
  std::uint8_t bits_ = 0;
};

// "BOMB,MISSILE" (file names, enum order).
std::string to_file_list(CapabilitySet caps);

}  // namespace dta
