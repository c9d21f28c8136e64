#include "rigctl/rigctl.hpp"

int main(int argc, char** argv) {
  return rig::rigctl::main_entry(argc, argv);
}
