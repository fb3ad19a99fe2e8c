// wisp view: placeholder until the command lands.
#include "commands.h"

namespace wisp::cli {

void add_view(CLI::App& app, int& exit_code) {
  (void)app;
  (void)exit_code;
}

}  // namespace wisp::cli
