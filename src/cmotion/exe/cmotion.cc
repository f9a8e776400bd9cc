// cmotion: animate a person in a still photo with someone else's motion, and
// repair missing frames of a person in a video. One binary, a table of
// subcommands; each is a thin RunX() over the library.
#include <malloc.h>

#include <cstdio>
#include <cstring>
#include <exception>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/core/utils/logger.hpp>

#include "cmotion/core/check.h"
#include "cmotion/core/error.h"
#include "cmotion/exe/commands.h"
#include "cmotion/io/temporaries.h"
#include "cmotion/version.h"

namespace {

struct Command {
  const char* name;
  int (*run)(int, char**);
  const char* summary;
};

const std::vector<Command>& Commands() {
  static const std::vector<Command> kCommands = {
      {"animate", cmotion::RunAnimate, "animate the person in a photo with a reference motion"},
      {"repair", cmotion::RunRepair,
       "repair the missing or damaged frames of a person in a clip with a reference motion"},
      {"silhouettes", cmotion::RunSilhouettes,
       "extract one person's silhouettes from a static-camera video"},
      {"synth", cmotion::RunSynth, "render the ground-truth figure performing a motion"},
      {"eval", cmotion::RunEval, "score predicted masks and frames against the truth"},
      {"correspond", cmotion::RunCorrespond, "match two silhouettes' contours (paper Fig. 4)"},
      {"manifold", cmotion::RunManifold,
       "build and plot a reference motion's contour manifold (Fig. 5)"},
      {"bench", cmotion::RunBench, "run the speed benchmarks (Google Benchmark)"},
      {"measure", cmotion::RunMeasure, "measure accuracy on the figure generator's truth"},
  };
  return kCommands;
}

void PrintUsage(std::FILE* out) {
  std::fprintf(out,
               "cmotion %s: example-based human motion extrapolation and repair\n\n"
               "usage: cmotion <command> [options]   (cmotion <command> --help)\n\n"
               "commands:\n",
               CMOTION_VERSION);
  for (const Command& c : Commands()) std::fprintf(out, "  %-12s %s\n", c.name, c.summary);
}

// The one line of the error being thrown, and the exit status it gives. An
// error that an interruption caused (its temporary removed under a writer)
// is not reported: the interruption's own line and status end the process.
int ReportError(const char* name) {
  if (cmotion::Interrupted()) cmotion::AwaitInterruptExit();
  try {
    throw;
  } catch (const cmotion::InputError& e) {
    std::fprintf(stderr, "cmotion %s: error: %s\n", name, e.what());
    return cmotion::kExitBadInput;
  } catch (const cv::Exception& e) {
    std::fprintf(stderr, "cmotion %s: error: OpenCV: %s\n", name, e.err.c_str());
    return cmotion::kExitBadInput;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "cmotion %s: error: out of memory\n", name);
    return 1;
  } catch (const cmotion::CheckError& e) {
    std::fprintf(stderr, "cmotion %s: internal error: %s\n", name, e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cmotion %s: error: %s\n", name, e.what());
    return 1;
  }
}

}  // namespace

int main(int argc, char** argv) {
  // Keep large temporaries (cost matrices, DP tables, images: 0.1–50 MB,
  // allocated and freed per frame) in the heap instead of fresh mappings:
  // on a virtual machine every first touch of a new page is a costly fault,
  // and glibc's defaults mapped and unmapped them each time (a frame pair's
  // correspondence took 4.8 ms instead of 2.7; docs/paper-map.md).
  mallopt(M_MMAP_THRESHOLD, 64 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
  // Errors reach the user as cmotion's own one-line messages.
  cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);
  if (argc < 2) {
    std::fprintf(stderr, "cmotion: error: no command given (see cmotion --help)\n");
    return cmotion::kExitBadInput;
  }
  const std::string name = argv[1];
  if (name == "--help" || name == "-h" || name == "help") {
    PrintUsage(stdout);
    return 0;
  }
  if (name == "--version" || name == "version") {
    std::printf("cmotion %s\n", CMOTION_VERSION);
    return 0;
  }
  for (const Command& c : Commands()) {
    if (name != c.name) continue;
    // SIGINT and SIGTERM remove the run's temporaries (before any thread).
    cmotion::RemoveTemporariesOnInterrupt(c.name);
    try {
      return c.run(argc - 1, argv + 1);
    } catch (...) {
      return ReportError(c.name);
    }
  }
  std::fprintf(stderr, "cmotion: error: unknown command '%s' (see cmotion --help)\n", name.c_str());
  return cmotion::kExitBadInput;
}
