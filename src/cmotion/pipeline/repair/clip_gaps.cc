#include "cmotion/pipeline/repair/clip_gaps.h"

#include <algorithm>
#include <optional>

#include "cmotion/core/parallel.h"
#include "cmotion/pipeline/repair/own_motion.h"
#include "cmotion/pipeline/repair/repair_gap.h"

namespace cmotion::repair {
namespace {

// The first pass, with the reference or from the context alone. As many
// gaps as threads or more: the gaps repaired side by side, each on one
// thread (a gap's synthesis is serial); fewer: one after another, each
// search on every thread. The same results either way.
std::vector<std::optional<GapResult>> FirstPass(const std::vector<GapContext>& contexts,
                                                const RepairReference* reference,
                                                const RepairOptions& options) {
  std::vector<std::optional<GapResult>> results(contexts.size());
  const int workers = ThreadCount(options.threads);
  const bool side_by_side = workers > 1 && static_cast<int>(contexts.size()) >= workers;
  RepairOptions one_thread = options;
  one_thread.threads = 1;
  ParallelFor(
      static_cast<int>(contexts.size()),
      [&](int g) {
        const RepairOptions& o = side_by_side ? one_thread : options;
        results[g] = reference == nullptr ? RepairGap(contexts[g], o)
                                          : RepairGap(contexts[g], *reference, o);
      },
      side_by_side ? workers : 1);
  return results;
}

}  // namespace

bool ReferenceFree(const RepairReference* reference, const RepairOptions& options) {
  return reference == nullptr && !NeedsReference(options.method);
}

std::vector<GapResult> RepairClipGaps(const std::vector<GapContext>& contexts,
                                      const RepairReference* reference,
                                      const RepairOptions& options, GapFrames* frames) {
  const bool self = reference == nullptr;
  const bool reference_free = ReferenceFree(reference, options);
  std::vector<std::optional<GapResult>> results(contexts.size());
  if (!self || reference_free) results = FirstPass(contexts, reference, options);
  std::vector<bool> wants_own(contexts.size(), false);
  for (std::size_t g = 0; g < contexts.size(); ++g) {
    wants_own[g] = !reference_free && WantsOwnMotion(self ? nullptr : &*results[g], options);
  }
  // With a reference, the runs of the gaps that want them in a second pass
  // (without one they came with the contexts), held only when needed.
  if (!self && std::find(wants_own.begin(), wants_own.end(), true) != wants_own.end()) {
    frames->Gather(wants_own, false, true);
  }
  std::vector<GapResult> out;
  for (std::size_t g = 0; g < contexts.size(); ++g) {
    if (wants_own[g]) {
      const OwnMotion own = frames->TakeOwnMotion(g);
      results[g] = RepairGapWithOwnMotion(contexts[g], own, self ? nullptr : &*results[g], options);
    }
    out.push_back(std::move(*results[g]));
    results[g].reset();
  }
  return out;
}

}  // namespace cmotion::repair
