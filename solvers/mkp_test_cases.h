// Test support: the small generated MKP instances the multiple-knapsack tests cross-check
// against brute force, and larger generated ones (not part of the library).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "solvers/instance_generator.h"
#include "solvers/problems.h"

namespace dta::solvers::testing_cases {

struct GeneratedCase {
  MkpInstance instance;
  std::string label;  // "CLASS CAPACITIES seed S"
};

// every standard class of the generator, similar and dissimilar capacities, seeds 1 to `seeds`:
// n = n_min + seed % n_mod items, m = 2 + seed % m_mod knapsacks, range 20 every third seed
// (many ties) and 100 otherwise, restrictions (allow probability 0.7) every second seed
inline std::vector<GeneratedCase> generated_small_cases(std::uint64_t seeds, int n_min, int n_mod,
                                                        int m_mod) {
  const InstanceClass classes[] = {InstanceClass::Uncorrelated, InstanceClass::WeaklyCorrelated,
                                   InstanceClass::StronglyCorrelated,
                                   InstanceClass::InverseStronglyCorrelated,
                                   InstanceClass::SubsetSum};
  std::vector<GeneratedCase> out;
  for (InstanceClass cls : classes) {
    for (CapacityKind cap : {CapacityKind::Similar, CapacityKind::Dissimilar}) {
      for (std::uint64_t seed = 1; seed <= seeds; ++seed) {
        GeneratorOptions g;
        g.instance_class = cls;
        g.capacities = cap;
        g.n = n_min + static_cast<int>(seed % static_cast<std::uint64_t>(n_mod));
        g.m = 2 + static_cast<int>(seed % static_cast<std::uint64_t>(m_mod));
        g.range = seed % 3 == 0 ? 20 : 100;
        g.allow_probability = seed % 2 == 0 ? 0.7 : 1.0;
        g.seed = seed;
        out.push_back({generate_mkp(g), std::string(to_string(cls)) + " " +
                                            std::string(to_string(cap)) + " seed " +
                                            std::to_string(seed)});
      }
    }
  }
  return out;
}

// the generator's inverse strongly correlated instance with dissimilar capacities, range 1000
inline MkpInstance iscor_dissimilar(int n, int m, std::uint64_t seed) {
  GeneratorOptions g;
  g.instance_class = InstanceClass::InverseStronglyCorrelated;
  g.capacities = CapacityKind::Dissimilar;
  g.n = n;
  g.m = m;
  g.seed = seed;
  return generate_mkp(g);
}

}  // namespace dta::solvers::testing_cases
