#pragma once
// The source tree a build was configured from, for the programs and tests that
// read its scenes. Defined in a file the build generates (source_tree.cpp.in)
// rather than passed as a compiler definition, so that every other source
// compiles to the same object in any clone and a fresh clone's build comes
// from the compiler cache.

namespace wisp {

// The absolute path of the source tree, without a trailing slash.
const char* source_dir();

}  // namespace wisp
