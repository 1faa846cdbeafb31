#include "workflow/yaml_reader.h"

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <regex>
#include <sstream>

#include "base/text.h"

#include "workflow/workflow.h"

namespace oristudio::studio {

namespace {

const char* type_words(ParamType t) {
  switch (t) {
    case ParamType::Real:
      return "a real number";
    case ParamType::Integer:
      return "an integer";
    case ParamType::Boolean:
      return "true or false";
    case ParamType::String:
      return "a string";
    case ParamType::RealList:
      return "a list of real numbers, e.g. [1, 2, 3]";
  }
  return "a value";
}

// A YAML 1.2 (core schema) float, or .inf / .nan in their spellings.
bool parse_real(const std::string& s, double* x, std::string* why) {
  static const std::regex number("[-+]?(\\.[0-9]+|[0-9]+(\\.[0-9]*)?)([eE][-+]?[0-9]+)?");
  static const std::regex inf("[-+]?\\.(inf|Inf|INF)"), nan("\\.(nan|NaN|NAN)");
  if (std::regex_match(s, inf)) {
    *x = s[0] == '-' ? -INFINITY : INFINITY;
    return true;
  }
  if (std::regex_match(s, nan)) {
    *x = NAN;
    return true;
  }
  if (!std::regex_match(s, number)) return false;
  errno = 0;
  *x = std::strtod(s.c_str(), nullptr);
  if (errno == ERANGE && std::isinf(*x)) {  // (an underflow is read as the nearest double, maybe 0)
    *why = "value " + s + " is beyond the largest double (1.8e308)";
    return false;
  }
  return true;
}

bool parse_integer(const std::string& s, long* x, std::string* why) {
  static const std::regex integer("[-+]?[0-9]+");
  if (!std::regex_match(s, integer)) return false;
  errno = 0;
  *x = std::strtol(s.c_str(), nullptr, 10);
  if (errno == ERANGE) {
    *why = "value " + s + " does not fit a 64-bit integer";
    return false;
  }
  return true;
}

std::optional<bool> parse_boolean(const std::string& s) {
  for (const char* t : {"true", "True", "TRUE", "yes", "on"})
    if (s == t) return true;
  for (const char* f : {"false", "False", "FALSE", "no", "off"})
    if (s == f) return false;
  return std::nullopt;
}

}  // namespace

std::string Reader::where(const YAML::Node& n, const std::string& path) const {
  std::ostringstream s;
  s << file_;
  const YAML::Mark m = n.Mark();
  bool from_set = m.line < 0;
  for (const auto& o : overridden_) from_set = from_set || n.is(o);
  if (!from_set)
    s << ":" << m.line + 1 << ":" << m.column + 1;
  else
    s << ":(--set)";
  s << ": " << (path.empty() ? "<top>" : path);
  return s.str();
}

void Reader::mark_overridden(const YAML::Node& n) {
  overridden_.push_back(n);
  if (n.IsMap())
    for (const auto& kv : n) {
      overridden_.push_back(kv.first);
      mark_overridden(kv.second);
    }
  if (n.IsSequence())
    for (const auto& c : n) mark_overridden(c);
}

std::string Reader::relative_to_workflow(const std::string& p) const {
  if (p.empty() || p[0] == '/') return p;
  const auto slash = file_.find_last_of('/');
  return slash == std::string::npos ? p : file_.substr(0, slash) + "/" + p;
}

std::string Reader::list(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

std::string Reader::shown(const YAML::Node& n) {
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a mapping";
  if (!n.IsDefined() || n.IsNull()) return "nothing";
  return "'" + n.Scalar() + "'";
}

std::optional<std::vector<std::string>> Reader::keys(const YAML::Node& map, const std::string& path,
                                                     const std::vector<std::string>& allowed,
                                                     const std::vector<std::string>& required) {
  if (!map.IsMap()) {
    error(map, path, "expected a mapping (key: value lines), got " + shown(map));
    return std::nullopt;
  }
  std::vector<std::string> seen, good;
  for (const auto& kv : map) {
    if (!kv.first.IsScalar()) {
      error(kv.first, path, "a key must be a plain name, got " + shown(kv.first));
      continue;
    }
    const std::string k = kv.first.Scalar();
    // YAML forbids repeated keys but yaml-cpp keeps the first silently: the second would be lost.
    if (std::find(seen.begin(), seen.end(), k) != seen.end()) {
      error(kv.first, join(path, k), "duplicate key '" + k + "' (it appears earlier in the same mapping)");
      continue;
    }
    seen.push_back(k);
    if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), k) == allowed.end()) {
      error(kv.first, join(path, k),
            "unknown key '" + k + "'" + did_you_mean(k, allowed) + "; allowed: " + list(allowed));
      continue;
    }
    good.push_back(k);
  }
  for (const auto& r : required)
    if (std::find(seen.begin(), seen.end(), r) == seen.end())
      error(map, join(path, r), "missing required key '" + r + "'");
  return good;
}

