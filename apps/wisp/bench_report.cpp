#include "bench_report.h"

#include <fmt/format.h>
#include <omp.h>

#include <chrono>
#include <ctime>
#include <fstream>

namespace wisp::cli {
namespace {

double ms(const BenchResult& r, Stage s) { return r.stage_ms[static_cast<int>(s)]; }
double other_ms(const BenchResult& r) {
  return ms(r, Stage::emit) + ms(r, Stage::integrate) + ms(r, Stage::collide) + ms(r, Stage::retire);
}
// ns per particle-step: the figure that must stay flat as the count grows.
double ns_per_particle_step(const BenchResult& r) {
  return r.particle_steps_per_second > 0 ? 1e9 / r.particle_steps_per_second : 0;
}

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) return line.substr(colon + 2);
    }
  }
  return "unknown CPU";
}

}  // namespace

BenchMeta bench_meta(const std::string& command) {
  BenchMeta m;
  m.machine = fmt::format("{}, {} cores", cpu_model(), omp_get_num_procs());
  m.build = fmt::format("{} build, {} neighbour query", build_kind(), query_path());
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  char buf[32];
  std::tm tm{};
  gmtime_r(&now, &tm);
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  m.date = buf;
  m.command = command;
  return m;
}

std::string terminal_header() {
  return fmt::format("{:<8} {:<44} {:<12} {:>5} {:>3} {:>9} {:>6} {:>5} {:>8} {:>7} {:>8} {:>8} {:>8} {:>7} {:>8} {:>7} {:>8} {:>6} {:>6}\n",
                     "suite", "case", "mode", "ratio", "thr", "particles", "nbrs", "max", "step ms", "grid",
                     "density", "pressure", "forces", "other", "Mp-st/s", "ns/p-st", "wall/sim", "B/p", "RSS/p");
}

std::string terminal_row(const BenchResult& r) {
  return fmt::format("{:<8} {:<44} {:<12} {:>5.2f} {:>3} {:>9} {:>6.1f} {:>5} {:>8.2f} {:>7.2f} {:>8.2f} {:>8.2f} {:>8.2f} {:>7.2f} {:>8.2f} {:>7.1f} {:>8.2f} {:>6.0f} {:>6.0f}\n",
                     r.suite, r.name, r.mode, r.smoothing_ratio, r.threads, r.particles, r.mean_neighbours,
                     r.max_neighbours, r.step_ms, r.suite == "search" ? r.search_grid_ms : ms(r, Stage::grid),
                     r.suite == "search" ? r.search_query_ms : ms(r, Stage::density), ms(r, Stage::pressure),
                     ms(r, Stage::forces),
                     other_ms(r), r.particle_steps_per_second / 1e6, ns_per_particle_step(r), r.wall_per_sim_second,
                     r.world_bytes_per_particle, r.rss_bytes_per_particle);
}

std::string csv(const std::vector<BenchResult>& rows, const BenchMeta& meta) {
  std::string out = fmt::format("# machine: {}\n# build: {}\n# date: {}\n# command: {}\n", meta.machine, meta.build,
                                meta.date, meta.command);
  out += "suite,case,mode,smoothing_ratio,threads,repeats,particles,neighbours_mean,neighbours_max,step_ms,"
         "emit_ms,grid_ms,density_ms,pressure_ms,forces_ms,integrate_ms,collide_ms,retire_ms,search_grid_ms,search_query_ms,"
         "particle_steps_per_s,ns_per_particle_step,steps_per_s,wall_s_per_sim_s,world_bytes_per_particle,"
         "rss_bytes_per_particle\n";
  for (const BenchResult& r : rows) {
    out += fmt::format("{},{},{},{:.2f},{},{},{},{:.2f},{},{:.3f},{:.3f},{:.3f},{:.3f},{:.3f},{:.3f},{:.3f},{:.3f},"
                       "{:.3f},{:.3f},{:.3f},{:.0f},{:.2f},{:.2f},{:.3f},{:.1f},{:.1f}\n",
                       r.suite, r.name, r.mode, r.smoothing_ratio, r.threads, r.repeats, r.particles,
                       r.mean_neighbours, r.max_neighbours, r.step_ms, ms(r, Stage::emit), ms(r, Stage::grid),
                       ms(r, Stage::density), ms(r, Stage::pressure), ms(r, Stage::forces), ms(r, Stage::integrate), ms(r, Stage::collide),
                       ms(r, Stage::retire), r.search_grid_ms, r.search_query_ms, r.particle_steps_per_second,
                       ns_per_particle_step(r), r.steps_per_second, r.wall_per_sim_second,
                       r.world_bytes_per_particle, r.rss_bytes_per_particle);
  }
  return out;
}

