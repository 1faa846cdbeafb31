#include "common/output_folder.h"

#include <fcntl.h>
#include <stdio.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "base/atomic_file.h"

namespace oristudio::studio {

namespace fs = std::filesystem;

const char* const kCheckpointFile = "checkpoint.json";
const char* const kEnsemblePlanFile = "ensemble-plan.json";

namespace {

// The absolute, lexically normal form of `dir` (relative to the current folder), without a
// trailing slash.
fs::path absolute_path(const std::string& dir) {
  fs::path p = fs::absolute(fs::path(dir)).lexically_normal();
  if (p.filename().empty() && p.has_parent_path() && p != p.root_path()) p = p.parent_path();
  return p;
}

// An earlier OriStudio result: its summary.json says which version of oristudio wrote it.
bool is_result_folder(const fs::path& dir) {
  for (const char* f : {"summary.json", kEnsemblePlanFile}) {
    std::ifstream in(dir / f);
    if (!in) continue;
    const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
    if (j.is_object() && j.contains("oristudio_version") && j["oristudio_version"].is_string()) return true;
  }
  return false;
}

bool inside(const fs::path& p, const fs::path& dir) {
  const std::string a = p.string(), d = dir.string();
  return a == d || (a.size() > d.size() && a.compare(0, d.size(), d) == 0 && (d == "/" || a[d.size()] == '/'));
}

void fsync_dir(const std::string& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

std::string errno_text() { return std::strerror(errno); }

}  // namespace

std::string output_path_problem(const std::string& dir) {
  if (dir.empty())
    return "the output folder is empty; give a folder such as out/NAME (an empty path would put the results "
           "in the current folder or the file-system root)";
  std::error_code ec;
  const fs::path p = absolute_path(dir);
  if (p == p.root_path())
    return "the output folder '" + dir + "' is the file-system root; give a folder such as out/NAME";
  (void)ec;
  return "";
}

OutputFolder::OutputFolder(const std::string& dir, const std::string& workflow_file) {
  const std::string bad = output_path_problem(dir);
  if (!bad.empty()) throw OutputFolderError(bad);
  std::error_code ec;
  // Symbolic links are followed: a link to a folder puts the results in the folder it names.
  const fs::path t = fs::weakly_canonical(absolute_path(dir), ec);
  if (ec || t == t.root_path()) throw OutputFolderError("cannot use '" + dir + "' as the output folder");
  target_ = t.string();
  parent_ = t.parent_path().string();
  name_ = t.filename().string();
  const fs::path cwd = fs::weakly_canonical(fs::current_path(ec), ec);
  if (!ec && inside(cwd, t))
    throw OutputFolderError("the output folder " + target_ +
                            " is the current folder or contains it; a run replaces its output folder as a whole, so "
                            "give a folder of its own (e.g. out/NAME)");
  if (!workflow_file.empty()) {
    const fs::path wf = fs::weakly_canonical(fs::absolute(workflow_file), ec);
    if (!ec && inside(wf, t))
      throw OutputFolderError("the workflow " + workflow_file + " lies inside the output folder " + target_ +
                              ", which a run replaces as a whole; give another output folder");
  }
  if (fs::exists(fs::symlink_status(t))) {
    if (!fs::is_directory(t)) throw OutputFolderError("the output folder " + target_ + " exists and is not a folder");
    if (!fs::is_empty(t, ec) && !is_result_folder(t))
      throw OutputFolderError(
          "the output folder " + target_ +
          " holds files that are not an OriStudio result (no summary.json written by oristudio); "
          "a run replaces its output folder as a whole, so choose another folder or empty this one");
    if (::access(target_.c_str(), W_OK) != 0)
      throw OutputFolderError("the output folder " + target_ + " is not writable: " + errno_text());
  }
  try {
    make_dirs(parent_);
  } catch (const std::exception& e) {
    throw OutputFolderError(std::string("cannot create the output folder's parent: ") + e.what());
  }
  const std::string lock = parent_ + "/." + name_ + ".lock";
  lock_fd_ = ::open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (lock_fd_ < 0) throw OutputFolderError("cannot write into " + parent_ + " (for " + target_ + "): " + errno_text());
  if (::flock(lock_fd_, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    char pid[32] = {0};
    const ssize_t n = ::pread(lock_fd_, pid, sizeof(pid) - 1, 0);
    ::close(lock_fd_);
    lock_fd_ = -1;
    if (err == EWOULDBLOCK)
      throw OutputFolderError("another oristudio run" + (n > 0 ? " (pid " + std::string(pid) + ")" : std::string()) +
                              " is writing into " + target_ + "; wait for it to end, or choose another folder (-o)");
    throw OutputFolderError("cannot lock " + lock + ": " + std::strerror(err));
  }
  const std::string me = std::to_string(static_cast<long>(::getpid()));
  if (::ftruncate(lock_fd_, 0) != 0 || ::pwrite(lock_fd_, me.data(), me.size(), 0) != static_cast<ssize_t>(me.size()))
    throw OutputFolderError("cannot write into " + parent_ + " (for " + target_ + "): " + errno_text());
}

OutputFolder::~OutputFolder() {
  std::error_code ec;
  bool kept = committed_;
  if (!committed_ && !staging_.empty()) {
    if (fs::exists(fs::path(staging_) / kCheckpointFile, ec))
      kept = true;
    else
      fs::remove_all(staging_, ec);
  }
  // A run that leaves nothing (bad input found once computed) leaves no lock file either; the
  // file goes before the lock is released, so a run that starts meanwhile makes its own.
  if (lock_fd_ >= 0 && !kept) fs::remove(parent_ + "/." + name_ + ".lock", ec);
  if (lock_fd_ >= 0) ::close(lock_fd_);  // releases the lock
}

std::vector<std::string> OutputFolder::stale_runs() const {
  std::vector<std::pair<fs::file_time_type, std::string>> runs;
  std::error_code ec;
  const std::string prefix = "." + name_ + ".run-";
  for (const auto& e : fs::directory_iterator(parent_, ec)) {
    const std::string n = e.path().filename().string();
    if (n.compare(0, prefix.size(), prefix) != 0 || e.path().string() == staging_ || !e.is_directory(ec)) continue;
    runs.push_back({fs::last_write_time(e.path(), ec), e.path().string()});
  }
  std::sort(runs.rbegin(), runs.rend());
  std::vector<std::string> out;
  for (const auto& r : runs) out.push_back(r.second);
  return out;
}

std::vector<std::string> OutputFolder::earlier_runs() const {
  std::vector<std::string> r = stale_runs();
  if (fs::is_directory(target_)) r.push_back(target_);
  return r;
}

void OutputFolder::start() {
  std::string templ = parent_ + "/." + name_ + ".run-XXXXXX";
  if (::mkdtemp(templ.data()) == nullptr)
    throw OutputFolderError("cannot create a folder in " + parent_ + " (for " + target_ + "): " + errno_text());
  staging_ = templ;
  // mkdtemp makes the folder private (0700); a result folder has the usual permissions.
  const mode_t mask = ::umask(0);
  ::umask(mask);
  ::chmod(staging_.c_str(), 0777 & ~mask);
  // A file written now finds a full disk or a read-only file system before the first solve.
  try {
    write_file_atomic(staging_ + "/.probe", std::to_string(static_cast<long>(::getpid())) + "\n");
    fs::remove(staging_ + "/.probe");
  } catch (const std::exception& e) {
    throw OutputFolderError(std::string("the output folder is not writable: ") + e.what());
  }
  std::error_code ec;
  for (const auto& s : stale_runs()) fs::remove_all(s, ec);  // we hold the lock: their runs are gone
}

void OutputFolder::start_in_place(bool clear) {
  std::error_code ec;
  if (clear)
    for (const auto& e : fs::directory_iterator(target_, ec)) fs::remove_all(e.path(), ec);
  try {
    make_dirs(target_);
    write_file_atomic(target_ + "/.probe", std::to_string(static_cast<long>(::getpid())) + "\n");
    fs::remove(target_ + "/.probe");
  } catch (const std::exception& e) {
    throw OutputFolderError(std::string("the output folder is not writable: ") + e.what());
  }
  staging_ = target_;
  committed_ = true;  // nothing to move, nothing to remove
  for (const auto& s : stale_runs()) fs::remove_all(s, ec);
}

void OutputFolder::commit() {
  fsync_dir(staging_);
  std::error_code ec;
  if (fs::exists(fs::symlink_status(target_))) {
    // One atomic exchange of the two names where the file system supports it; else two renames
    // (between them, for an instant, the target does not exist: it is never half old, half new).
    if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, target_.c_str(), RENAME_EXCHANGE) != 0) {
      const std::string old = parent_ + "/." + name_ + ".run-old-" + std::to_string(static_cast<long>(::getpid()));
      if (std::rename(target_.c_str(), old.c_str()) != 0)
        throw OutputFolderError("cannot replace " + target_ + ": " + errno_text() + "; the results are in " + staging_);
      if (std::rename(staging_.c_str(), target_.c_str()) != 0)
        throw OutputFolderError("cannot move the results to " + target_ + ": " + errno_text() + "; they are in " +
                                staging_ + ", the earlier result in " + old);
      committed_ = true;
      fs::remove_all(old, ec);
    } else {
      committed_ = true;
      fs::remove_all(staging_, ec);  // now the earlier result
    }
  } else {
    if (std::rename(staging_.c_str(), target_.c_str()) != 0)
      throw OutputFolderError("cannot move the results to " + target_ + ": " + errno_text() + "; they are in " +
                              staging_);
    committed_ = true;
  }
  fsync_dir(parent_);
}

}  // namespace oristudio::studio
