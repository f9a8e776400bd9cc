#include "cmotion/io/temporaries.h"

#include <pthread.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <set>
#include <thread>
#include <vector>

namespace cmotion {
namespace fs = std::filesystem;
namespace {

// Never destroyed: the signal thread may use it while the process exits.
struct Registry {
  std::recursive_mutex mutex;  // (WithoutInterruption's callers unregister within)
  std::set<fs::path> paths;
};
Registry& TheRegistry() {
  static Registry* registry = new Registry;
  return *registry;
}

std::atomic<bool> interrupted{false};

void RemoveAndExit(int signal, const std::string& command) {
  interrupted = true;
  Registry& r = TheRegistry();
  r.mutex.lock();  // held to the exit: no new temporary, no rename
  // (A writer still running may put a file back into a folder being removed:
  // a few passes.)
  for (int pass = 0; pass < 5; ++pass) {
    bool left = false;
    for (const fs::path& p : r.paths) {
      std::error_code ec;
      fs::remove_all(p, ec);
      left = left || fs::exists(fs::symlink_status(p, ec));
    }
    if (!left) break;
    usleep(20000);
  }
  std::fprintf(stderr, "cmotion %s: interrupted by %s: its unfinished output removed\n",
               command.c_str(), signal == SIGINT ? "SIGINT" : "SIGTERM");
  std::fflush(stderr);
  _exit(128 + signal);
}

}  // namespace

void RemoveTemporariesOnInterrupt(const std::string& command) {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  std::thread([set, command] {
    int signal = 0;
    while (sigwait(&set, &signal) != 0) {
    }
    RemoveAndExit(signal, command);
  }).detach();
}

void RegisterTemporary(const fs::path& path) {
  Registry& r = TheRegistry();
  std::lock_guard<std::recursive_mutex> lock(r.mutex);
  r.paths.insert(path);
}

void UnregisterTemporary(const fs::path& path) {
  Registry& r = TheRegistry();
  std::lock_guard<std::recursive_mutex> lock(r.mutex);
  r.paths.erase(path);
}

void WithoutInterruption(const std::function<void()>& f) {
  Registry& r = TheRegistry();
  std::lock_guard<std::recursive_mutex> lock(r.mutex);
  f();
}

bool Interrupted() { return interrupted; }

void AwaitInterruptExit() {
  for (;;) pause();
}

long TemporaryPid(const std::string& name) {
  const std::size_t at = name.rfind(".tmp-");
  if (name.empty() || name[0] != '.' || at == std::string::npos || at == 0) return -1;
  std::size_t i = at + 5, digits = 0;
  long pid = 0;
  for (; i < name.size() && name[i] >= '0' && name[i] <= '9' && digits < 10; ++i, ++digits)
    pid = pid * 10 + (name[i] - '0');
  if (digits == 0 || i >= name.size() || name[i] != '-') return -1;
  std::size_t n = i + 1;
  while (n < name.size() && name[n] >= '0' && name[n] <= '9') ++n;
  return n == i + 1 || pid <= 0 ? -1 : pid;
}

void RemoveStaleTemporaries(const fs::path& folder) {
  std::vector<fs::path> stale;
  std::error_code ec;
  for (auto it = fs::directory_iterator(folder, ec); !ec && it != fs::directory_iterator();
       it.increment(ec)) {
    const long pid = TemporaryPid(it->path().filename().string());
    if (pid <= 0 || pid == static_cast<long>(getpid())) continue;
    // Alive, or another user's: kept.
    if (kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH) continue;
    stale.push_back(it->path());
  }
  for (const fs::path& p : stale) fs::remove_all(p, ec);
}

}  // namespace cmotion
