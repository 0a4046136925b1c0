// Distributions over dense state numbers as flat arrays: the chunk walk's
// inner loops accumulate into a dense scratch array indexed by state and keep
// the list of states touched, so no ordered map and no per-entry allocation
// is on their path.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

namespace olc {

// Sorted by state, each state once; iterates like a std::map<int, S>.
template <class S>
using SparseDistribution = std::vector<std::pair<int, S>>;

// The probability of x under d (0 outside its support): binary search.
template <class S>
S probability_of(const SparseDistribution<S>& d, int x) {
  auto it = std::lower_bound(d.begin(), d.end(), x, [](const auto& e, int key) { return e.first < key; });
  return it != d.end() && it->first == x ? it->second : S(0);
}

// A dense array over states that remembers which entries the current
// accumulation wrote (a generation stamp per entry, so starting a new one
// costs nothing). take() hands out the accumulated entries sorted by state.
template <class S>
class DenseAccumulator {
 public:
  void resize(std::size_t n) {
    if (value_.size() < n) {
      value_.resize(n);
      stamp_.resize(n, 0);
    }
  }
  bool contains(int x) const { return stamp_[static_cast<std::size_t>(x)] == generation_; }
  // Only where contains(x).
  const S& at(int x) const { return value_[static_cast<std::size_t>(x)]; }
  void add(int x, const S& p) {
    const auto i = static_cast<std::size_t>(x);
    if (stamp_[i] != generation_) {
      stamp_[i] = generation_;
      value_[i] = p;  // an assignment: a stale entry's precision never survives (MPFR)
      touched_.push_back(x);
    } else {
      value_[i] += p;
    }
  }
  void set(int x, const S& p) {
    const auto i = static_cast<std::size_t>(x);
    if (stamp_[i] != generation_) {
      stamp_[i] = generation_;
      touched_.push_back(x);
    }
    value_[i] = p;
  }
  bool empty() const { return touched_.empty(); }
  // Ends the accumulation; the entries in state order (a scan of the stamps
  // where the touched states are dense, a sort where they are few).
  SparseDistribution<S> take() {
    SparseDistribution<S> out;
    out.reserve(touched_.size());
    if (touched_.size() * 16 > value_.size()) {
      for (std::size_t x = 0; x < value_.size(); ++x)
        if (stamp_[x] == generation_) out.emplace_back(static_cast<int>(x), std::move(value_[x]));
    } else {
      std::sort(touched_.begin(), touched_.end());
      for (int x : touched_) out.emplace_back(x, std::move(value_[static_cast<std::size_t>(x)]));
    }
    clear();
    return out;
  }
  // Ends the accumulation; the entries in the order first touched (for a
  // walk that only sums over them again: no sort).
  std::vector<std::pair<int, S>> take_unsorted() {
    std::vector<std::pair<int, S>> out;
    out.reserve(touched_.size());
    for (int x : touched_) out.emplace_back(x, std::move(value_[static_cast<std::size_t>(x)]));
    clear();
    return out;
  }
  // Ends the accumulation without reading it.
  void clear() {
    touched_.clear();
    if (++generation_ == 0) {  // wrapped: no stamp may look current
      std::fill(stamp_.begin(), stamp_.end(), 0);
      generation_ = 1;
    }
  }

 private:
  std::vector<S> value_;
  std::vector<std::uint32_t> stamp_;
  std::uint32_t generation_ = 1;
  std::vector<int> touched_;
};

// Per-thread scratch accumulators over n entries, one per slot: the walks run
// on parallel_map's workers, and allocating a dense array per start state
// would cost more than the walk. Users of one slot never overlap, and each
// starts afresh: what an exception left behind is cleared on acquiring.
template <class S>
DenseAccumulator<S>& scratch_accumulator(int slot, std::size_t n) {
  thread_local std::vector<std::unique_ptr<DenseAccumulator<S>>> pool;
  const auto i = static_cast<std::size_t>(slot);
  if (pool.size() <= i) pool.resize(i + 1);
  if (!pool[i]) pool[i] = std::make_unique<DenseAccumulator<S>>();
  pool[i]->resize(n);
  pool[i]->clear();
  return *pool[i];
}

// Slots of scratch_accumulator, one per independent use.
enum ScratchSlot : int {
  kForwardSlot = 0,
  kBackwardSlot = 1,
  kMarginalSlot = 2,
  kPairSlot = 3,
  kStateActionSlot = 4,
  kFirstDepthSlot = 8  // and up: sums per depth (two per depth)
};

// Terms added under 64-bit keys and summed per key at the end (a sort, no
// allocation per term): sums over many lists whose keys repeat across them.
template <class S>
class SumByKey {
 public:
  void add(std::uint64_t key, S value) { terms_.emplace_back(key, std::move(value)); }
  // The sums in key order; equal keys summed in the order they were added.
  std::vector<std::pair<std::uint64_t, S>> sums() {
    std::stable_sort(terms_.begin(), terms_.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
    std::vector<std::pair<std::uint64_t, S>> out;
    for (auto& [key, value] : terms_) {
      if (!out.empty() && out.back().first == key)
        out.back().second += value;
      else
        out.emplace_back(key, std::move(value));
    }
    terms_.clear();
    return out;
  }

 private:
  std::vector<std::pair<std::uint64_t, S>> terms_;
};

// into += scale * d for sorted d (a merge; into stays sorted).
template <class S>
void add_sorted(SparseDistribution<S>& into, const SparseDistribution<S>& d, const S& scale) {
  if (into.empty()) {
    into.reserve(d.size());
    for (const auto& [x, p] : d) into.emplace_back(x, scale * p);
    return;
  }
  SparseDistribution<S> out;
  out.reserve(into.size() + d.size());
  auto i = into.begin();
  auto j = d.begin();
  while (i != into.end() || j != d.end()) {
    if (j == d.end() || (i != into.end() && i->first < j->first)) {
      out.push_back(std::move(*i++));
    } else if (i == into.end() || j->first < i->first) {
      out.emplace_back(j->first, scale * j->second);
      ++j;
    } else {
      out.emplace_back(i->first, i->second + scale * j->second);
      ++i;
      ++j;
    }
  }
  into = std::move(out);
}

}  // namespace olc
