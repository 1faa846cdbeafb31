#include "run/checkpoint.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <type_traits>

#include <oristudio/version.h>

namespace oristudio::studio {

using json = nlohmann::json;

namespace {

// Doubles as C99 hexadecimal floats ("0x1.8p+1"): exact, NaN and inf included.
json hex(double v) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%a", v);
  return buf;
}
double unhex(const json& j) {
  const std::string s = j.get<std::string>();
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || *end != '\0') throw std::invalid_argument("'" + s + "' is not a number");
  return v;
}

json hex(const Eigen::VectorXd& v) {
  json a = json::array();
  for (int k = 0; k < v.size(); ++k) a.push_back(hex(v[k]));
  return a;
}
Eigen::VectorXd unhex_vector(const json& j) {
  Eigen::VectorXd v(j.size());
  for (size_t k = 0; k < j.size(); ++k) v[k] = unhex(j[k]);
  return v;
}

Termination termination_from(const std::string& s) {
  for (Termination t : {Termination::Converged, Termination::StepLimit, Termination::Diverged, Termination::Unstable,
                        Termination::Infeasible, Termination::Failed})
    if (s == to_string(t)) return t;
  throw std::invalid_argument("unknown termination '" + s + "'");
}

// Every field of a checkpoint is named once, here; `io` writes it (Writer) or reads it (Reader).
template <class Io>
void fields(Io& io, IterationRecord& r) {
  io("iteration", r.iteration);
  io("evaluation", r.evaluation);
  io("objective", r.objective);
  io("design", r.design);
  io("first_order_optimality", r.first_order_optimality);
  io("step", r.step);
  io("max_constraint_violation", r.max_constraint_violation);
}

template <class Io>
void fields(Io& io, OptimizationSummary& o) {
  io("termination", o.termination);
  io("message", o.message);
  io("nlopt_result", o.nlopt_result);
  io("initial_design", o.initial_design);
  io("design", o.design);
  io("initial_objective", o.initial_objective);
  io("objective", o.objective);
  io("iterations", o.iterations);
  io("evaluations", o.evaluations);
  io("rejected", o.rejected);
  io("history", o.history);
  io("constraint_residuals", o.constraint_residuals);
  io("seconds", o.seconds);
  io("numerical_geometry_jacobian", o.numerical_geometry_jacobian);
}

struct Writer {
  json j = json::object();
  template <class T>
  void operator()(const char* key, const T& v) {
    if constexpr (std::is_same_v<T, double> || std::is_same_v<T, Eigen::VectorXd>)
      j[key] = hex(v);
    else if constexpr (std::is_same_v<T, Termination>)
      j[key] = to_string(v);
    else if constexpr (std::is_same_v<T, std::vector<IterationRecord>>) {
      j[key] = json::array();
      for (const auto& r : v) j[key].push_back(write(r));
    } else
      j[key] = v;
  }
  template <class T>
  static json write(const T& x) {
    Writer w;
    fields(w, const_cast<T&>(x));  // fields() only reads through a Writer
    return w.j;
  }
};

struct Reader {
  const json& j;
  template <class T>
  void operator()(const char* key, T& v) {
    const json& x = j.at(key);
    if constexpr (std::is_same_v<T, double>)
      v = unhex(x);
    else if constexpr (std::is_same_v<T, Eigen::VectorXd>)
      v = unhex_vector(x);
    else if constexpr (std::is_same_v<T, Termination>)
      v = termination_from(x.get<std::string>());
    else if constexpr (std::is_same_v<T, std::vector<IterationRecord>>) {
      for (const auto& r : x) v.push_back(read<IterationRecord>(r));
    } else
      v = x.get<T>();
  }
  template <class T>
  static T read(const json& j) {
    T x;
    Reader r{j};
    fields(r, x);
    return x;
  }
};

}  // namespace

std::vector<std::string> run_inputs(const Workflow& w, PluginLoader& loader) {
  std::vector<std::string> files = {"/proc/self/exe", w.file};
  // A plugin's library, and the files its parameters name.
  auto add = [&](const LoadedPlugin& lp, const ParamSet& values) {
    files.push_back(lp.library);
    for (const ParamSpec& spec : lp.params.specs())
      if (spec.is_path && values.has(spec.name)) files.push_back(values.string(spec.name));
  };
  add(loader.get(PluginKind::Pattern, w.scene.pattern), w.scene.pattern_params);
  for (const MaterialSpec& m : w.scene.materials) {
    const LoadedPlugin* law = nullptr;
    try {
      law = &loader.get(PluginKind::BarLaw, m.law);
    } catch (const PluginError&) {  // not a bar law: a spring law (validation checked it is one)
      law = &loader.get(PluginKind::SpringLaw, m.law);
    }
    add(*law, m.params);
  }
  for (const ObjectiveSpec& o : w.objectives) add(loader.get(PluginKind::Objective, o.plugin), o.params);
  return files;
}

std::string run_fingerprint(const std::vector<std::string>& inputs, const std::vector<std::string>& overrides) {
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a
  auto mix = [&h](const std::string& bytes) {
    for (unsigned char ch : bytes) h = (h ^ ch) * 1099511628211ull;
    h = (h ^ 0xffu) * 1099511628211ull;  // a separator no UTF-8 text holds
  };
  mix(ORISTUDIO_VERSION_STRING);
  for (const auto& f : inputs) {
    std::ifstream in(f, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    mix(text.str());
  }
  for (const auto& o : overrides) mix(o);
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

std::string checkpoint_text(const Checkpoint& c) {
  json s = json::array();
  for (const auto& o : c.stages) s.push_back(Writer::write(o));
  return json{{"oristudio_checkpoint", 1}, {"fingerprint", c.fingerprint}, {"stages", s}}.dump(1) + "\n";
}

std::optional<Checkpoint> parse_checkpoint(const std::string& text, std::string* why) {
  try {
    const json j = json::parse(text);
    if (j.at("oristudio_checkpoint") != 1) throw std::invalid_argument("unknown checkpoint version");
    Checkpoint c;
    c.fingerprint = j.at("fingerprint");
    for (const auto& s : j.at("stages")) c.stages.push_back(Reader::read<OptimizationSummary>(s));
    return c;
  } catch (const std::exception& e) {
    if (why) *why = e.what();
    return std::nullopt;
  }
}

}  // namespace oristudio::studio
