// wisp bench [--suite block|scaling|air|search|plume|all|mpi] [--particles N] [--steps K]
//            [--solver wcsph|dfsph] [--threads T] [--repeats R] [--csv FILE] [--markdown FILE]
//            [--plume-scene FILE]... [--steady-scene FILE]...
// The benchmark suite (wisp/bench.h), each case with 1 and T threads.
#include <fmt/format.h>
#include <omp.h>

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <sstream>
#include <filesystem>
#include <memory>
#include <vector>

#include "bench_report.h"
#include "commands.h"
#include "wisp/bench.h"
#include "wisp/io.h"
#include "wisp/scene_load.h"
#include "wisp/threads.h"
#ifdef WISP_HAS_MPI
#include "wisp/spread.h"
#endif

namespace wisp::cli {
namespace {

// The mpi suite's block, unless --particles says otherwise.
constexpr std::size_t kMpiParticles = 1000000;

struct BenchArgs {
  std::string suite = "block";
  std::size_t particles = 100000;
  int steps = 10;
  int threads = 0;
  int repeats = 5;
  std::string solver = "wcsph";  // of the block, scaling and mpi suites
  std::string csv_path, markdown_path;
  std::vector<std::string> plume_scenes{"scenes/default.json"};
  std::vector<std::string> steady_scenes{"scenes/plume_100k.json"};
  std::string command;
  bool particles_given = false;  // the mpi suite's block is 1 000 000 unless --particles says
};

class Suite {
 public:
  explicit Suite(const BenchArgs& a) : a_(a) {
    const int most = a.threads > 0 ? a.threads : omp_get_num_procs();
    threads_.push_back(1);
    if (most > 1) threads_.push_back(most);
  }

  // A case whose simulation stopped has no figures: it is named on stderr,
  // the suite goes on, and the command ends with the first such stop
  // (failure()).
  void add(BenchResult r) {
    if (!r.failed.empty()) {
      const std::string what = fmt::format("{}, {} thread{}", r.name, r.threads, r.threads > 1 ? "s" : "");
      std::fprintf(stderr, "wisp: %s: stopped: %s\n", what.c_str(), r.failed.c_str());
      ++stopped_;
      failure_ = Error{Error::Kind::diverged, "bench",
                       fmt::format("{} case{} stopped, named above; {} shown", stopped_, stopped_ > 1 ? "s" : "",
                                   rows_.empty() ? "no figures" : "the others' figures")};
      return;
    }
    std::fputs(terminal_row(r).c_str(), stdout);
    std::fflush(stdout);
    rows_.push_back(std::move(r));
  }

  void block() {
    for (const float ratio : {1.0f, 1.5f}) {
      for (const NeighbourMode mode : {NeighbourMode::exact, NeighbourMode::cell_average}) {
        for (const int t : threads_) add(run_block_bench(config(a_.particles, a_.steps, ratio, mode, t)));
      }
    }
  }

  void scaling() {
    for (const std::size_t n : {10000u, 50000u, 100000u, 200000u, 1000000u, 2000000u}) {
      // Fewer steps for big blocks, so each size takes about as long.
      const int steps = std::max(2, static_cast<int>(a_.steps * 100000.0 / static_cast<double>(n)));
      for (const int t : threads_) {
        BenchResult r = run_block_bench(config(n, std::min(steps, 50), 1.0f, NeighbourMode::exact, t));
        r.suite = "scaling";
        r.name = fmt::format("block {}k{}", n / 1000, a_.solver == "dfsph" ? " (dfsph)" : "");
        add(std::move(r));
      }
    }
  }

  // The block smoke-only (wcsph) and in air mode, one after the other at
  // each thread count, so that their ratio is measured side by side.
  void air() {
    for (const int t : threads_) {
      BenchConfig c = config(a_.particles, a_.steps, 1.5f, NeighbourMode::exact, t);
      c.solver = PressureSolver::wcsph;
      BenchResult smoke = run_block_bench(c);
      c.air = true;
      BenchResult air = run_block_bench(c);
      smoke.suite = air.suite = "air";
      if (!smoke.failed.empty() || !air.failed.empty()) {
        add(std::move(smoke));
        add(std::move(air));
        continue;
      }
      const double ratio = air.step_ms / static_cast<double>(air.particles) /
                           (smoke.step_ms / static_cast<double>(smoke.particles));
      add(std::move(smoke));
      add(std::move(air));
      std::printf("  air mode per particle-step over smoke-only wcsph, %d thread%s: %.2f\n", t, t > 1 ? "s" : "",
                  ratio);
    }
  }

