// The temporaries a run writes its outputs under (".NAME.tmp-PID-N..."
// beside the target): removed when the run is interrupted by SIGINT or
// SIGTERM, and, left by a run that died otherwise, by the next run that
// writes beside them.
#pragma once

#include <filesystem>
#include <functional>
#include <string>

namespace cmotion {

/// From now on SIGINT and SIGTERM, whichever thread they reach, remove every
/// registered temporary, print one line ("cmotion COMMAND: interrupted by
/// SIGINT: its unfinished output removed") and end the process with 130 or
/// 143. Call before any thread starts (they inherit the blocked signals).
void RemoveTemporariesOnInterrupt(const std::string& command);

/// `path`, a temporary file or folder, is removed on an interruption until
/// UnregisterTemporary(path).
void RegisterTemporary(const std::filesystem::path& path);
void UnregisterTemporary(const std::filesystem::path& path);

/// Runs `f` (the renames that put an output in place) with interruptions
/// held off until it returns.
void WithoutInterruption(const std::function<void()>& f);

/// Whether an interruption is being handled: an error meanwhile is its
/// consequence (a temporary removed under a writer) and is not reported.
bool Interrupted();

/// Waits for the interruption's exit (when Interrupted()).
[[noreturn]] void AwaitInterruptExit();

/// Removes the temporaries in `folder` whose run (the PID in their name) is
/// no longer alive.
void RemoveStaleTemporaries(const std::filesystem::path& folder);

/// The PID in a temporary's name (".NAME.tmp-PID-N[SUFFIX]"), or -1 when
/// `name` is no temporary's.
long TemporaryPid(const std::string& name);

}  // namespace cmotion
