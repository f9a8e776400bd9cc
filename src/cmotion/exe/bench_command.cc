// cmotion bench: the Google Benchmark suite (bench/*.cc) built into the
// binary, on one core.
#include <cstdio>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <opencv2/core.hpp>

#include "cmotion/core/error.h"
#include "cmotion/core/parallel.h"
#include "cmotion/eval/speed_table.h"
#include "cmotion/exe/cli_util.h"
#include "cmotion/exe/commands.h"

#ifdef CMOTION_HAVE_BENCHMARKS
#include <benchmark/benchmark.h>
#endif

namespace cmotion {
namespace {

// The paper's Table I beside ours, then animate end to end.
int RunTable(int repetitions, int threads, int frames) {
  cv::setNumThreads(1);
  SpeedTableOptions options;
  options.repetitions = repetitions;
  std::printf(
      "Table I on the figure generator: the adult walking (m = %d reference frames), the stocky "
      "figure's photo; one core; ms per frame, medians of %d runs; x = the paper's time / ours\n",
      options.frames, repetitions);
  std::printf("%-9s %5s | %9s %9s %7s | %7s %8s %9s %7s %8s %9s %7s | %7s %9s %7s %7s\n", "size",
              "tall", "CMC", "paper", "x", "OLPP", "Isomap", "paper", "x", "LLE", "paper", "x",
              "OMS", "paper", "x", "OMS 1x1");
  std::printf("%-9s %5s | %27s | %-60s | %s\n", "", "",
              ("OLPP, n = " + std::to_string(options.points)).c_str(),
              ("same trajectories and graph, n = " + std::to_string(options.shared_points)).c_str(),
              "ARAP + texture, 2x2 samples");
  const std::vector<SpeedRow> rows = MeasureTableOne(options);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const SpeedRow& r = rows[i];
    const PaperRow& p = PaperTableOne()[i];
    const std::string size = std::to_string(r.size.width) + "x" + std::to_string(r.size.height);
    std::printf(
        "%-9s %5d | %9.2f %9.0f %6.0fx | %7.2f %8.1f %9.0f %6.0fx %8.1f %9.0f %6.0fx | %7.2f %9.0f "
        "%6.0fx %7.2f\n",
        size.c_str(), r.stature, r.cmc_olpp, 1000 * p.cmc, 1000 * p.cmc / r.cmc_olpp,
        r.cmc_shared[0], r.cmc_shared[1], 1000 * p.isomap, 1000 * p.isomap / r.cmc_shared[1],
        r.cmc_shared[2], 1000 * p.lle, 1000 * p.lle / r.cmc_shared[2], r.oms, 1000 * p.oms,
        1000 * p.oms / r.oms, r.oms_plain);
  }
  const cv::Size size(556, 818);
  std::printf(
      "\nanimate end to end at %dx%d, a %d-frame reference, frames handed to a sink that keeps "
      "nothing (no files); medians of %d runs; seconds\n",
      size.width, size.height, frames, std::max(1, repetitions / 2));
  std::printf("%7s %7s %7s %9s %14s %9s %6s %11s %7s\n", "threads", "total", "f/s", "contours",
              "correspondence", "manifold", "mesh", "background", "frames");
  double one = 0;
  for (int t : {1, threads}) {
    if (t == 1 && threads == 1 && one > 0) break;
    const EndToEndRun run = MeasureAnimateEndToEnd(size, frames, t, std::max(1, repetitions / 2));
    if (t == 1) one = run.seconds;
    const AnimateTimings& tm = run.timings;
    std::printf("%7d %7.2f %7.1f %9.2f %14.2f %9.2f %6.2f %11.2f %7.2f", t, run.seconds,
                run.frames / run.seconds, tm.contours, tm.correspondence, tm.manifold, tm.mesh,
                tm.background, tm.frames);
    if (t != 1) std::printf("   %.2fx one thread", one / run.seconds);
    std::printf("\n");
    if (threads == 1) break;
  }
  return 0;
}

}  // namespace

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
  bool table = false;
  int threads = 0, frames = 100;
  app.add_flag("--table", table,
               "the paper's Table I at its five object sizes (CMC with OLPP, Isomap and LLE; OMS), "
               "ours beside the paper's, then animate end to end at 1 and --threads threads");
  app.add_option("--threads", threads,
                 "--table: the second end-to-end run's threads (0: all cores)")
      ->capture_default_str();
  app.add_option("--frames", frames, "--table: the end-to-end runs' reference frames")
      ->capture_default_str();
  int exit_code = 0;
  if (ParseOrExit(app, argc, argv, &exit_code)) return exit_code;
  if (repetitions < 1 || repetitions > 1000) throw InputError("--repetitions", "must be 1..1000");
  if (threads < 0 || threads > 256) throw InputError("--threads", "must be 0..256");
  if (frames < 3 || frames > 2000) throw InputError("--frames", "must be 3..2000");
  if (table) return RunTable(repetitions, ThreadCount(threads), frames);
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
