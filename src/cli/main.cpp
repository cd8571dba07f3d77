// shadelab: the command line. Everything it does lives in the libraries; app.h runs it.
#include <malloc.h>

#include <string>
#include <vector>

#include "src/cli/app.h"

int main(int argc, char** argv) {
  // A batch process that renders frame after frame (--repeat, report, tradeoff): blocks of up
  // to 32 MiB (glibc's largest mmap threshold: a 1M-triangle mesh's vertex results, a 1024x1024
  // colour buffer) come from the heap, and freed memory stays with the process instead of
  // going back to the kernel, so the next frame reuses it without page faults. Memory is
  // returned at exit; the peak is unchanged.
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  return shadelab::cli::run(std::vector<std::string>(argv, argv + argc));
}
