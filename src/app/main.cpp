// tethersim: tethered millirobot manipulation, simulated headless.
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <cstdio>
#include <exception>

#include "tethersim/app/command_line.h"
#include "tethersim/scenario/input_error.h"

namespace {

// Prints the one line of a failure: "tethersim: <what>".
int Fail(const std::string& what, int status) {
  std::fprintf(stderr, "tethersim: %s\n", tethersim::ShowValue(what, 800).c_str());
  return status;
}

int Main(int argc, char** argv) {
  spdlog::set_pattern("%v");
  const tethersim::CommandLine cl = tethersim::ParseCommandLine(argc, argv);
  if (cl.answered) {
    if (cl.exit_status == 0) {
      std::fputs(cl.text.c_str(), stdout);
      return 0;
    }
    return Fail(cl.text, cl.exit_status);
  }
  char self[4096];
  const ssize_t n = ::readlink("/proc/self/exe", self, sizeof self - 1);
  return tethersim::RunCommandLine(cl, n > 0 ? std::string(self, static_cast<std::size_t>(n)) : std::string(argv[0]));
}

}  // namespace

int main(int argc, char** argv) {
  // Bad input is exit 2; anything else that escapes is a one-line internal
  // error, exit 1 (outputs are committed only at the end, so none looks complete).
  try {
    return Main(argc, argv);
  } catch (const tethersim::InputError& e) {
    return Fail(e.what(), 2);
  } catch (const std::exception& e) {
    return Fail(std::string("internal error: ") + e.what(), 1);
  } catch (...) {
    return Fail("internal error: an unknown exception", 1);
  }
}
