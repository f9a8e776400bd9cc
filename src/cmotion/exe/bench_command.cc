// cmotion bench: the Google Benchmark suite (bench/*.cc) built into the
// binary, on one core.
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <opencv2/core.hpp>

#include "cmotion/core/error.h"
#include "cmotion/exe/cli_util.h"
#include "cmotion/exe/commands.h"

#ifdef CMOTION_HAVE_BENCHMARKS
#include <benchmark/benchmark.h>
#endif

namespace cmotion {

int RunBench(int argc, char** argv) {
  CLI::App app(
      "Run the speed benchmarks on one core (Google Benchmark). Report medians: "
      "the default runs 5 repetitions and prints mean, median and spread.",
      "cmotion bench");
  bool json = false;
  std::string filter = ".", out;
  int repetitions = 5;
  app.add_flag("--json", json, "Google Benchmark's JSON on stdout");
  app.add_option("--filter", filter, "regular expression selecting benchmarks")
      ->capture_default_str();
  app.add_option("--repetitions", repetitions, "repetitions of each benchmark")
      ->capture_default_str();
  int exit_code = 0;
  if (ParseOrExit(app, argc, argv, &exit_code)) return exit_code;
  if (repetitions < 1 || repetitions > 1000) throw InputError("--repetitions", "must be 1..1000");
#ifdef CMOTION_HAVE_BENCHMARKS
  cv::setNumThreads(1);
  std::vector<std::string> args = {"cmotion bench", "--benchmark_filter=" + filter,
                                   "--benchmark_repetitions=" + std::to_string(repetitions),
                                   "--benchmark_report_aggregates_only=true"};
  if (json) args.push_back("--benchmark_format=json");
  std::vector<char*> cargs;
  for (std::string& a : args) cargs.push_back(a.data());
  int bench_argc = static_cast<int>(cargs.size());
  benchmark::Initialize(&bench_argc, cargs.data());
  if (benchmark::RunSpecifiedBenchmarks() == 0) {
    // Google Benchmark has already said so in one line, naming the regex.
    benchmark::Shutdown();
    return kExitBadInput;
  }
  benchmark::Shutdown();
  return 0;
#else
  (void)json;
  throw InputError("bench",
                   "this build has no benchmarks (configure with CMOTION_BUILD_BENCHMARKS=ON)");
#endif
}

}  // namespace cmotion
