#include "eval/difficulty.hpp"

#include <atomic>
#include <exception>
#include <mutex>
#include <thread>

namespace fb {

std::vector<std::optional<MapDescriptors>> describeEpisodes(const MapSet& maps, int episodes, uint64_t seed,
                                                            int threads) {
  const int distinct = maps.fixed_maps > 0 ? std::min(maps.fixed_maps, episodes) : episodes;
  std::vector<std::optional<MapDescriptors>> per_map(distinct);
  std::atomic<int> next{0};
  std::exception_ptr error;
  std::mutex m;
  auto worker = [&] {
    for (int i = next++; i < distinct; i = next++) {
      try {
        per_map[i] = describeMap(maps.map_for(i, episodeSeed(seed, i)));
      } catch (...) {
        std::lock_guard<std::mutex> l(m);
        if (!error) error = std::current_exception();
        next = distinct;
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < std::max(1, std::min(threads, distinct)); ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  std::vector<std::optional<MapDescriptors>> out(episodes);
  for (int i = 0; i < episodes; ++i) out[i] = per_map[i % distinct];
  return out;
}

void attachDescriptors(std::vector<EpisodeResult>& results, const std::vector<std::optional<MapDescriptors>>& d,
                       double v_max_mps) {
  for (size_t i = 0; i < results.size() && i < d.size(); ++i) {
    results[i].map_descriptors = d[i];
    results[i].score = d[i] ? barnScore(results[i].outcome == Outcome::kSuccess, results[i].time_s,
                                        referenceTime(*d[i], v_max_mps))
                            : std::nan("");
  }
}

std::vector<DifficultyBinStats> byDifficulty(const std::vector<EpisodeResult>& results) {
  std::vector<DifficultyBinStats> bins(kDifficultyBins);
  for (int b = 0; b < kDifficultyBins; ++b) bins[b].bin = b;
  for (const EpisodeResult& r : results) {
    if (!r.map_descriptors) continue;
    DifficultyBinStats& s = bins[difficultyBin(r.map_descriptors->difficulty)];
    ++s.episodes;
    s.successes += r.outcome == Outcome::kSuccess;
  }
  std::vector<DifficultyBinStats> out;
  for (DifficultyBinStats& s : bins)
    if (s.episodes > 0) s.interval = wilsonInterval(s.successes, s.episodes), out.push_back(s);
  return out;
}

}  // namespace fb
