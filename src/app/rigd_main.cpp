#include "app/cli.hpp"

int main(int argc, char** argv) {
  return rig::app::main_entry(argc, argv);
}