  // One run spread over 2 processes of 1 thread against 1 process of 2
  // threads, on the block, repeat by repeat in turn so that the ratio is
  // measured side by side. Under mpirun this is the spread half alone: the
  // first process prints its figures on one line for the process that
  // started it.
  Status mpi() {
    const std::size_t n = a_.particles_given ? a_.particles : kMpiParticles;
    if (process_count() > 1) {
#ifdef WISP_HAS_MPI
      const BenchResult r = run_spread_block_bench(mpi_config(n, std::max(1, a_.threads)));
      if (process_rank() == 0 && r.particles > 0) std::printf("%s\n", spread_line(r).c_str());
#endif
      return std::nullopt;
    }
#ifndef WISP_HAS_MPI
    return Error{Error::Kind::invalid_input, "--suite mpi", "this wisp was built without MPI (libopenmpi-dev)"};
#else
    const std::string self = std::filesystem::read_symlink("/proc/self/exe").string();
    std::string spawn = "mpirun --oversubscribe -np 2";
    if (::geteuid() == 0) spawn += " --allow-run-as-root";
    spawn += fmt::format(" {} bench --suite mpi --particles {} --steps {} --repeats 1 --threads 1 --solver {} 2>&1", self,
                         n, a_.steps, a_.solver);
    std::vector<BenchResult> threads, spread;
    for (int k = 0; k < std::max(1, a_.repeats); ++k) {
      BenchConfig c = mpi_config(n, 2);
      c.repeats = 1;
      threads.push_back(run_block_bench(c));
      if (!threads.back().failed.empty()) return Error{Error::Kind::diverged, "--suite mpi", threads.back().failed};
      std::string out;
      if (FILE* p = ::popen(spawn.c_str(), "r")) {
        char buf[4096];
        while (std::fgets(buf, sizeof buf, p)) out += buf;
        if (::pclose(p) != 0) out += "(exit code not 0)";
      }
      BenchResult r;
      if (!parse_spread_line(out, r)) {
        return Error{Error::Kind::io, "mpirun", "the spread run gave no figures: " + out.substr(0, 400)};
      }
      spread.push_back(r);
    }
    BenchResult one = median_of(threads), two = median_of(spread);
    one.suite = two.suite = "mpi";
    const char* solver = a_.solver == "dfsph" ? " (air)" : "";
    one.name = fmt::format("block {}k{}, 1 process x 2 threads", one.particles / 1000, solver);
    two.name = fmt::format("block {}k{}, 2 processes x 1 thread", two.particles / 1000, solver);
    one.repeats = two.repeats = std::max(1, a_.repeats);
    const double ratio = one.step_ms / two.step_ms;
    add(std::move(one));
    add(std::move(two));
    std::printf("  throughput of 2 processes x 1 thread over 1 process x 2 threads: %.3f\n", ratio);
    return std::nullopt;
#endif
  }

  void search() {
    for (const std::size_t n : {100000u, 1000000u}) {
      for (const bool clustered : {false, true}) {
        for (const int t : threads_) {
          BenchResult r = run_search_bench(n, clustered, t, a_.repeats);
          r.name = fmt::format("{} {}k", r.name, n / 1000);
          add(std::move(r));
        }
      }
    }
  }

  // Whole runs of the plume scenes; the steady scenes from the time their
  // emission and retirement balance (the longest emitter lifetime). Each
  // with both pressure solvers, whatever the scene names.
  Status plume() {
    for (const std::string& path : a_.plume_scenes) {
      Expected<SceneDef> scene = load_scene_file(path);
      if (!scene) return scene.error();
      for (const PressureSolver solver : {PressureSolver::wcsph, PressureSolver::dfsph}) {
        auto s = compile_scene(with_solver(*scene, solver), path);
        if (!s) return s.error();
        for (const int t : threads_) add(named(run_plume_bench(*s, t, a_.repeats), solver, ""));
      }
    }
    for (const std::string& path : a_.steady_scenes) {
      Expected<SceneDef> scene = load_scene_file(path);
      if (!scene) return scene.error();
      double steady = 0;
      for (const EmitterDef& e : scene->emitters) steady = std::max<double>(steady, e.lifetime);
      for (const PressureSolver solver : {PressureSolver::wcsph, PressureSolver::dfsph}) {
        auto s = compile_scene(with_solver(*scene, solver), path);
        if (!s) return s.error();
        for (BenchResult& r : run_steady_plume_bench(*s, threads_, a_.repeats, steady, std::max(10, a_.steps * 3))) {
          add(named(std::move(r), solver, ", steady"));
        }
      }
    }
    return std::nullopt;
  }

