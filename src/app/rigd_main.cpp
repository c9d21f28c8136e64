#include <cstdio>
#include <cstdlib>
#include <exception>

#include "app/cli.hpp"
#include "app/run.hpp"

// Whatever goes wrong at the outermost level, the outputs go safe before the process ends: an
// exception that escapes main_entry, and (through the terminate handler) one thrown where it
// cannot be caught, e.g. on the writer or monitor thread.
int main(int argc, char** argv) {
  std::set_terminate([] {
    rig::app::emergency_stop();
    std::fputs("rigd: fatal error; outputs driven safe\n", stderr);
    std::abort();
  });
  try {
    return rig::app::main_entry(argc, argv);
  } catch (const std::exception& e) {
    rig::app::emergency_stop();
    std::fprintf(stderr, "rigd: fatal error: %s; outputs driven safe\n", e.what());
  } catch (...) {
    rig::app::emergency_stop();
    std::fputs("rigd: fatal error; outputs driven safe\n", stderr);
  }
  return 70;  // EX_SOFTWARE
}
