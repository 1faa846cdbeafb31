// Reading a plugin library's manifest (its ELF notes, oristudio/plugin.h) from the file's bytes,
// without loading the library: nothing of the library runs. Every offset and size the file gives
// is checked against the file's size before it is used, so any file, truncated or malicious,
// yields a manifest or a PluginError naming the file (fuzz/fuzz_plugin_manifest.cpp drives this).
#include <elf.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <functional>
#include <set>

#include "oristudio/plugin_loader.h"

namespace oristudio {

namespace {

#if defined(__x86_64__)
constexpr int kHostMachine = EM_X86_64;
#elif defined(__aarch64__)
constexpr int kHostMachine = EM_AARCH64;
#else
constexpr int kHostMachine = -1;  // not checked
#endif

constexpr char kSection[] = ".note.oristudio";
constexpr char kOwner[] = "OriStudio";
// Limits far above any real plugin's (a few dozen sections, a note of a few hundred bytes):
// a file claiming more is refused before anything that large is read.
constexpr uint64_t kMaxSections = 1 << 16;
constexpr uint64_t kMaxNamesBytes = 16 << 20;
constexpr uint64_t kMaxNoteBytes = 1 << 20;

// Reads byte ranges of the library: from memory or from the file (pread).
using ReadAt = std::function<bool(uint64_t offset, uint64_t size, void* out)>;

class ManifestParser {
 public:
  ManifestParser(std::string file, uint64_t size, ReadAt read)
      : file_(std::move(file)), size_(size), read_(std::move(read)) {}

  PluginManifest parse() {
    const std::string notes = note_section();
    PluginManifest m = parse_notes(notes);
    if (m.api_version < 0) fail_plugin("its " + std::string(kSection) + " section has no API version note");
    if (m.plugins.empty()) fail_plugin("its " + std::string(kSection) + " section declares no plugin");
    return m;
  }

 private:
  [[noreturn]] void fail_elf(const std::string& why) const {
    throw PluginError("cannot load plugin library " + file_ + ": " + why +
                      "; it was not loaded (none of its code ran). Rebuild it with oristudio_add_plugin() "
                      "(check it with `file " +
                      file_ + "`) or remove it from the plugin path");
  }
  [[noreturn]] void fail_plugin(const std::string& why) const {
    throw PluginError("library " + file_ + " is not an OriStudio plugin of this version: " + why +
                      "; it was not loaded (none of its code ran). Build plugins with the CMake function "
                      "oristudio_add_plugin() of this OriStudio (find_package(OriStudio))");
  }

  // Bytes [offset, offset + size) of the file, or fails naming `what`.
  std::string bytes(uint64_t offset, uint64_t size, const std::string& what) const {
    if (offset > size_ || size > size_ - offset)
      fail_elf(what + " lies outside the file (offset " + std::to_string(offset) + ", " + std::to_string(size) +
               " bytes, the file has " + std::to_string(size_) + "): a truncated or damaged file");
    std::string out(static_cast<size_t>(size), '\0');
    if (size > 0 && !read_(offset, size, &out[0])) fail_elf("cannot read " + what);
    return out;
  }

  std::string note_section() const {
    if (size_ < sizeof(Elf64_Ehdr))
      fail_elf("not an ELF file (" + std::to_string(size_) + " bytes, shorter than an ELF header)");
    Elf64_Ehdr eh;
    std::memcpy(&eh, bytes(0, sizeof eh, "the ELF header").data(), sizeof eh);
    if (std::memcmp(eh.e_ident, ELFMAG, SELFMAG) != 0) fail_elf("not an ELF file (it does not start with \\x7fELF)");
    if (eh.e_ident[EI_CLASS] != ELFCLASS64 || eh.e_ident[EI_DATA] != ELFDATA2LSB)
      fail_elf("not a 64-bit little-endian ELF file, as this oristudio is");
    if (eh.e_type != ET_DYN)
      fail_elf("an ELF file but not a shared library (e_type " + std::to_string(eh.e_type) + ")");
    if (kHostMachine >= 0 && eh.e_machine != kHostMachine)
      fail_elf("a shared library for another machine (e_machine " + std::to_string(eh.e_machine) + ")");
    if (eh.e_shoff == 0) fail_plugin("it has no section headers, so no " + std::string(kSection) + " section");
    if (eh.e_shentsize != sizeof(Elf64_Shdr)) fail_elf("its section headers have an unexpected size");
    // Section 0 holds the real count and string table index when they do not fit the header.
    const Elf64_Shdr first = section(eh.e_shoff, 0);
    uint64_t count = eh.e_shnum != 0 ? eh.e_shnum : first.sh_size;
    uint64_t names_index = eh.e_shstrndx != SHN_XINDEX ? eh.e_shstrndx : first.sh_link;
    if (count == 0 || count > kMaxSections) fail_elf("it claims " + std::to_string(count) + " sections");
    if (names_index >= count) fail_elf("its section name table index is out of range");
    const std::string table = bytes(eh.e_shoff, count * sizeof(Elf64_Shdr), "the section header table");
    auto header = [&](uint64_t k) {
      Elf64_Shdr sh;
      std::memcpy(&sh, table.data() + k * sizeof(Elf64_Shdr), sizeof sh);
      return sh;
    };
    const Elf64_Shdr names_header = header(names_index);
    if (names_header.sh_type == SHT_NOBITS || names_header.sh_size > kMaxNamesBytes)
      fail_elf("its section name table is malformed");
    const std::string names = bytes(names_header.sh_offset, names_header.sh_size, "the section name table");
    for (uint64_t k = 0; k < count; ++k) {
      const Elf64_Shdr sh = header(k);
      if (sh.sh_name >= names.size() || names.compare(sh.sh_name, sizeof kSection, kSection, sizeof kSection) != 0)
        continue;
      if (sh.sh_type == SHT_NOBITS || sh.sh_size > kMaxNoteBytes)
        fail_plugin("its " + std::string(kSection) + " section is malformed");
      return bytes(sh.sh_offset, sh.sh_size, "the " + std::string(kSection) + " section");
    }
    fail_plugin("it has no " + std::string(kSection) +
                " section (the manifest oristudio_add_plugin() and "
                "ORISTUDIO_REGISTER_* write)");
  }

