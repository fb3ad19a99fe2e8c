// wisp-schema SOURCE_DIR OUT_DIR: writes OUT_DIR/schema/scene.schema.json and
// OUT_DIR/docs/scene-format.md (SOURCE_DIR's, with its key tables made anew)
// from the parameter tables. With OUT_DIR = SOURCE_DIR it updates the
// committed copies (the update-schema target does that).
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "wisp/param_docs.h"

namespace fs = std::filesystem;

namespace {

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + p.string());
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream out(p, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + p.string());
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: wisp-schema SOURCE_DIR OUT_DIR\n");
    return 2;
  }
  try {
    const fs::path source = argv[1], out = argv[2];
    write(out / "schema/scene.schema.json", wisp::scene_schema_text());
    write(out / "docs/scene-format.md", wisp::with_key_tables(read(source / "docs/scene-format.md")));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "wisp-schema: %s\n", e.what());
    return 1;
  }
  return 0;
}
