#pragma once
// One --seed seeds everything. Each consumer (SUMO, route, radar i, wind i, link, placement, batch
// run i) gets its own stream, derived with SplitMix64 so that the streams are unrelated to each
// other.
#include <cstdint>

namespace standoff::cosim {

inline uint64_t splitmix64(uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

enum class SeedStream : uint64_t {
  Route = 1,
  Placement = 2,
  Link = 3,
  Radar = 100,
  Wind = 200,  // + slot: each aircraft's gusts
  BatchRun = 1000
};

inline uint64_t deriveSeed(uint64_t seed, SeedStream stream, uint64_t index = 0) {
  return splitmix64(splitmix64(seed) ^ splitmix64(static_cast<uint64_t>(stream) + index));
}

}  // namespace standoff::cosim
