// wisp bench: its suites measure what they say, and its CSV and Markdown
// outputs are whole and describe the run. Timings are never asserted.
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "support.h"
#include "wisp/bench.h"

namespace wisp {
namespace {

std::vector<std::string> data_lines(const std::string& csv) {
  std::vector<std::string> rows;
  std::istringstream in(csv);
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line[0] != '#') rows.push_back(line);
  }
  return rows;
}

TEST(Bench, BlockSuiteWritesACsvRowPerCaseAndThreadCount) {
  const auto dir = test::temp_dir("bench-csv");
  const auto csv = dir / "r.csv", md = dir / "r.md";
  const auto r = test::run_cli("bench --particles 2000 --steps 1 --repeats 1 --threads 2 --csv " + csv.string() +
                               " --markdown " + md.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string text = test::read_text(csv);
  EXPECT_NE(text.find("# machine: "), std::string::npos);
  EXPECT_NE(text.find("# build: "), std::string::npos);
  const auto rows = data_lines(text);
  ASSERT_EQ(rows.size(), 1u + 2 * 2 * 2) << text;  // header; 2 ratios x 2 modes x (1 and 2 threads)
  EXPECT_EQ(rows[0].rfind("suite,case,mode,smoothing_ratio,threads", 0), 0u);
  for (std::size_t k = 1; k < rows.size(); ++k) EXPECT_EQ(rows[k].rfind("block,block,", 0), 0u) << rows[k];
  const std::string tables = test::read_text(md);
  EXPECT_NE(tables.find("#### Block"), std::string::npos);
  EXPECT_NE(tables.find("| block | exact | 1.0 | 2 |"), std::string::npos) << tables;
}

TEST(Bench, UnknownSuiteExitsTwoAndMissingFolderExitsFourBeforeTiming) {
  const auto bad = test::run_cli("bench --suite fastest");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--suite"), std::string::npos) << bad.err;
  const auto missing = test::run_cli("bench --csv /nonexistent-wisp-folder/r.csv");
  EXPECT_EQ(missing.exit_code, 4);
  EXPECT_NE(missing.err.find("/nonexistent-wisp-folder/r.csv"), std::string::npos) << missing.err;
  EXPECT_EQ(missing.out.find("block "), std::string::npos) << "it timed before checking its output";
}

TEST(Bench, PlumeSuiteRefusesAMissingSceneBeforeTiming) {
  const auto r = test::run_cli("bench --suite plume --plume-scene /nonexistent.json");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("/nonexistent.json"), std::string::npos) << r.err;
}

