#include "world/seeding.hpp"

#include <stdexcept>
#include <string>

namespace fb {
namespace {
constexpr uint64_t kLow63 = ~(uint64_t{1} << 63);
constexpr uint64_t kM1 = 0xBF58476D1CE4E5B9ull, kM2 = 0x94D049BB133111EBull;  // odd: invertible mod 2^63

/// The inverse of an odd multiplier modulo 2^64 (and so modulo 2^63), by Newton's iteration.
constexpr uint64_t inverse(uint64_t a) {
  uint64_t x = a;
  for (int i = 0; i < 6; ++i) x *= 2 - a * x;
  return x;
}
/// The inverse of y = x ^ (x >> s) on 63-bit words.
uint64_t unshift(uint64_t y, int s) {
  uint64_t x = y;
  for (int k = s; k < 63; k += s) x = y ^ (x >> s);
  return x & kLow63;
}
}  // namespace

uint64_t splitmix64(uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * kM1;
  x = (x ^ (x >> 27)) * kM2;
  return x ^ (x >> 31);
}

uint64_t mix63(uint64_t x) {
  x &= kLow63;
  x = ((x ^ (x >> 30)) * kM1) & kLow63;
  x = ((x ^ (x >> 27)) * kM2) & kLow63;
  return x ^ (x >> 31);
}

uint64_t unmix63(uint64_t y) {
  uint64_t x = unshift(y & kLow63, 31);
  x = unshift((x * inverse(kM2)) & kLow63, 27);
  return unshift((x * inverse(kM1)) & kLow63, 30);
}

uint64_t streamSeed(Stream stream, uint64_t seed, uint64_t index) {
  if (seed > kMaxStreamSeed) throw std::out_of_range("seed " + std::to_string(seed) + " exceeds " + std::to_string(kMaxStreamSeed));
  if (index > kMaxStreamIndex) throw std::out_of_range("episode index " + std::to_string(index) + " exceeds 2^32 - 1");
  const uint64_t packed = (static_cast<uint64_t>(stream) << 60) | (seed << 32) | index;
  return mix63(packed) | (uint64_t{1} << 63);
}

uint64_t episodeSeed(uint64_t seed, int i) {
  return splitmix64(splitmix64(seed) + static_cast<uint64_t>(i)) & kLow63;
}

uint64_t episodeMapSeed(uint64_t episode_seed, uint64_t family) {
  return splitmix64(episode_seed ^ family) & kLow63;
}

uint64_t validationSeed(int i) { return streamSeed(Stream::kValidationHard, 0, static_cast<uint64_t>(i)); }

}  // namespace fb
