#pragma once
// Seeds of episodes, below both the evaluator and the trainer. Every seed is drawn from a tagged
// stream, so that no two (stream, run seed, index) triples can give the same seed:
//  - the evaluation stream (compare's starts and maps) has the top bit clear;
//  - every other stream has the top bit set, and below it a bijection of 63-bit words (mix63) of
//    the triple packed as stream (3 bits) | run seed (28 bits) | index (32 bits).
// Two different triples are two different packed words, so their seeds differ, by construction
// rather than by chance, whatever the episode count (the counts are capped below 2^32).
#include <cstdint>

namespace fb {

/// SplitMix64 (Steele, Lea and Flood 2014): a bijection of 64-bit words with good mixing.
uint64_t splitmix64(uint64_t x);

/// A bijection of the 63-bit words (the top bit of the argument is ignored, that of the result is
/// clear): SplitMix64's finaliser with its products and shifts taken modulo 2^63.
uint64_t mix63(uint64_t x);
/// The inverse of mix63 on 63-bit words (tests use it).
uint64_t unmix63(uint64_t y);

/// The tagged streams outside evaluation.
enum class Stream : uint64_t {
  kTrainingStart = 1,    ///< a training episode's start (index: the episode)
  kTrainingRng = 2,      ///< the trainer's generators (index: 1 sampling, 2 actions, 3 curriculum)
  kValidationHard = 3,   ///< the starts of the validation episodes in the hard room
  kValidationMap = 4,    ///< the generated rooms of the generalization validation
  kValidationStart = 5,  ///< the starts in those rooms
};

constexpr uint64_t kMaxStreamSeed = (uint64_t{1} << 28) - 1;   ///< 268,435,455
constexpr uint64_t kMaxStreamIndex = (uint64_t{1} << 32) - 1;

/// The seed of (stream, run seed, index), top bit set. Throws std::out_of_range when the seed or
/// the index leaves its field.
uint64_t streamSeed(Stream stream, uint64_t seed, uint64_t index);

/// Start seed of compare's episode i under the run seed `seed` (evaluation stream).
uint64_t episodeSeed(uint64_t seed, int i);
/// Seed of the generated room of the episode whose start seed is `episode_seed`; `family`
/// separates the room families (evaluation stream).
uint64_t episodeMapSeed(uint64_t episode_seed, uint64_t family);
/// Start seed of validation episode i in the hard room (the kValidationHard stream).
uint64_t validationSeed(int i);

}  // namespace fb
