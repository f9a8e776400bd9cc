// cmotion bench: the Google Benchmark suite (bench/*.cc) built into the
// binary, on one core.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "cmotion/core/error.h"
#include "cmotion/core/parallel.h"
#include "cmotion/eval/speed_table.h"
#include "cmotion/exe/cli_util.h"
#include "cmotion/exe/commands.h"
#include "cmotion/io/image_io.h"

#ifdef CMOTION_HAVE_BENCHMARKS
#include <benchmark/benchmark.h>
#endif

namespace cmotion {
namespace {

// A round step for about `count` ticks up to `top`: 1, 2 or 5 times a power
// of ten.
double TickStep(double top, int count) {
  const double raw = std::max(top, 1e-9) / count;
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  for (double f : {1.0, 2.0, 5.0})
    if (f * power >= raw) return f * power;
  return 10 * power;
}

std::string Number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, v >= 10 || v == std::floor(v) ? "%.0f" : "%.1f", v);
  return text;
}

// A line chart (from zero on both axes) of each series over `xs`, as a PNG.
void WritePlot(const std::filesystem::path& file, const std::string& title,
               const std::string& x_label, const std::vector<double>& xs,
               const std::vector<std::pair<std::string, std::vector<double>>>& series) {
  const int width = 640, height = 440, left = 64, right = 24, top = 84, bottom = 48;
  cv::Mat canvas(height, width, CV_8UC3, cv::Scalar::all(255));
  double x_top = *std::max_element(xs.begin(), xs.end()), y_top = 0;
  for (const auto& s : series)
    y_top = std::max(y_top, *std::max_element(s.second.begin(), s.second.end()));
  const double x_step = TickStep(x_top, 5), y_step = TickStep(y_top, 5);
  x_top = std::ceil(x_top / x_step) * x_step;
  y_top = std::ceil(y_top / y_step) * y_step;
  const auto at = [&](double x, double y) {
    return cv::Point(
        left + static_cast<int>(std::lround(x / x_top * (width - left - right))),
        height - bottom - static_cast<int>(std::lround(y / y_top * (height - top - bottom))));
  };
  const cv::Scalar grey(200, 200, 200), black(0, 0, 0);
  const auto font = cv::FONT_HERSHEY_SIMPLEX;
  for (double y = 0; y <= y_top + 1e-9; y += y_step) {
    cv::line(canvas, at(0, y), at(x_top, y), grey, 1);
    cv::putText(canvas, Number(y), at(0, y) + cv::Point(-44, 4), font, 0.4, black, 1, cv::LINE_AA);
  }
  for (double x = 0; x <= x_top + 1e-9; x += x_step) {
    cv::line(canvas, at(x, 0), at(x, y_top), grey, 1);
    cv::putText(canvas, Number(x), at(x, 0) + cv::Point(-10, 18), font, 0.4, black, 1, cv::LINE_AA);
  }
  cv::rectangle(canvas, at(0, y_top), at(x_top, 0), black, 1);
  cv::putText(canvas, title, cv::Point(left, 20), font, 0.5, black, 1, cv::LINE_AA);
  cv::putText(canvas, x_label, cv::Point(width / 2 - 80, height - 10), font, 0.45, black, 1,
              cv::LINE_AA);
  const std::vector<cv::Scalar> colours = {{200, 80, 0}, {0, 120, 220}, {60, 160, 60}};
  std::vector<LegendEntry> legend;
  for (std::size_t k = 0; k < series.size(); ++k) {
    const cv::Scalar& c = colours[k % colours.size()];
    legend.push_back({c, series[k].first});
    for (std::size_t i = 0; i < xs.size(); ++i) {
      const cv::Point p = at(xs[i], series[k].second[i]);
      cv::circle(canvas, p, 3, c, cv::FILLED, cv::LINE_AA);
      if (i > 0) cv::line(canvas, at(xs[i - 1], series[k].second[i - 1]), p, c, 2, cv::LINE_AA);
    }
  }
  DrawLegend(&canvas, width - left - right, cv::Point(left, 32), legend);
  WritePng(file, canvas);
}