std::string markdown(const std::vector<BenchResult>& rows, const BenchMeta& meta) {
  std::string out = fmt::format("Machine: {}. {}. Measured {}.\nCommand: `{}`. Medians of {} repeats.\n", meta.machine,
                                meta.build, meta.date, meta.command, rows.empty() ? 0 : rows.front().repeats);
  auto section = [&](const char* suite, const char* title) {
    bool any = false;
    for (const BenchResult& r : rows) any = any || r.suite == suite;
    if (!any) return;
    out += fmt::format("\n#### {}\n\n", title);
    if (std::string(suite) == "mpi") {
      out += "| case | processes x threads | particles | ms per step | M particle-steps/s | sent per step and process "
             "(most of any): kB / messages | ghosts per process |\n|---|---|---|---|---|---|---|\n";
      for (const BenchResult& r : rows) {
        if (r.suite != suite) continue;
        out += fmt::format("| {} | {} x {} | {} | {:.2f} | {:.2f} | {:.1f} / {:.1f} | {:.0f} |\n", r.name, r.ranks,
                           r.threads, r.particles, r.step_ms, r.particle_steps_per_second / 1e6,
                           r.sent_bytes_per_step / 1e3, r.sent_messages_per_step, r.ghosts_per_rank);
      }
      return;
    }
    if (std::string(suite) == "search") {
      out += "| case | threads | particles | neighbours mean / max | search ms | grid + sort ms | query ms | "
             "M queries/s |\n|---|---|---|---|---|---|---|---|\n";
      for (const BenchResult& r : rows) {
        if (r.suite != suite) continue;
        out += fmt::format("| {} | {} | {} | {:.1f} / {} | {:.2f} | {:.2f} | {:.2f} | {:.1f} |\n", r.name, r.threads,
                           r.particles, r.mean_neighbours, r.max_neighbours, r.search_ms, r.search_grid_ms,
                           r.search_query_ms, r.particle_steps_per_second / 1e6);
      }
      return;
    }
    out += "| case | mode | ratio | threads | particles | neighbours mean / max | ms per step | grid + sort | "
           "density | pressure solves | forces | other | M particle-steps/s | ns per particle-step | steps/s | "
           "wall s per sim s | bytes per particle (world / peak RSS) |\n"
           "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const BenchResult& r : rows) {
      if (r.suite != suite) continue;
      out += fmt::format("| {} | {} | {:.1f} | {} | {} | {:.1f} / {} | {:.2f} | {:.2f} | {:.2f} | {:.2f} | {:.2f} | "
                         "{:.2f} | {:.2f} | {:.1f} | {:.1f} | {} | {:.0f} / {:.0f} |\n",
                         r.name, r.mode, r.smoothing_ratio, r.threads, r.particles, r.mean_neighbours,
                         r.max_neighbours, r.step_ms, ms(r, Stage::grid), ms(r, Stage::density),
                         ms(r, Stage::pressure), ms(r, Stage::forces), other_ms(r), r.particle_steps_per_second / 1e6,
                         ns_per_particle_step(r), r.steps_per_second,
                         r.wall_per_sim_second > 0 ? fmt::format("{:.2f}", r.wall_per_sim_second) : "",
                         r.world_bytes_per_particle, r.rss_bytes_per_particle);
    }
  };
  section("block", "Block");
  section("scaling", "Scaling (block, ratio 1.0, exact)");
  section("air", "Air mode (the block beside the same box of air, ratio 1.5, exact)");
  section("search", "Neighbour search alone (support 2 x spacing)");
  section("plume", "Plumes (adaptive time step)");
  section("mpi", "Spread over processes (the block, ratio 1.5, exact; each repeat of one beside one of the other)");
  return out;
}

}  // namespace wisp::cli
