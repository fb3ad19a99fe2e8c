// wisp: the command line. Parses arguments, runs one subcommand, and turns
// library errors into one line on stderr and a documented exit code.
#include <csignal>
#include <cstdio>
#include <exception>
#include <new>
#include <optional>
#include <system_error>

#include <fmt/format.h>

#include "commands.h"
#ifdef WISP_HAS_MPI
#include "wisp/spread.h"
#endif

namespace wisp::cli {

int report(const Error& e) {
  // In a run spread over processes the first speaks for all of them.
  if (process_rank() == 0) std::fprintf(stderr, "wisp: error: %s\n", e.text().c_str());
  switch (e.kind) {
    case Error::Kind::invalid_input: return exit_invalid;
    case Error::Kind::diverged: return exit_diverged;
    case Error::Kind::io: return exit_io;
  }
  return exit_internal;
}

std::string empty_frames_warning(const std::string& dir, const std::string& what) {
  return fmt::format("{}: no frame shows any aerosol, so the {} nothing; smoke is drawn and exported by its aerosol: "
                     "set compositions.NAME.aerosol.loading in the scene (wisp validate names the compositions "
                     "without one)", dir, what);
}

#ifdef WISP_HAS_MPI
// Started in main, ended before it returns (wisp/spread.h).
std::optional<wisp::MpiSession> g_session;
const wisp::MpiSession* mpi_session() { return g_session ? &*g_session : nullptr; }
int process_rank() { return g_session ? g_session->rank() : 0; }
int process_count() { return g_session ? g_session->size() : 1; }
#else
int process_rank() { return 0; }
int process_count() { return 1; }
#endif

}  // namespace wisp::cli

int main(int argc, char** argv) {
  using namespace wisp::cli;
#ifdef WISP_HAS_MPI
  // Started only under mpirun with other processes (wisp/spread.h), and
  // finished on every way out of main.
  g_session.emplace(argc, argv);
  struct EndSession {
    ~EndSession() { g_session.reset(); }
  } end_session;
#endif
  // A closed stderr or stdout (piped into `head`) must not end a run: the
  // write fails and its text is dropped, and the run goes on.
  std::signal(SIGPIPE, SIG_IGN);
  CLI::App app{"wisp: a particle-based (SPH) smoke simulator.\n"
               "Exit codes: 0 success, 2 invalid scene or arguments, 3 the simulation diverged,\n"
               "4 output could not be written, 1 internal error.",
               "wisp"};
  app.set_version_flag("--version", fmt::format("wisp {}", WISP_VERSION));
  app.require_subcommand(1);
  int exit_code = exit_ok;
  add_run(app, exit_code);
  add_validate(app, exit_code);
  add_presets(app, exit_code);
  add_bench(app, exit_code);
  add_render(app, exit_code);
  add_export(app, exit_code);
  add_view(app, exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // A mistyped subcommand would otherwise read "A subcommand is required".
    const auto extra = app.remaining();
    if (app.get_subcommands().empty() && !extra.empty() && extra.front().rfind('-', 0) != 0) {
      std::fprintf(stderr, "wisp: error: unknown subcommand \"%s\"; expected run, validate, presets, bench, "
                   "render, export or view "
                   "(see wisp --help)\n", extra.front().c_str());
      return exit_invalid;
    }
    std::fprintf(stderr, "wisp: error: %s (see wisp --help)\n", e.what());
    return exit_invalid;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "wisp: error: out of memory: the scene needs more particles than this machine can hold; "
                         "check it with wisp validate, then lower emitter rates, lifetimes or burst sizes, or raise "
                         "solver.particle_spacing\n");
    return exit_invalid;
  } catch (const std::system_error& e) {
    // std::thread's failure to start one (the viewer's threads).
    if (e.code() == std::errc::resource_unavailable_try_again) {
      std::fprintf(stderr, "wisp: error: cannot start a thread (%s); raise the system's limit on processes "
                           "(ulimit -u) or memory (ulimit -v)\n", e.what());
      return exit_invalid;
    }
    std::fprintf(stderr, "wisp: error: internal error: %s\n", e.what());
    return exit_internal;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "wisp: error: internal error: %s\n", e.what());
    return exit_internal;
  }
  return exit_code;
}
