#pragma once
// Tables of benchmark results: for the terminal, as CSV (bench/results/) and
// as Markdown (docs/performance.md).

#include <string>
#include <vector>

#include "wisp/bench.h"

namespace wisp::cli {

struct BenchMeta {
  std::string machine;  // CPU model and core count
  std::string build;    // build_kind() and query_path()
  std::string date;     // UTC, ISO 8601
  std::string command;
};

BenchMeta bench_meta(const std::string& command);
std::string terminal_header();
std::string terminal_row(const BenchResult& r);
std::string csv(const std::vector<BenchResult>& rows, const BenchMeta& meta);
std::string markdown(const std::vector<BenchResult>& rows, const BenchMeta& meta);

}  // namespace wisp::cli
