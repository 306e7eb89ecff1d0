#pragma once
/// The nearest-first greedy baseline (grid::greedy_baseline_action) played to the end of an episode, fast:
/// built once per map, it holds the distances between the map's locations (start, boxes, stands) and, per
/// location, the safe boxes and the stands sorted by distance, so that one greedy decision is a short scan
/// over bit masks instead of a list of legal actions; and it remembers the completions it has played (the
/// greedy episode from a state depends on that state only), so that completions of a training run that meet
/// on the same state are played once. Results are exactly those of `complete_greedily` (a test compares them
/// on random states); maps with more than 64 boxes or 32 stands take the reference implementation.
#include <cstdint>
#include <vector>

#include "core/grid/GridEnv.h"

namespace eurosim::grid {

/// What an episode gains from a state to its end: deliveries, picks and updates.
struct OutcomeGain {
  int delivered = 0;
  int picked = 0;
  int updates = 0;
};

class GreedyCompletion {
 public:
  /// A state in the completion's compact form, prepared once for completing several actions from it.
  struct Start {
    std::uint64_t available = 0;  ///< bit b: box b on the board
    std::uint32_t open = 0;       ///< bit s: stand s open
    int available_count = 0;
    int open_count = 0;
    int location = -1;            ///< start 0, box b 1 + b, stand s 1 + n + s; -1: between locations
    int carried = 0;
    int updates = 0;
    bool ended = false;           ///< crashed or timed out
    OutcomeGain gain;             ///< gained since the state (0 in a prepared Start)
    const GridState* state = nullptr;
  };

  /// `cache_entries`: remembered completions (rounded up to a power of two; 0: none). The table is
  /// allocated on first use. [Limit: cache_entries <= 2^24]
  explicit GreedyCompletion(const GridEnv& env, std::size_t cache_entries = std::size_t{1} << 14);

  /// Gain of the greedy episode from `s` to its end (0 when `s` is terminal). Not thread-safe: the cache
  /// changes; use one object per thread.
  OutcomeGain complete(const GridState& s) const;

  /// Gain of applying the legal action `a` in `s`, then completing greedily.
  OutcomeGain complete_after(const GridState& s, GridAction a) const;

  /// The same for several actions of one state: `prepare` once (the Start refers to `s`, which must outlive
  /// it), then `complete_after` for each action.
  void prepare(const GridState& s, Start& out) const;
  OutcomeGain complete_after(const Start& s, GridAction a) const;

  /// Plays the actions of `plan` that are legal when their turn comes (the others are skipped), then
  /// completes greedily: any action sequence becomes a legal, complete episode (the local search's decoder).
  /// Appends the actions played to `played` when given (the cache then goes unused).
  OutcomeGain complete_plan(const Start& s, const std::vector<GridAction>& plan, std::vector<GridAction>* played) const;

  /// Completions ended by a cached state, and completions played, since construction.
  std::uint64_t cache_hits() const { return hits_; }
  std::uint64_t completions() const { return completions_; }

 private:
  struct Entry {
    std::uint64_t key[3] = {0, 0, 0};
    OutcomeGain gain;
    bool used = false;
  };

  int location_of(Cell c) const;
  void apply(Start& r, GridAction a, int duration) const;
  void play(Start& r, std::vector<GridAction>* record = nullptr) const;
  bool ended(const Start& r) const;
  OutcomeGain reference_after(const GridState& s, GridAction a) const;
  void key_of(const Start& r, std::uint64_t key[3]) const;
  const Entry* find(const std::uint64_t key[3]) const;
  void remember(const std::uint64_t key[3], OutcomeGain gain) const;

  const GridEnv& env_;
  int n_ = 0;
  int m_ = 0;
  int locs_ = 0;
  int capacity_ = 0;
  int limit_ = 0;                 // time limit in updates, 0: none
  bool fast_ = false;             // boxes <= 64, stands <= 32: a state packs into bit masks
  std::uint64_t safe_ = 0;        // bit b: box b is not threatened
  std::vector<int> cell_location_;  // per cell: location index or -1
  std::vector<int> dist_;           // [location][target]: targets are boxes 0..n-1, then stands
  std::vector<int> safe_by_distance_;    // [location][rank] -> safe box, nearest first (ties: lower index)
  std::vector<int> stands_by_distance_;  // [location][rank] -> stand
  int safe_count_ = 0;
  std::size_t cache_size_ = 0;
  mutable std::vector<Entry> cache_;
  mutable std::uint64_t hits_ = 0;
  mutable std::uint64_t completions_ = 0;
};

}  // namespace eurosim::grid
