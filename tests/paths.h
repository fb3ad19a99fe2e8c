#pragma once
// Where the tests find the source tree and the wisp program. The paths are in
// a file the build generates (paths.cpp.in), not compiler definitions, so that
// the test sources compile to the same objects in every clone.

#include "source_tree.h"

namespace wisp::test {

// The wisp program this build made.
const char* cli_path();

}  // namespace wisp::test
