#pragma once
// Reading a file the user names (a scene, a mesh): the checks before its
// reader, with messages that say what kind of file was expected.

#include <cstddef>
#include <string>
#include <string_view>

#include "wisp/error.h"

namespace wisp {

// The whole file, or an invalid_input error naming path when it is missing, a
// folder, larger than max_bytes or unreadable. `kind` names it in messages
// ("scene file"); `folder_hint` follows "is a folder, expected a ..." .
Expected<std::string> read_input_file(const std::string& path, std::string_view kind, std::string_view folder_hint,
                                      std::size_t max_bytes);

}  // namespace wisp
