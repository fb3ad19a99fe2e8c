#pragma once
// The wisp subcommands. Each registers itself on the app and, when chosen,
// sets the process exit code.

#include <CLI/CLI.hpp>
#include <string>

#include "wisp/error.h"

namespace wisp::cli {

// Documented exit codes (README, docs/scene-format.md).
enum ExitCode : int {
  exit_ok = 0,
  exit_internal = 1,  // a bug: please report it
  exit_invalid = 2,   // invalid scene or arguments
  exit_diverged = 3,  // the simulation diverged
  exit_io = 4,        // output could not be written
  // 129, 130 and 143: stopped by SIGHUP, SIGINT or SIGTERM, with a checkpoint to resume from (128 + the signal)
};

// Prints "wisp: error: ..." on stderr and returns the exit code for the error.
int report(const Error& e);

// The warning of render and export when no frame they read holds visible
// aerosol ("the images show" nothing, ...).
std::string empty_frames_warning(const std::string& dir, const std::string& what);

// This process's rank and the number of processes of a run spread over
// several by mpirun (0 and 1 otherwise).
int process_rank();
int process_count();
#ifdef WISP_HAS_MPI
}  // namespace wisp::cli
namespace wisp { class MpiSession; }
namespace wisp::cli {
const MpiSession* mpi_session();
#endif

void add_run(CLI::App& app, int& exit_code);
void add_validate(CLI::App& app, int& exit_code);
void add_presets(CLI::App& app, int& exit_code);
void add_bench(CLI::App& app, int& exit_code);
void add_render(CLI::App& app, int& exit_code);
void add_export(CLI::App& app, int& exit_code);
void add_view(CLI::App& app, int& exit_code);

}  // namespace wisp::cli
