#pragma once
// The --frames A:B option of the commands that read a finished run.

#include <string>
#include <utility>

#include "wisp/error.h"

namespace wisp::cli {

// "A:B", "A:", ":B" or "A", inclusive; "" = every frame.
Expected<std::pair<int, int>> frame_range(const std::string& text);

}  // namespace wisp::cli
