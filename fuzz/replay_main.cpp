// Runs a fuzz target over files, without the fuzzing engine: the seed corpus
// and every input the fuzzers once failed on (fuzz/regressions/), so that the
// plain test suite keeps them fixed. A target's own crash check aborts, which
// fails the test.
//   replay_<target> PATH...               feeds each file (folders: each file in them)
//   replay_<target> --write-seeds DIR     writes the target's generated seeds into DIR
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);
// Seeds a target makes itself (a checkpoint needs a simulation to exist); weak, so most define none.
__attribute__((weak)) std::vector<std::string> wisp_fuzz_seeds();

namespace {

int feed(const std::string& bytes) {
  return LLVMFuzzerTestOneInput(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
}

}  // namespace

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.size() == 2 && args[0] == "--write-seeds") {
    fs::create_directories(args[1]);
    int k = 0;
    if (wisp_fuzz_seeds) {
      for (const std::string& s : wisp_fuzz_seeds()) std::ofstream(fs::path(args[1]) / ("seed" + std::to_string(k++)), std::ios::binary) << s;
    }
    std::printf("wrote %d seeds to %s\n", k, args[1].c_str());
    return 0;
  }
  std::size_t inputs = 0;
  if (wisp_fuzz_seeds) {
    for (const std::string& s : wisp_fuzz_seeds()) {
      feed(s);
      ++inputs;
    }
  }
  for (const std::string& a : args) {
    std::vector<fs::path> files;
    if (fs::is_directory(a)) {
      for (const auto& e : fs::recursive_directory_iterator(a)) {
        if (e.is_regular_file()) files.push_back(e.path());
      }
    } else if (fs::exists(a)) {
      files.emplace_back(a);
    } else {
      std::fprintf(stderr, "replay: %s: no such file or folder\n", a.c_str());
      return 2;
    }
    std::sort(files.begin(), files.end());
    for (const fs::path& f : files) {
      std::ifstream in(f, std::ios::binary);
      std::stringstream ss;
      ss << in.rdbuf();
      feed(ss.str());
      ++inputs;
    }
  }
  std::printf("replayed %zu inputs, none failed\n", inputs);
  return 0;
}