bool Reader::check_keys(const YAML::Node& map, const std::string& path, const std::vector<std::string>& allowed,
                        const std::vector<std::string>& required) {
  const size_t before = errors_.size();
  return keys(map, path, allowed, required) && errors_.size() == before;
}

std::optional<ParamValue> Reader::scalar(const YAML::Node& n, const std::string& path, ParamType type,
                                         const std::string& choices) {
  const std::string expected = "expected " + (choices.empty() ? std::string(type_words(type)) : choices);
  if (!n.IsScalar()) {
    error(n, path, expected + ", got " + shown(n));
    return std::nullopt;
  }
  const std::string s = n.Scalar();
  if (type == ParamType::String) return ParamValue(s);
  if (n.Tag() == "!") {  // a quoted scalar: a string, whatever it spells
    error(n, path,
          expected + ", got the quoted string \"" + s + "\" (quotes make a string: write " + s + " without them)");
    return std::nullopt;
  }
  std::string why;
  if (type == ParamType::Real) {
    double x;
    if (parse_real(s, &x, &why)) return ParamValue(x);
  } else if (type == ParamType::Integer) {
    long x;
    if (parse_integer(s, &x, &why)) return ParamValue(x);
  } else if (auto b = parse_boolean(s)) {
    return ParamValue(*b);
  }
  error(n, path, why.empty() ? expected + ", got '" + s + "'" : why);
  return std::nullopt;
}

std::optional<ParamValue> Reader::value(const YAML::Node& n, const std::string& path, const OptionInfo& o) {
  std::optional<ParamValue> v;
  if (o.spec.type == ParamType::RealList) {
    if (!n.IsSequence()) {
      error(n, path, std::string("expected ") + type_words(o.spec.type) + ", got " + shown(n));
      return std::nullopt;
    }
    std::vector<double> l;
    for (size_t k = 0; k < n.size(); ++k) {
      auto x = scalar(n[k], path + "[" + std::to_string(k) + "]", ParamType::Real);
      if (!x) return std::nullopt;
      l.push_back(std::get<double>(*x));
    }
    v = ParamValue(l);
  } else {
    v = scalar(n, path, o.spec.type, o.choices().empty() ? "" : o.range_string());
    if (!v) return std::nullopt;
  }
  std::string why;
  if (!o.admits(*v, &why)) {
    // Say the value as it was written (".inf", "1e3"), not as it was parsed.
    if (n.IsScalar() && o.spec.type != ParamType::String) {
      const std::string parsed =
          "value " + (std::holds_alternative<long>(*v) ? std::to_string(std::get<long>(*v)) : to_string(*v));
      if (why.rfind(parsed, 0) == 0) why = "value " + n.Scalar() + why.substr(parsed.size());
    }
    error(n, path, why);
    return std::nullopt;
  }
  return v;
}

