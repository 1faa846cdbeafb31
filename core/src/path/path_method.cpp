// The registry of path methods and solve_path() (path_method.h).
#include "path/path_method.h"

#include <map>
#include <mutex>
#include <stdexcept>

#include "path/solver.h"

namespace oristudio {

namespace {

struct Registry {
  std::mutex mutex;
  std::map<std::string, PathMethodEntry> methods;  // node-based: entries never move
};

Registry& registry() {
  static Registry r;
  return r;
}

std::string joined_names() {
  std::string s;
  for (const auto& n : path_method_names()) s += (s.empty() ? "" : ", ") + n;
  return s;
}

}  // namespace

bool register_path_method(PathMethodEntry entry) {
  if (entry.name.empty()) throw std::invalid_argument("register_path_method: empty name");
  if (!entry.method) throw std::invalid_argument("register_path_method: no method for '" + entry.name + "'");
  Registry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  const std::string name = entry.name;
  if (!r.methods.emplace(name, std::move(entry)).second)
    throw std::invalid_argument("register_path_method: '" + name + "' is already registered");
  return true;
}

const PathMethodEntry* find_path_method(const std::string& name) {
  Registry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  const auto it = r.methods.find(name);
  return it == r.methods.end() ? nullptr : &it->second;
}

std::vector<std::string> path_method_names() {
  Registry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  std::vector<std::string> names;
  for (const auto& kv : r.methods) names.push_back(kv.first);
  return names;
}

PathResult solve_path(const Model& model, const BoundaryConditions& bc, const PathOptions& options) {
  const PathMethodEntry* m = find_path_method(options.control.name);
  if (!m) {
    PathResult r;
    r.summary.termination = Termination::Failed;
    r.summary.message = "unknown path control '" + options.control.name + "' (registered: " + joined_names() + ")";
    return r;
  }
  return m->method->solve(model, bc, options);
}

}  // namespace oristudio
