// quatframe: the command-line tool. Parse, call the library, print. Exit codes: 0 success, 1 bad
// data (or a failed read or write), 2 bad usage; every error is one line on standard error.
#include <csignal>
#include <cstdio>
#include <iostream>
#include <string>

#include <quatframe/error.hpp>
#include <quatframe_tool/version.hpp>

#include "command.hpp"

namespace {

int fail(int code, const std::string& message) {
  try {
    quatframe::tool::standard_output().flush();  // every result before the error
  } catch (const std::exception&) {
    // The error being reported comes first; the exit code is non-zero either way.
  }
  quatframe::tool::print_error(message);  // escapes what came from the input or the command line
  return code;
}

/// The subcommand that ran (the deepest one parsed: draw slerp, not draw).
const CLI::App* ran(const CLI::App& app) {
  const CLI::App* at = &app;
  for (;;) {
    const std::vector<CLI::App*> parsed = at->get_subcommands();
    if (parsed.empty()) return at;
    at = parsed.front();
  }
}

/// Help and version go to std::cout through CLI11: their write is checked too.
int finish_cout(int code) {
  std::cout.flush();
  if (!std::cout) return fail(1, "cannot write standard output");
  return code;
}

const char* const kCommands[] = {"example", "convert", "frames", "slerp",    "mean",
                                 "align",   "compose", "inverse", "relative", "apply", "unflip", "rates", "draw"};

}  // namespace

int main(int argc, char** argv) {
  using namespace quatframe::tool;
  // Past a file size limit a write fails with EFBIG (and is reported) instead of killing the process.
  std::signal(SIGXFSZ, SIG_IGN);
  CLI::App app{
      "quatframe: quaternions, rotation matrices, Euler angles and frame rotations in the seed's notation.\n"
      "A rotation ^A_B q is frame B relative to frame A; it carries coordinates from A to B.\n"
      "Exit status: 0 success, 1 bad data (or a failed write), 2 bad usage.",
      "quatframe"};
  app.set_version_flag("--version", std::string("quatframe ") + version);
  app.require_subcommand(1);
  register_example(app);
  register_convert(app);
  register_frames(app);
  register_slerp(app);
  register_mean(app);
  register_align(app);
  register_compose(app);
  register_inverse(app);
  register_relative(app);
  register_apply(app);
  register_series(app);
  register_draw(app);

  if (argc > 1 && argv[1][0] != '-') {
    const std::string first = argv[1];
    bool known = false;
    for (const char* c : kCommands) known = known || first == c;
    if (!known) {
      std::string list;
      for (const char* c : kCommands) list += std::string(list.empty() ? "" : ", ") + c;
      return fail(2, "unknown command " + quote_word(first) + ": use one of " + list + " (quatframe --help)");
    }
  }

  try {
    app.parse(argc, argv);
    standard_output().finish();
    return exit_status();
  } catch (const CLI::CallForHelp& e) {
    return finish_cout(app.exit(e));
  } catch (const CLI::CallForAllHelp& e) {
    return finish_cout(app.exit(e));
  } catch (const CLI::CallForVersion& e) {
    return finish_cout(app.exit(e));
  } catch (const CLI::ParseError& e) {
    return fail(2, e.what());
  } catch (const UsageError& e) {
    return fail(2, e.what());
  } catch (const OutputError& e) {
    return fail(1, e.what());
  } catch (const quatframe::Error& e) {
    return fail(1, e.what() + error_hint(e.code(), *ran(app)));
  } catch (const std::exception& e) {
    return fail(1, e.what());
  }
}
