#pragma once
// Seeds of episodes, below both the evaluator and the trainer. Every per-episode seed comes from
// SplitMix64 and carries its stream in the top bit: the evaluation stream (compare's starts and
// maps) has it clear, the validation stream (train_leader's greedy checks) has it set, so no
// validation episode can ever be a compare episode, by construction rather than by chance.
#include <cstdint>

namespace fb {

/// SplitMix64 (Steele, Lea and Flood 2014): a bijection of 64-bit words with good mixing.
uint64_t splitmix64(uint64_t x);

enum class SeedStream : uint64_t { kEvaluation = 0, kValidation = 1 };

/// `h` with its top bit replaced by the stream's tag.
constexpr uint64_t inStream(uint64_t h, SeedStream s) {
  return (h & ~(uint64_t{1} << 63)) | (static_cast<uint64_t>(s) << 63);
}

/// Start seed of compare's episode i under the run seed `seed` (evaluation stream).
uint64_t episodeSeed(uint64_t seed, int i);
/// Seed of the generated room of the episode whose start seed is `episode_seed`; `family`
/// separates the room families (evaluation stream).
uint64_t episodeMapSeed(uint64_t episode_seed, uint64_t family);
/// Seeds of the validation episodes (validation stream, disjoint from every evaluation seed).
uint64_t validationSeed(int i);

}  // namespace fb