// The smoke-only block under dfsph is no fluid at rest (its lattice is
// denser than the smoke's rest density) and its cell_average cases diverge
// within a few steps. Whether or not a case stops, no row of zeros is shown
// or written as if it were a figure, and a stop is named with exit code 3.
TEST(Bench, ACaseThatDivergesIsNamedAndExitsThreeWithoutARowOfZeros) {
  const auto dir = test::temp_dir("bench-stopped");
  const auto csv = dir / "r.csv";
  const auto r = test::run_cli("bench --solver dfsph --particles 2000 --steps 10 --repeats 1 --threads 1 --csv " +
                               csv.string());
  const auto rows = data_lines(test::read_text(csv));
  ASSERT_FALSE(rows.empty()) << r.err;
  for (std::size_t k = 1; k < rows.size(); ++k) {
    std::vector<std::string> fields;
    std::istringstream row(rows[k]);
    for (std::string f; std::getline(row, f, ',');) fields.push_back(f);
    ASSERT_GT(fields.size(), 9u) << rows[k];
    EXPECT_GT(std::stod(fields[9]), 0.0) << "step_ms of zero: " << rows[k];
    EXPECT_GT(std::stod(fields[7]), 0.0) << "no neighbours: " << rows[k];
  }
  std::size_t shown = 0;
  std::istringstream out(r.out);
  for (std::string line; std::getline(out, line);) shown += line.rfind("block ", 0) == 0 ? 1 : 0;
  EXPECT_EQ(shown + 1, rows.size()) << r.out;
  if (rows.size() < 1u + 2 * 2) {
    EXPECT_EQ(r.exit_code, 3) << r.err;
    EXPECT_NE(r.err.find("block (dfsph), 1 thread: stopped: t = "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("diverged"), std::string::npos) << r.err;
  } else {
    EXPECT_EQ(r.exit_code, 0) << r.err;
  }
}

TEST(Bench, BlockCountsTheLatticeNeighboursAndMemory) {
  // At ratio 1.0 a lattice particle has 27 others strictly within 2 spacings,
  // itself included, and up to 6 more at exactly 2 spacings, which float
  // rounding may put inside; the mean is lower for the faces of the block.
  BenchConfig c;
  c.particles = 8000;
  c.steps = 1;
  c.repeats = 1;
  c.smoothing_ratio = 1.0f;
  const BenchResult r = run_block_bench(c);
  EXPECT_GE(r.max_neighbours, 27u);
  EXPECT_LE(r.max_neighbours, 33u);
  EXPECT_GT(r.mean_neighbours, 20.0);
  EXPECT_LT(r.mean_neighbours, 33.0);
  EXPECT_GT(r.step_ms, 0.0);
  EXPECT_GT(r.world_bytes_per_particle, 50.0);
  EXPECT_GT(r.rss_bytes_per_particle, r.world_bytes_per_particle);
}

// The air suite's box is the block's, filled by air mode instead of a burst:
// as many particles, all of them air, solved by dfsph; and the suite writes
// the two cases side by side at each thread count.
TEST(Bench, AirSuiteTimesTheBlockBesideTheSameBoxOfAir) {
  const SceneDef block = block_scene(8000, 1.5f, NeighbourMode::exact);
  const SceneDef air = air_block_scene(8000, 1.5f, NeighbourMode::exact);
  EXPECT_TRUE(air.ambient.air);
  EXPECT_EQ(air.solver.pressure_solver, PressureSolver::dfsph);
  EXPECT_EQ(air.domain.max.x, block.domain.max.x);
  EXPECT_EQ(air.domain.max.z, block.domain.max.z);
  EXPECT_GE(air.air_composition(), 0);
  BenchConfig c;
  c.particles = 8000;
  c.steps = 1;
  c.repeats = 1;
  const BenchResult smoke = run_block_bench(c);
  c.air = true;
  const BenchResult filled = run_block_bench(c);
  EXPECT_EQ(filled.name, "block (air)");
  EXPECT_EQ(filled.particles, smoke.particles);

  const auto dir = test::temp_dir("bench-air");
  const auto csv = dir / "r.csv";
  const auto r = test::run_cli("bench --suite air --particles 2000 --steps 1 --repeats 1 --threads 2 --csv " +
                               csv.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("air mode per particle-step over smoke-only wcsph, 2 threads: "), std::string::npos) << r.out;
  const auto rows = data_lines(test::read_text(csv));
  ASSERT_EQ(rows.size(), 1u + 2 * 2);  // header; (block, block (air)) x (1 and 2 threads)
  EXPECT_EQ(rows[1].rfind("air,block,", 0), 0u) << rows[1];
  EXPECT_EQ(rows[2].rfind("air,block (air),", 0), 0u) << rows[2];
}

TEST(Bench, SearchFindsTheLatticeNeighboursAfterTheParticlesMove) {
  const BenchResult r = run_search_bench(20000, false, 1, 2);
  EXPECT_EQ(r.particles, 20000u);
  // Moved by up to a quarter spacing, the lattice keeps about its 33.
  EXPECT_GT(r.mean_neighbours, 20.0);
  EXPECT_LT(r.mean_neighbours, 45.0);
  EXPECT_GE(r.search_ms, r.search_query_ms);
}

}  // namespace
}  // namespace wisp