// The paper's Table I beside ours (medians of `repetitions` runs).
void PrintTableOne(int repetitions) {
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
}

// The animate runs' timings: none (one thread), the stages' own costs;
// mp4 (the most threads), the encoder's share.
struct EndToEndRuns {
  EndToEndRun plain, video;
};

// animate end to end at `size` with each output and thread count.
EndToEndRuns PrintAnimateEndToEnd(cv::Size size, int frames, int runs,
                                  const std::vector<int>& counts) {
  std::printf(
      "\nanimate end to end at %dx%d, a %d-frame reference in memory; the frames handed to a "
      "sink that keeps nothing (none) or written to a temporary folder of PNGs or .mp4; medians "
      "of %d runs; seconds\n",
      size.width, size.height, frames, runs);
  std::printf("%-7s %7s %7s %7s %9s %14s %9s %6s %11s %7s\n", "output", "threads", "total", "f/s",
              "contours", "correspondence", "manifold", "mesh", "background", "frames");
  EndToEndRun plain, video;
  for (const char* output : {"none", "folder", "mp4"}) {
    double one = 0;
    for (int t : counts) {
      const EndToEndRun run = MeasureAnimateEndToEnd(size, frames, t, runs, output);
      if (t == 1) one = run.seconds;
      if (t == 1 && std::string(output) == "none") plain = run;
      if (std::string(output) == "mp4") video = run;
      const AnimateTimings& tm = run.timings;
      std::printf("%-7s %7d %7.2f %7.1f %9.2f %14.2f %9.2f %6.2f %11.2f %7.2f", output, t,
                  run.seconds, run.frames / run.seconds, tm.contours, tm.correspondence,
                  tm.manifold, tm.mesh, tm.background, tm.frames);
      if (t != 1) std::printf("   %.2fx one thread", one / run.seconds);
      std::printf("\n");
    }
  }
  return {plain, video};
}

// The stages' costs: once per run, and per frame.
void PrintStages(const EndToEndRun& plain, const EndToEndRun& video) {
  const auto per_frame = [](const EndToEndRun& r, double seconds) {
    return 1e3 * seconds / std::max(1, r.frames);
  };
  const AnimateTimings& p = plain.timings;
  std::printf(
      "\nthe stages (none, one thread): once per run, ms: contours %.0f, shape contexts %.0f, "
      "chaining (assignment, TPS, re-alignment) %.0f, manifold and resampling %.0f, "
      "triangulation %.1f, ARAP factorization %.1f\n",
      1e3 * p.contours, 1e3 * p.describe, 1e3 * p.chaining, 1e3 * p.manifold, 1e3 * p.triangulation,
      1e3 * p.arap_factor);
  std::printf(
      "per frame, ms of processor time: synthesis %.3f, ARAP solve %.2f, texture %.2f, carving "
      "%.2f, self-check %.2f, composite %.2f; encoding .mp4 (the sink, %d threads) %.2f\n",
      per_frame(plain, p.synthesis), per_frame(plain, p.arap_solve), per_frame(plain, p.texture),
      per_frame(plain, p.carve), per_frame(plain, p.check), per_frame(plain, p.composite),
      video.threads, per_frame(video, video.timings.sink));
}

// repair end to end at `size` with each output and thread count.
void PrintRepairEndToEnd(cv::Size size, int frames, int runs, const std::vector<int>& counts) {
  const int clip_frames = std::max(frames, 30);  // (a gap needs 29)
  std::printf(
      "\nrepair end to end at %dx%d: a %d-frame clip (a folder of frames and masks) with an "
      "8-frame gap every 40 frames, the adult's walk as the reference; medians of %d runs\n",
      size.width, size.height, clip_frames, runs);
  std::printf("%-7s %7s %7s %7s\n", "output", "threads", "total", "f/s");
  for (const char* output : {"none", "folder", "mp4"}) {
    double one = 0;
    for (int t : counts) {
      const EndToEndRun run = MeasureRepairEndToEnd(size, clip_frames, t, runs, output);
      if (t == 1) one = run.seconds;
      std::printf("%-7s %7d %7.2f %7.1f", output, t, run.seconds, run.frames / run.seconds);
      if (t != 1) std::printf("   %.2fx one thread", one / run.seconds);
      std::printf("\n");
    }
  }
}