  const std::vector<BenchResult>& rows() const { return rows_; }
  const Status& failure() const { return failure_; }

 private:
  // The repeat with the median step.
  static BenchResult median_of(std::vector<BenchResult> v) {
    std::sort(v.begin(), v.end(), [](const BenchResult& a, const BenchResult& b) { return a.step_ms < b.step_ms; });
    return v[v.size() / 2];
  }
  static std::string spread_line(const BenchResult& r) {
    std::string s = fmt::format("wisp-bench-spread {} {} {} {:.6f}", r.ranks, r.threads, r.particles, r.step_ms);
    for (double m : r.stage_ms) s += fmt::format(" {:.6f}", m);
    s += fmt::format(" {:.1f} {:.2f} {:.1f} {:.3f} {} {:.2f}", r.sent_bytes_per_step, r.sent_messages_per_step,
                     r.ghosts_per_rank, r.mean_neighbours, r.max_neighbours, r.world_bytes_per_particle);
    return s;
  }
  static bool parse_spread_line(const std::string& out, BenchResult& r) {
    const auto at = out.find("wisp-bench-spread ");
    if (at == std::string::npos) return false;
    std::istringstream in(out.substr(at + 18));
    in >> r.ranks >> r.threads >> r.particles >> r.step_ms;
    for (double& m : r.stage_ms) in >> m;
    in >> r.sent_bytes_per_step >> r.sent_messages_per_step >> r.ghosts_per_rank >> r.mean_neighbours >>
        r.max_neighbours >> r.world_bytes_per_particle;
    if (!in) return false;
    r.suite = "mpi";
    r.mode = "exact";
    r.smoothing_ratio = 1.5f;
    r.steps_per_second = 1e3 / r.step_ms;
    r.particle_steps_per_second = static_cast<double>(r.particles) * r.steps_per_second;
    return true;
  }

  static SceneDef with_solver(SceneDef s, PressureSolver solver) {
    s.solver.pressure_solver = solver;
    return s;
  }
  static BenchResult named(BenchResult r, PressureSolver solver, const char* suffix) {
    r.name = fmt::format("{} ({}{})", r.name, solver == PressureSolver::dfsph ? "dfsph" : "wcsph", suffix);
    return r;
  }

  // The mpi suite's block; with dfsph, the same box filled with air at rest
  // in air mode (its solver): the smoke-only block is no fluid at rest for
  // dfsph (its lattice is denser than the smoke's rest density) and flies
  // apart within ten steps.
  BenchConfig mpi_config(std::size_t n, int threads) const {
    BenchConfig c = config(n, a_.steps, 1.5f, NeighbourMode::exact, threads);
    c.air = a_.solver == "dfsph";
    return c;
  }

  BenchConfig config(std::size_t n, int steps, float ratio, NeighbourMode mode, int threads) const {
    BenchConfig c;
    c.particles = n;
    c.steps = steps;
    c.smoothing_ratio = ratio;
    c.mode = mode;
    c.threads = threads;
    c.repeats = a_.repeats;
    c.solver = a_.solver == "dfsph" ? PressureSolver::dfsph : PressureSolver::wcsph;
    return c;
  }

