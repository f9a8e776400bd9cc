// Work that is independent per item, spread over the machine's cores.
#pragma once

#include <functional>

namespace cmotion {

/// The number of threads ParallelFor uses for `threads` (0: every core).
int ThreadCount(int threads = 0);

/// Calls f(i) for every i in 0..n-1 on up to ThreadCount(threads) threads
/// (the calling thread among them), each i exactly once, in no fixed order;
/// returns when all are done. The first exception thrown by f is rethrown
/// here once every thread has stopped (the remaining items are skipped).
/// Results are the same whatever the thread count as long as each f(i)
/// writes only its own output.
void ParallelFor(int n, const std::function<void(int)>& f, int threads = 0);

}  // namespace cmotion