// How the per-frame costs grow with each input, the others as in the
// 556 x 818 row; plotted into `plots` unless empty.
void PrintScaling(int repetitions, const std::string& plots) {
  struct Axis {
    const char* what;
    const char* label;
    const char* file;
  };
  for (const Axis& axis :
       {Axis{"points", "contour points n", "scaling_points.png"},
        Axis{"frames", "reference frames m", "scaling_frames.png"},
        Axis{"size", "photo and reference size, % of 556 x 818", "scaling_size.png"}}) {
    const std::vector<ScalingRow> grown = MeasureScaling(axis.what, repetitions);
    std::printf("\nper frame, ms, as the %s grows%s\n%8s %9s %9s\n", axis.label,
                std::string(axis.what) == "frames" ? " (the walk on the spot)" : "", axis.what,
                "CMC", "OMS");
    std::vector<double> xs, cmc, oms;
    for (const ScalingRow& r : grown) {
      std::printf("%8d %9.2f %9.2f\n", r.value, r.cmc, r.oms);
      xs.push_back(r.value);
      cmc.push_back(r.cmc);
      oms.push_back(r.oms);
    }
    if (!plots.empty()) {
      // Made once there is something to put in it.
      std::error_code ec;
      std::filesystem::create_directories(plots, ec);
      if (ec) throw InputError("--plots", "cannot make the folder " + plots + ": " + ec.message());
      WritePlot(
          std::filesystem::path(plots) / axis.file,
          "cmotion bench --table --scaling: ms per frame, one core, medians", axis.label, xs,
          {{"CMC (contours, correspondence, OLPP)", cmc}, {"OMS (ARAP + texture, 2x2)", oms}});
    }
  }
  if (!plots.empty()) std::printf("\nplots written to %s\n", plots.c_str());
}

// The paper's Table I beside ours, then animate and repair end to end, and
// with `scaling` how the costs grow.
int RunTable(int repetitions, int threads, int frames, bool scaling, const std::string& plots) {
  cv::setNumThreads(1);
  PrintTableOne(repetitions);
  const cv::Size size(556, 818);
  const int runs = std::max(1, repetitions / 2);
  std::vector<int> counts = {1};
  if (ThreadCount(threads) > 1) counts.push_back(ThreadCount(threads));
  const EndToEndRuns animate = PrintAnimateEndToEnd(size, frames, runs, counts);
  PrintStages(animate.plain, animate.video);
  PrintRepairEndToEnd(size, frames, runs, counts);
  if (scaling) PrintScaling(repetitions, plots);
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
  bool scaling = false;
  std::string plots;
  app.add_flag("--scaling", scaling,
               "--table: then the per-frame costs as the contour points, the reference's length "
               "and the frame size grow");
  app.add_option("--plots", plots, "--table --scaling: write them as PNG plots into this folder");
  int exit_code = 0;
  if (ParseOrExit(app, argc, argv, &exit_code)) return exit_code;
  if (repetitions < 1 || repetitions > 1000) throw InputError("--repetitions", "must be 1..1000");
  if (threads < 0 || threads > 256) throw InputError("--threads", "must be 0..256");
  if (frames < 3 || frames > 2000) throw InputError("--frames", "must be 3..2000");
  if (!plots.empty()) {
    if (!table || !scaling) throw InputError("--plots", "needs --table --scaling");
    if (std::filesystem::exists(plots) && !std::filesystem::is_directory(plots))
      throw InputError("--plots", plots + " is not a folder");
  }
  if (scaling && !table) throw InputError("--scaling", "needs --table");
  if (table) return RunTable(repetitions, ThreadCount(threads), frames, scaling, plots);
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