namespace {
OptionInfo info(ParamType type) {
  OptionInfo o;
  o.spec.type = type;
  return o;
}
}  // namespace

std::optional<double> Reader::real(const YAML::Node& n, const std::string& path, double lo, double hi, bool lo_open,
                                   bool hi_open) {
  OptionInfo o = info(ParamType::Real);
  o.spec.lower = lo;
  o.spec.upper = hi;
  o.spec.lower_open = lo_open;
  o.spec.upper_open = hi_open;
  auto v = value(n, path, o);
  return v ? std::optional<double>(std::get<double>(*v)) : std::nullopt;
}

std::optional<long> Reader::integer(const YAML::Node& n, const std::string& path, long lo, long hi) {
  OptionInfo o = info(ParamType::Integer);
  o.spec.lower = static_cast<double>(lo);
  o.spec.upper = static_cast<double>(hi);
  auto v = value(n, path, o);
  return v ? std::optional<long>(std::get<long>(*v)) : std::nullopt;
}

std::optional<bool> Reader::boolean(const YAML::Node& n, const std::string& path) {
  auto v = value(n, path, info(ParamType::Boolean));
  return v ? std::optional<bool>(std::get<bool>(*v)) : std::nullopt;
}

std::optional<std::string> Reader::string(const YAML::Node& n, const std::string& path) {
  auto v = value(n, path, info(ParamType::String));
  return v ? std::optional<std::string>(std::get<std::string>(*v)) : std::nullopt;
}

std::optional<std::string> Reader::choice(const YAML::Node& n, const std::string& path,
                                          const std::vector<std::string>& choices, const std::string& noun) {
  OptionInfo o = info(ParamType::String);
  o.spec.choices = choices;
  o.noun = noun;
  auto v = value(n, path, o);
  return v ? std::optional<std::string>(std::get<std::string>(*v)) : std::nullopt;
}

std::optional<int> Reader::component(const YAML::Node& n, const std::string& path) {
  const std::vector<std::string> xyz = {"x", "y", "z"};
  auto c = choice(n, path, xyz, "component");
  if (!c) return std::nullopt;
  return static_cast<int>(std::find(xyz.begin(), xyz.end(), *c) - xyz.begin());
}

std::optional<ParamSet> Reader::params(const YAML::Node& map, const std::string& path, const LoadedPlugin& lp,
                                       const std::vector<std::string>& extra_keys, const YAML::Node& at) {
  ParamSet ps;
  if (map && !map.IsNull() && !map.IsMap()) {
    error(map, path, "expected a mapping of parameters, got " + shown(map));
    return std::nullopt;
  }
  std::vector<std::string> names;
  for (const auto& s : lp.params.specs()) names.push_back(s.name);
  std::vector<std::string> all = names;
  all.insert(all.end(), extra_keys.begin(), extra_keys.end());
  const size_t before = errors_.size();
  std::vector<std::string> present;
  if (map && map.IsMap()) {
    for (const auto& kv : map)  // unknown parameters, reported with the plugin's own list
      if (kv.first.IsScalar() && std::find(all.begin(), all.end(), kv.first.Scalar()) == all.end()) {
        const std::string k = kv.first.Scalar();
        error(kv.first, join(path, k),
              "unknown parameter '" + k + "' for " + to_string(lp.entry.kind) + " '" + lp.entry.name + "'" +
                  did_you_mean(k, all) + "; it accepts: " + (names.empty() ? "no parameters" : list(names)));
      }
    present = *keys(map, path, {});
    for (const auto& k : present) {
      const ParamSpec* spec = lp.params.find(k);
      if (!spec) continue;  // an extra key, or reported above
      OptionInfo o;
      o.spec = *spec;
      std::optional<ParamValue> v = value(map[k], join(path, k), o);
      if (!v) continue;
      if (spec->is_path) *v = relative_to_workflow(std::get<std::string>(*v));
      ps.set(k, *v);
    }
  }
  for (const auto& s : lp.params.specs())
    if (s.required() && std::find(present.begin(), present.end(), s.name) == present.end())
      error(map && map.IsDefined() && map.Mark().line >= 0 ? map : at, join(path, s.name),
            "missing required parameter '" + s.name + "' of " + to_string(lp.entry.kind) + " '" + lp.entry.name +
                "' (" + s.doc + ")");
  if (errors_.size() != before) return std::nullopt;
  std::string err;
  if (!ps.complete(lp.params, &err)) {
    error(map, path, err);
    return std::nullopt;
  }
  return ps;
}

