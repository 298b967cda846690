#include "world/seeding.hpp"

namespace fb {

uint64_t splitmix64(uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

uint64_t episodeSeed(uint64_t seed, int i) {
  return inStream(splitmix64(splitmix64(seed) + static_cast<uint64_t>(i)), SeedStream::kEvaluation);
}

uint64_t episodeMapSeed(uint64_t episode_seed, uint64_t family) {
  return inStream(splitmix64(episode_seed ^ family), SeedStream::kEvaluation);
}

uint64_t validationSeed(int i) {
  return inStream(splitmix64(0x56414C4944ull * 1000003ull + static_cast<uint64_t>(i)), SeedStream::kValidation);
}

}  // namespace fb
