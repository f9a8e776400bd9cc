// Work that is independent per item, spread over the machine's cores.
#pragma once

#include <functional>

namespace cmotion {

/// The number of threads ParallelFor uses for `threads` (0: every core).
int ThreadCount(int threads = 0);

/// Calls f(i) for every i in 0..n-1 on up to ThreadCount(threads) threads
/// (the calling thread among them), each i exactly once, in no fixed order;
/// returns when all are done. When f throws, the items not yet begun are
/// skipped and, once every thread has stopped, the exception of the lowest
/// index that threw is rethrown: the one a plain loop would have stopped at,
/// whatever the thread count.
/// Results are the same whatever the thread count as long as each f(i)
/// writes only its own output.
void ParallelFor(int n, const std::function<void(int)>& f, int threads = 0);

}  // namespace cmotion
