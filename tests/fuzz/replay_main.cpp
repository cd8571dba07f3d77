// The replay driver: a main() for a fuzz target built without libFuzzer (the Release and the
// sanitizer trees). It runs LLVMFuzzerTestOneInput once on every file of the folders (and on
// the files) given on the command line, in name order, printing each name first so a failure
// names its input. Files whose name starts with '.' are left out (.gitkeep). The first
// argument is the corpus and must hold at least one input; the others (the crashes found so
// far) may be empty. A missing folder, or a corpus with nothing in it, is an error (exit 2): a
// replay that runs nothing must not pass.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);
extern "C" __attribute__((weak)) int LLVMFuzzerInitialize(int* argc, char*** argv);

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  if (LLVMFuzzerInitialize) LLVMFuzzerInitialize(&argc, &argv);
  if (argc < 2) {
    std::fprintf(stderr, "replay: usage: %s CORPUS [FOLDER|FILE...]\n", argv[0]);
    return 2;
  }
  std::vector<fs::path> files;
  for (int i = 1; i < argc; ++i) {
    const std::size_t before = files.size();
    const fs::path p = argv[i];
    std::error_code ec;
    if (fs::is_directory(p, ec)) {
      for (const auto& entry : fs::directory_iterator(p))
        if (entry.is_regular_file() && entry.path().filename().string().rfind('.', 0) != 0)
          files.push_back(entry.path());
    } else if (fs::is_regular_file(p, ec)) {
      files.push_back(p);
    } else {
      std::fprintf(stderr, "replay: error: %s is neither a folder nor a file\n", argv[i]);
      return 2;
    }
    if (i == 1 && files.size() == before) {
      std::fprintf(stderr,
                   "replay: error: the corpus %s holds no input; restore it (git checkout -- %s) or seed it "
                   "(tests/fuzz/README.md)\n",
                   argv[i], argv[i]);
      return 2;
    }
  }
  std::sort(files.begin(), files.end());
  for (const fs::path& f : files) {
    std::fprintf(stderr, "replay: %s\n", f.string().c_str());
    std::ifstream in(f, std::ios::binary);
    const std::vector<char> bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
  }
  std::fprintf(stderr, "replay: %zu input(s), no crash\n", files.size());
  return 0;
}