  Elf64_Shdr section(uint64_t table, uint64_t k) const {
    Elf64_Shdr sh;
    std::memcpy(&sh, bytes(table + k * sizeof(Elf64_Shdr), sizeof sh, "section header " + std::to_string(k)).data(),
                sizeof sh);
    return sh;
  }

  static uint32_t word(const std::string& s, size_t at) {
    uint32_t w;
    std::memcpy(&w, s.data() + at, 4);
    return w;
  }
  static size_t padded(uint64_t n) { return static_cast<size_t>((n + 3) / 4 * 4); }

  PluginManifest parse_notes(const std::string& s) const {
    PluginManifest m;
    std::set<std::string> names;
    size_t at = 0;
    while (at + 4 <= s.size()) {
      // Zero words between notes are alignment padding (compilers, sanitizers' redzones).
      if (word(s, at) == 0) {
        at += 4;
        continue;
      }
      if (at + 12 > s.size()) fail_plugin("its manifest ends inside a note header");
      const uint32_t namesz = word(s, at), descsz = word(s, at + 4), type = word(s, at + 8);
      at += 12;
      if (padded(namesz) > s.size() - at || padded(descsz) > s.size() - padded(namesz) - at)
        fail_plugin("a note of its manifest runs past the end of the section");
      const std::string owner = s.substr(at, namesz);
      const std::string desc = s.substr(at + padded(namesz), descsz);
      at += padded(namesz) + padded(descsz);
      if (owner != std::string(kOwner, sizeof kOwner)) continue;  // another owner's note
      if (type == detail::kNoteApiVersion) {
        if (desc.size() != 4) fail_plugin("its API version note has " + std::to_string(desc.size()) + " bytes, not 4");
        const int v = static_cast<int>(word(desc, 0));
        if (m.api_version >= 0 && m.api_version != v)
          fail_plugin("it declares two API versions, " + std::to_string(m.api_version) + " and " + std::to_string(v) +
                      " (sources built against different OriStudio headers)");
        m.api_version = v;
      } else if (type == detail::kNotePlugin) {
        const size_t end = desc.size() < 4 ? std::string::npos : desc.find('\0', 4);
        if (end == std::string::npos || end == 4) fail_plugin("a plugin note of its manifest has no name");
        const uint32_t kind = word(desc, 0);
        if (kind > static_cast<uint32_t>(PluginKind::Objective))
          fail_plugin("a plugin note of its manifest has an unknown kind " + std::to_string(kind));
        const std::string name = desc.substr(4, end - 4);
        if (!names.insert(name).second) fail_plugin("it declares plugin '" + name + "' twice");
        m.plugins.emplace_back(static_cast<PluginKind>(kind), name);
      }
      // Other types of our owner: from a newer OriStudio; the API version says whether it matters.
    }
    return m;
  }

  std::string file_;
  uint64_t size_;
  ReadAt read_;
};

struct Fd {
  int fd;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

PluginManifest parse_plugin_manifest(const std::string& bytes, const std::string& file) {
  return ManifestParser(file, bytes.size(),
                        [&](uint64_t offset, uint64_t size, void* out) {
                          std::memcpy(out, bytes.data() + offset, static_cast<size_t>(size));
                          return true;
                        })
      .parse();
}

PluginManifest read_plugin_manifest(const std::string& file) {
  // O_NONBLOCK: a FIFO named ori-x.so must not block the open; its type is checked on the descriptor.
  Fd f{::open(file.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC)};
  if (f.fd < 0) throw PluginError("cannot open plugin library " + file + ": " + std::strerror(errno));
  struct stat st;
  if (::fstat(f.fd, &st) != 0 || !S_ISREG(st.st_mode))
    throw PluginError("cannot load plugin library " + file + ": not a regular file; remove it from the plugin path");
  return ManifestParser(file, static_cast<uint64_t>(st.st_size),
                        [&](uint64_t offset, uint64_t size, void* out) {
                          char* p = static_cast<char*>(out);
                          while (size > 0) {
                            const ssize_t n = ::pread(f.fd, p, static_cast<size_t>(size), static_cast<off_t>(offset));
                            if (n < 0 && errno == EINTR) continue;
                            if (n <= 0) return false;
                            p += n;
                            offset += static_cast<uint64_t>(n);
                            size -= static_cast<uint64_t>(n);
                          }
                          return true;
                        })
      .parse();
}

}  // namespace oristudio
