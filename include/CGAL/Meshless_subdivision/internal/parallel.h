// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#ifndef CGAL_MESHLESS_SUBDIVISION_INTERNAL_PARALLEL_H
#define CGAL_MESHLESS_SUBDIVISION_INTERNAL_PARALLEL_H

#include <CGAL/Meshless_subdivision/Progress.h>
#include <CGAL/tags.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/blocked_range.h>
#include <tbb/collaborative_call_once.h>
#include <tbb/parallel_for.h>
#endif

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <functional>
#include <memory>
#include <mutex>
#include <type_traits>
#include <utility>

namespace CGAL {
namespace Meshless_subdivision {
namespace internal {

/// calls `f(i)` for every i in [begin, end): on TBB's threads for
/// `Parallel_tag` when TBB is linked, else in order.  `f` must write only
/// what belongs to `i`, which makes the result independent of the threads.
template <class ConcurrencyTag, class F>
void parallel_for(std::size_t begin, std::size_t end, const F& f) {
#ifdef CGAL_LINKED_WITH_TBB
  if (std::is_same<ConcurrencyTag, CGAL::Parallel_tag>::value) {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(begin, end, 64),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                        for (std::size_t i = r.begin(); i != r.end(); ++i) f(i);
                      });
    return;
  }
#endif
  for (std::size_t i = begin; i < end; ++i) f(i);
}

/// like `parallel_for`, in blocks of `block` indices, calling `progress(fraction)`
/// on the calling thread between blocks; stops and returns false as soon as
/// `progress` returns false.
template <class ConcurrencyTag, class F, class P>
bool parallel_for_with_progress(std::size_t n, const F& f, const P& progress, std::size_t block = 4096) {
  for (std::size_t b = 0; b < n; b += block) {
    if (!progress(double(b) / double(std::max<std::size_t>(n, 1)))) return false;
    parallel_for<ConcurrencyTag>(b, std::min(n, b + block), f);
  }
  return progress(1.);
}

/// The progress of one stage of a long computation (an oracle's reset):
/// `p(t)` reports that the fraction t of the stage is done, as the fraction
/// a + (b - a) t of the whole, to the function given (none: nothing is
/// reported), and throws `Cancelled` when that function returns false.
/// `sub(s, t)` is the part [s, t] of the stage.  Called on the calling
/// thread only, between the parallel loops' chunks.
class Stage_progress {
 public:
  Stage_progress() = default;
  explicit Stage_progress(const std::function<bool(double)>* f) : f_(f) {}
  bool active() const { return f_ != nullptr && bool(*f_); }
  Stage_progress sub(double s, double t) const {
    Stage_progress r(*this);
    r.a_ = a_ + (b_ - a_) * s;
    r.b_ = a_ + (b_ - a_) * t;
    return r;
  }
  void operator()(double t) const {
    if (active() && !(*f_)(a_ + (b_ - a_) * std::min(1., std::max(0., t)))) throw Cancelled();
  }

 private:
  const std::function<bool(double)>* f_ = nullptr;
  double a_ = 0., b_ = 1.;
};

/// `parallel_for(0, n, f)`, in `chunks` blocks with `progress` reported
/// between them (`parallel_for_with_progress`) when it is active, else in
/// one loop.
template <class ConcurrencyTag, class F>
void parallel_for_reporting(std::size_t n, const F& f, const Stage_progress& progress, std::size_t chunks = 16) {
  if (!progress.active()) {
    parallel_for<ConcurrencyTag>(0, n, f);
    return;
  }
  parallel_for_with_progress<ConcurrencyTag>(
      n, f,
      [&](double t) {
        progress(t);  // (throws Cancelled when cancelled)
        return true;
      },
      std::max<std::size_t>(1, (n + chunks - 1) / chunks));
}

/// A job left for later and done once, by whichever thread asks first
/// (`run_once()`), the others waiting; with TBB the waiting threads take
/// part in the job's parallel loops (`tbb::collaborative_call_once`), and
/// take no other work meanwhile.  A copy waits as the original does, with
/// a flag of its own.
struct Pending {
#ifdef CGAL_LINKED_WITH_TBB
  typedef tbb::collaborative_once_flag Once_flag;
#else
  typedef std::once_flag Once_flag;
#endif
  std::atomic<bool> flag{false};
  std::unique_ptr<Once_flag> once{new Once_flag};
  Pending() = default;
  Pending(const Pending& other) : flag(other.flag.load()) {}
  Pending& operator=(const Pending& other) {
    reset(other.flag.load());
    return *this;
  }
  /// leaves the job for later (`waiting`) or drops it, with a new flag.
  void reset(bool waiting) {
    once.reset(new Once_flag);
    flag.store(waiting, std::memory_order_release);
  }
  bool waiting() const { return flag.load(std::memory_order_acquire); }
  void done() { flag.store(false, std::memory_order_release); }
  /// runs `job` unless it ran already (an exception leaves it to run again).
  template <class F>
  void run_once(F&& job) {
#ifdef CGAL_LINKED_WITH_TBB
    tbb::collaborative_call_once(*once, std::forward<F>(job));
#else
    std::call_once(*once, std::forward<F>(job));
#endif
  }
};

}  // namespace internal
}  // namespace Meshless_subdivision
}  // namespace CGAL

#endif  // CGAL_MESHLESS_SUBDIVISION_INTERNAL_PARALLEL_H