  const BenchArgs& a_;
  std::vector<int> threads_;
  std::vector<BenchResult> rows_;
  Status failure_;
  int stopped_ = 0;
};

int bench(const BenchArgs& a) {
  // Check the outputs' folders and the scenes first, not after minutes of timing.
  for (const std::string& p : {a.csv_path, a.markdown_path}) {
    if (p.empty()) continue;
    const auto dir = std::filesystem::path(p).parent_path();
    if (!dir.empty() && !std::filesystem::is_directory(dir)) {
      return report(Error{Error::Kind::io, p, "its folder does not exist"});
    }
  }
  const bool all = a.suite == "all";
  if (a.suite == "mpi" && process_count() > 1) {
    // The spread half of the mpi suite, started by the other half.
    if (Status e = start_threads(a.threads)) return report(*e);
    Suite suite(a);
    if (Status e = suite.mpi()) return report(*e);
    return exit_ok;
  }
  if (all || a.suite == "plume") {
    for (const auto* list : {&a.plume_scenes, &a.steady_scenes}) {
      for (const std::string& path : *list) {
        if (auto s = load_compiled_scene(path); !s) return report(s.error());
      }
    }
  }
  const BenchMeta meta = bench_meta(a.command);
  std::printf("wisp benchmark: %s\n%s; %s; medians of %d repeats\n", a.suite.c_str(), meta.machine.c_str(),
              meta.build.c_str(), a.repeats);
  std::fputs(terminal_header().c_str(), stdout);
  if (Status e = start_threads(a.threads)) return report(*e);
  Suite suite(a);
  if (all || a.suite == "block") suite.block();
  if (all || a.suite == "scaling") suite.scaling();
  if (all || a.suite == "air") suite.air();
  if (all || a.suite == "search") suite.search();
  if (a.suite == "mpi") {
    if (Status e = suite.mpi()) return report(*e);
  }
  if (all || a.suite == "plume") {
    if (Status e = suite.plume()) return report(*e);
  }
  std::printf("other = emit + integrate + collide + retire; nbrs include the particle itself; B/p = arrays the\n"
              "world holds per particle; RSS/p = process peak memory per particle; search: grid = grid build and\n"
              "sort, density column = the queries\n");
  if (!a.csv_path.empty()) {
    if (Status e = write_file_atomic(a.csv_path, csv(suite.rows(), meta))) return report(*e);
  }
  if (!a.markdown_path.empty()) {
    if (Status e = write_file_atomic(a.markdown_path, markdown(suite.rows(), meta))) return report(*e);
  }
  if (suite.failure()) return report(*suite.failure());
  return exit_ok;
}

}  // namespace

void add_bench(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<BenchArgs>();
  CLI::App* cmd = app.add_subcommand("bench", "Time the solver: block, scaling, air, search and plume benchmarks");
  cmd->add_option("--suite", args->suite, "block (default), scaling, air, search, plume, all, or mpi (not in all)")
      ->check(CLI::IsMember({"block", "scaling", "air", "search", "plume", "all", "mpi"}));
  cmd->add_option("--particles", args->particles,
                  "Particles in the block suite's block (default 100000; the mpi suite's: 1000000)")
      ->check(CLI::Range(std::size_t{8}, std::size_t{50000000}));
  cmd->add_option("--steps", args->steps, "Timed steps per repeat at 100 000 particles (default 10)")
      ->check(CLI::Range(1, 1000000));
  cmd->add_option("--threads", args->threads, "Most threads to time (default: every core); 1 is always timed")
      ->check(CLI::Range(1, 4096));
  cmd->add_option("--repeats", args->repeats, "Repeats; figures are medians (default 5)")->check(CLI::Range(1, 1000));
  cmd->add_option("--solver", args->solver, "Pressure solver of the block, scaling and mpi suites: wcsph (default) or dfsph")
      ->check(CLI::IsMember({"wcsph", "dfsph"}));
  cmd->add_option("--csv", args->csv_path, "Write the results as CSV to FILE");
  cmd->add_option("--markdown", args->markdown_path, "Write the results as Markdown tables to FILE");
  cmd->add_option("--plume-scene", args->plume_scenes, "Scene the plume suite runs whole (default scenes/default.json)");
  cmd->add_option("--steady-scene", args->steady_scenes,
                  "Scene the plume suite times once emission and retirement balance (default scenes/plume_100k.json)");
  cmd->callback([args, cmd, &exit_code] {
    args->particles_given = cmd->count("--particles") > 0;
    const BenchArgs& a = *args;
    // The particles the suite times: the mpi suite's own default when none are given.
    const std::size_t particles = a.suite == "mpi" && !a.particles_given ? kMpiParticles : a.particles;
    args->command = fmt::format("wisp bench --suite {} --particles {} --steps {} --repeats {}", a.suite, particles,
                                a.steps, a.repeats);
    if (a.threads > 0) args->command += fmt::format(" --threads {}", a.threads);
    if (a.solver != "wcsph") args->command += " --solver " + a.solver;
    exit_code = bench(*args);
  });
}

}  // namespace wisp::cli
