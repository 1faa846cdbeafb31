// Replays inputs through a libFuzzer harness without libFuzzer: the `main` of the
// fuzz_*-replay executables the test suite runs (fuzz/CMakeLists.txt, ctest `fuzz:<harness>`).
// Each argument is a file or a folder (read recursively, in name order); every regular file in
// it is passed once to the harness's LLVMFuzzerTestOneInput, after its LLVMFuzzerInitialize if
// it has one. The harness aborts on a broken contract (fuzz_support.h), so the test fails on
// the input that once broke a reader (fuzz/regressions/<harness>/) and on every seed; under
// scripts/sanitize.sh the same replay runs under ASan + UBSan. A folder that does not exist is
// skipped (a harness may have no regressions yet), but no input at all is a failure: the test
// would otherwise pass without testing anything.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerInitialize(int* argc, char*** argv) __attribute__((weak));
extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

namespace fs = std::filesystem;

namespace {
std::vector<fs::path> inputs_in(const fs::path& arg) {
  std::vector<fs::path> out;
  if (fs::is_regular_file(arg)) {
    out.push_back(arg);
  } else if (fs::is_directory(arg)) {
    for (const auto& e : fs::recursive_directory_iterator(arg))
      if (e.is_regular_file()) out.push_back(e.path());
    std::sort(out.begin(), out.end());
  } else {
    std::printf("replay: %s does not exist, skipped\n", arg.c_str());
  }
  return out;
}
}  // namespace

int main(int argc, char** argv) {
  std::vector<fs::path> inputs;
  for (int i = 1; i < argc; ++i) {
    std::vector<fs::path> more = inputs_in(argv[i]);
    inputs.insert(inputs.end(), more.begin(), more.end());
  }
  if (inputs.empty()) {
    std::fprintf(stderr, "replay: no input found in the %d argument(s)\n", argc - 1);
    return 1;
  }
  if (LLVMFuzzerInitialize) LLVMFuzzerInitialize(&argc, &argv);
  for (const fs::path& p : inputs) {
    std::ifstream in(p, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (!in.good() && !in.eof()) {
      std::fprintf(stderr, "replay: cannot read %s\n", p.c_str());
      return 1;
    }
    std::printf("replay: %s\n", p.c_str());
    std::fflush(stdout);
    LLVMFuzzerTestOneInput(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
  }
  std::printf("replay: %zu input(s), every one kept the reader's contract\n", inputs.size());
  return 0;
}
