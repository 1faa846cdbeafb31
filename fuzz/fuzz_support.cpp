#include "fuzz_support.h"

#include <stdlib.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <system_error>

namespace oristudio::fuzz {

namespace {
std::string make_scratch() {
  const char* t = getenv("TMPDIR");
  std::string tmpl = std::string(t && *t ? t : "/tmp") + "/oristudio-fuzz-XXXXXX";
  if (!mkdtemp(&tmpl[0])) broken("cannot create a scratch folder from " + tmpl);
  std::filesystem::create_directory(tmpl + "/workflows");
  std::filesystem::create_directory_symlink(std::string(ORISTUDIO_SOURCE_DIR) + "/tests", tmpl + "/tests");
  return tmpl;
}
struct Scratch {
  std::string dir = make_scratch();
  ~Scratch() {
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
  }
};
}  // namespace

const std::string& scratch_dir() {
  static const Scratch s;
  return s.dir;
}

void write_input(const std::string& path, const uint8_t* data, size_t size) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  if (!out) broken("cannot write the input to " + path);
}

void broken(const std::string& what) {
  std::fprintf(stderr, "fuzz: contract broken: %s\n", what.c_str());
  std::fflush(stderr);
  abort();
}

void expect_prefix(const std::string& message, const std::string& prefix) {
  if (message.compare(0, prefix.size(), prefix) != 0)
    broken("a message does not start with '" + prefix + "': " + message);
}

}  // namespace oristudio::fuzz
