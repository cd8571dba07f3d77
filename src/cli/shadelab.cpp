// shadelab: the command line. Everything it does lives in the libraries; app.h runs it.
#include <string>
#include <vector>

#include "src/cli/app.h"

int main(int argc, char** argv) {
  return shadelab::cli::run(std::vector<std::string>(argv, argv + argc));
}