namespace {

bool is_index(const std::string& key) {
  return !key.empty() && key.size() < 10 && key.find_first_not_of("0123456789") == std::string::npos;
}

}  // namespace

std::optional<YAML::Node> apply_override(YAML::Node root, const std::string& spec, const std::string& file) {
  const auto eq = spec.find('=');
  if (eq == std::string::npos || eq == 0)
    throw WorkflowError({file + ":(--set): " + spec + ": expected key.path=value"});
  const std::string path = spec.substr(0, eq), value = spec.substr(eq + 1);
  auto bad = [&](const std::string& msg) { return WorkflowError({file + ":(--set): " + path + ": " + msg}); };
  YAML::Node v;
  try {
    v = YAML::Load(value);
  } catch (const YAML::ParserException& e) {
    throw bad("malformed YAML in '--set " + spec + "' (column " + std::to_string(e.mark.column + 1) +
              " of the value): " + e.msg +
              (value.find(':') != std::string::npos ? " (a mapping needs a space after each colon: {a: 1})" : ""));
  }
  const bool remove = !value.empty() && v.IsNull();
  std::vector<std::string> parts;
  std::stringstream ss(path);
  std::string p;
  while (std::getline(ss, p, '.')) parts.push_back(p);
  if (parts.empty() || path.back() == '.' || std::find(parts.begin(), parts.end(), "") != parts.end())
    throw bad("empty key in the path");
  // Keys of a mapping, for "did you mean" when a key to remove is not there.
  auto keys_of = [](const YAML::Node& map) {
    std::vector<std::string> k;
    for (const auto& kv : map)
      if (kv.first.IsScalar()) k.push_back(kv.first.Scalar());
    return k;
  };
  try {
    YAML::Node cur = root;
    std::string walked;  // the path up to cur
    // The last segment: set or remove cur[key] (key: a list index or a mapping key).
    auto finish = [&](const auto& key) -> std::optional<YAML::Node> {
      if (remove) {
        cur.remove(key);
        return std::nullopt;
      }
      cur[key] = v;
      return cur[key];
    };
    for (size_t k = 0; k < parts.size(); ++k) {
      const std::string& key = parts[k];
      const bool last = k + 1 == parts.size();
      if (cur.IsScalar()) throw bad("'" + walked + "' is a value, not a mapping or a list");
      if (cur.IsSequence()) {
        if (!is_index(key))
          throw bad("'" + walked + "' is a list: index it by number" +
                    (cur.size() ? " (0.." + std::to_string(cur.size() - 1) + ")" : std::string(" (it is empty)")));
        const size_t i = std::stoul(key);
        if (i >= cur.size()) throw bad("index " + key + " is out of range");
        if (last) return finish(i);
        cur.reset(YAML::Node(cur[i]));
      } else {
        if (remove && (!cur.IsMap() || !static_cast<const YAML::Node&>(cur)[key]))
          throw bad("no key '" + key + "' to remove" + (cur.IsMap() ? did_you_mean(key, keys_of(cur)) : std::string()));
        if (last) return finish(key);
        cur.reset(YAML::Node(cur[key]));
      }
      walked += (walked.empty() ? "" : ".") + key;
    }
  } catch (const YAML::Exception& e) {
    throw bad(e.msg);
  }
  return std::nullopt;  // not reached: the loop returns at the last part
}

}  // namespace oristudio::studio
