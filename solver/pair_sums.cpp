// SPDX-License-Identifier: MIT
#include "solver/pair_sums.hpp"

#include <algorithm>

#include "solver/simd.hpp"

namespace ovaldem::solver {

// Each thread indexes the elements of its share of the element blocks,
// scanning all the pairs for theirs in increasing pair order: the same
// index for any thread count. (Serial, it was 1.6% of a step on two
// threads at 10^5 elements.)
void PairSums::index(const ContactPairs& pairs, std::size_t elements, ThreadPool& pool) {
  const std::size_t m = pairs.size();
  pairs_ = static_cast<std::int32_t>(m);
  const std::size_t blocks = (elements + kElementBlock - 1) / kElementBlock;
  static_assert(kElementBlock % kSumGroup == 0);
  const std::size_t groups = (elements + kSumGroup - 1) / kSumGroup;
  count_.resize(elements);
  group_start_.resize(groups + 1);
  needs_.assign(blocks, PairBlockRange{});
  const int threads = pool.threads();
  // (A struct, not a structured binding: clang 14 cannot capture one.)
  struct Share {
    std::size_t begin, end;  // elements
    bool holds(std::int32_t e) const { return static_cast<std::size_t>(e) - begin < end - begin; }
  };
  auto share = [&](int t) {
    const std::size_t first = blocks * static_cast<std::size_t>(t) / static_cast<std::size_t>(threads);
    const std::size_t last = blocks * static_cast<std::size_t>(t + 1) / static_cast<std::size_t>(threads);
    return Share{std::min(elements, first * kElementBlock), std::min(elements, last * kElementBlock)};
  };
  const std::int32_t* I = pairs.i.data();
  const std::int32_t* J = pairs.j.data();
  // Each group's rounds x kSumGroup entries, first as sizes.
  pool.for_blocks(threads, [&](int t, int) {
    const Share mine = share(t);
    const std::size_t begin = mine.begin, end = mine.end;
    std::fill(count_.begin() + static_cast<std::ptrdiff_t>(begin), count_.begin() + static_cast<std::ptrdiff_t>(end),
              0);
    for (std::size_t k = 0; k < m; ++k)
      for (const std::int32_t e : {I[k], J[k]})
        if (mine.holds(e)) ++count_[static_cast<std::size_t>(e)];
    for (std::size_t g = begin / kSumGroup; g < (end + kSumGroup - 1) / kSumGroup; ++g) {
      const auto first = count_.begin() + static_cast<std::ptrdiff_t>(g * kSumGroup);
      const auto last = count_.begin() + static_cast<std::ptrdiff_t>(std::min(end, (g + 1) * kSumGroup));
      group_start_[g + 1] = *std::max_element(first, last) * static_cast<std::int32_t>(kSumGroup);
    }
  });
  group_start_[0] = 0;
  for (std::size_t g = 0; g < groups; ++g) group_start_[g + 1] += group_start_[g];
  // (reserve first: it takes what is asked, where a growing resize may take
  // up to twice that)
  slots_.reserve(static_cast<std::size_t>(group_start_[groups]));
  slots_.resize(static_cast<std::size_t>(group_start_[groups]));
  pool.for_blocks(threads, [&](int t, int) {
    const Share mine = share(t);
    const std::size_t begin = mine.begin, end = mine.end;
    // Unused entries name PairForces' zero entries (2 M: torque, M: forces).
    std::fill(slots_.begin() + group_start_[begin / kSumGroup],
              slots_.begin() + group_start_[(end + kSumGroup - 1) / kSumGroup], 2 * pairs_);
    std::fill(count_.begin() + static_cast<std::ptrdiff_t>(begin), count_.begin() + static_cast<std::ptrdiff_t>(end),
              0);
    auto place = [&](std::int32_t element, std::int32_t slot, std::int32_t pair) {
      if (!mine.holds(element)) return;  // another thread's
      const auto e = static_cast<std::size_t>(element);
      const std::size_t round = static_cast<std::size_t>(count_[e]++);
      slots_[static_cast<std::size_t>(group_start_[e / kSumGroup]) + round * kSumGroup + e % kSumGroup] = slot;
      PairBlockRange& need = needs_[e / kElementBlock];
      const auto pair_block = static_cast<std::int32_t>(static_cast<std::size_t>(pair) / kPairBlock);
      need.first = std::min(need.first, pair_block);
      need.last = std::max(need.last, pair_block);
    };
    for (std::int32_t k = 0; k < pairs_; ++k) {  // in increasing pair order
      place(I[k], k, k);
      place(J[k], pairs_ + k, k);
    }
  });
}

namespace {

// Entry `slot` of the torques is the pair's first body's (slot < M) or its
// second's (M + k); the force of a second body is the pair's reversed,
// -1 x f (exact). The padding slot 2 M reads the zero entries.
OVALDEM_SIMD_KERNEL(void, sum_rounds,
                    (const std::int32_t* slots, std::size_t rounds, std::size_t n, std::int32_t pairs,
                     const PairForces& f, double* __restrict fx, double* __restrict fy, double* __restrict torque),
                    (slots, rounds, n, pairs, f, fx, fy, torque), {
                      const double *pfx = f.fx.data(), *pfy = f.fy.data(), *pt = f.torque.data();
                      for (std::size_t m = 0; m < n; ++m) fx[m] = fy[m] = torque[m] = 0.0;
                      for (std::size_t r = 0; r < rounds; ++r) {
                        const std::int32_t* slot = slots + r * PairSums::kSumGroup;
                        _Pragma("omp simd") for (std::size_t m = 0; m < n; ++m) {
                          const std::int32_t s = slot[m];
                          const bool second = s >= pairs;
                          const std::int32_t pair = second ? s - pairs : s;
                          const double sign = second ? -1.0 : 1.0;
                          fx[m] += sign * pfx[pair];
                          fy[m] += sign * pfy[pair];
                          torque[m] += pt[s];
                        }
                      }
                    })

}  // namespace

void PairSums::sum(std::size_t block, std::size_t n, const PairForces& f, double* fx, double* fy,
                   double* torque) const {
  const auto group_size = static_cast<std::int32_t>(kSumGroup);
  for (std::size_t m = 0; m < n; m += kSumGroup) {
    const std::size_t g = (block * kElementBlock + m) / kSumGroup;
    const auto rounds = static_cast<std::size_t>((group_start_[g + 1] - group_start_[g]) / group_size);
    sum_rounds(slots_.data() + group_start_[g], rounds, std::min(kSumGroup, n - m), pairs_, f, fx + m, fy + m,
               torque + m);
  }
}

std::size_t PairSums::bytes() const {
  auto cap = [](const auto& v) { return v.capacity() * sizeof(v[0]); };
  return cap(slots_) + cap(group_start_) + cap(needs_) + cap(count_);
}

double PairSums::slot_bytes_per_element() const {
  return count_.empty() ? 0.0
                        : static_cast<double>(slots_.size() * sizeof(slots_[0])) / static_cast<double>(count_.size());
}

}  // namespace ovaldem::solver
