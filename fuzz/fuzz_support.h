#pragma once
// What the libFuzzer harnesses share: a private scratch folder for the input file, and a check
// that ends the run loudly when a reader breaks its contract (libFuzzer then keeps the input).
#include <cstddef>
#include <cstdint>
#include <string>

namespace oristudio::fuzz {

/// A fresh folder under $TMPDIR (or /tmp) for this process, removed at exit. Holds
/// `workflows/` and a link `tests` to the source tree's tests/, so a workflow written to
/// workflows/ finds ../tests/data/... as the workflows in the source tree do.
const std::string& scratch_dir();

/// Writes the input to `path` (replacing it).
void write_input(const std::string& path, const uint8_t* data, size_t size);

/// Prints "fuzz: contract broken: <what>" and aborts, so libFuzzer reports the input.
[[noreturn]] void broken(const std::string& what);

/// Aborts unless `message` starts with `prefix` (every error names its file).
void expect_prefix(const std::string& message, const std::string& prefix);

}  // namespace oristudio::fuzz
