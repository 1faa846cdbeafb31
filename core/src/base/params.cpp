#include "oristudio/params.h"

#include <sstream>
#include <stdexcept>

namespace oristudio {

const char* to_string(ParamType t) {
  switch (t) {
    case ParamType::Real:
      return "real";
    case ParamType::Integer:
      return "integer";
    case ParamType::Boolean:
      return "boolean";
    case ParamType::String:
      return "string";
    case ParamType::RealList:
      return "list of reals";
  }
  return "?";
}

static std::string num(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  std::ostringstream s;
  s.precision(12);
  s << v;
  return s.str();
}

std::string to_string(const ParamValue& v) {
  if (auto d = std::get_if<double>(&v)) return num(*d);
  if (auto i = std::get_if<long>(&v)) return std::to_string(*i);
  if (auto b = std::get_if<bool>(&v)) return *b ? "true" : "false";
  if (auto s = std::get_if<std::string>(&v)) return "\"" + *s + "\"";
  const auto& l = std::get<std::vector<double>>(v);
  std::string out = "[";
  for (size_t k = 0; k < l.size(); ++k) out += (k ? ", " : "") + num(l[k]);
  return out + "]";
}

std::string ParamSpec::range_string() const {
  if (!choices.empty()) {
    std::string s = "one of: ";
    for (size_t k = 0; k < choices.size(); ++k) s += (k ? ", " : "") + choices[k];
    return s;
  }
  if (type != ParamType::Real && type != ParamType::Integer && type != ParamType::RealList) return "";
  if (std::isinf(lower) && std::isinf(upper)) return "";
  // An infinite end is never attained: always an open bracket.
  const bool lo = lower_open || std::isinf(lower), hi = upper_open || std::isinf(upper);
  return std::string(lo ? "(" : "[") + num(lower) + ", " + num(upper) + (hi ? ")" : "]");
}

static bool in_range(const ParamSpec& s, double x, std::string* why) {
  bool ok = std::isfinite(x);
  if (ok) ok = s.lower_open ? x > s.lower : x >= s.lower;
  if (ok) ok = s.upper_open ? x < s.upper : x <= s.upper;
  if (!ok && why) {
    *why = "value " + num(x) + " is out of range " + s.range_string();
    if (!std::isfinite(x)) *why = "value " + num(x) + " is not finite";
  }
  return ok;
}

bool ParamSpec::admits(const ParamValue& v, std::string* why) const {
  switch (type) {
    case ParamType::Real: {
      double x;
      if (auto d = std::get_if<double>(&v))
        x = *d;
      else if (auto i = std::get_if<long>(&v))
        x = static_cast<double>(*i);
      else {
        if (why) *why = "expected a real number";
        return false;
      }
      return in_range(*this, x, why);
    }
    case ParamType::Integer: {
      auto i = std::get_if<long>(&v);
      if (!i) {
        if (why) *why = "expected an integer";
        return false;
      }
      return in_range(*this, static_cast<double>(*i), why);
    }
    case ParamType::Boolean:
      if (!std::holds_alternative<bool>(v)) {
        if (why) *why = "expected true or false";
        return false;
      }
      return true;
    case ParamType::String: {
      auto s = std::get_if<std::string>(&v);
      if (!s) {
        if (why) *why = "expected a string";
        return false;
      }
      if (!choices.empty()) {
        for (const auto& c : choices)
          if (c == *s) return true;
        if (why) *why = "\"" + *s + "\" is not " + range_string();
        return false;
      }
      return true;
    }
    case ParamType::RealList: {
      auto l = std::get_if<std::vector<double>>(&v);
      if (!l) {
        if (why) *why = "expected a list of real numbers";
        return false;
      }
      for (double x : *l)
        if (!in_range(*this, x, why)) return false;
      return true;
    }
  }
  return false;
}

ParamSpecList::Ref ParamSpecList::add(ParamSpec s) {
  for (auto& e : specs_)
    if (e.name == s.name) throw std::logic_error("parameter '" + s.name + "' declared twice");
  specs_.push_back(std::move(s));
  return Ref(&specs_.back());
}

// One declaration: the builders below differ only in the type and the default's C++ type.
static ParamSpec declared(const std::string& n, ParamType t, std::optional<ParamValue> d, const std::string& doc) {
  ParamSpec s;
  s.name = n;
  s.type = t;
  s.doc = doc;
  s.default_value = std::move(d);
  return s;
}

ParamSpecList::Ref ParamSpecList::real(const std::string& n, std::optional<double> d, const std::string& doc) {
  return add(declared(n, ParamType::Real, d, doc));
}
ParamSpecList::Ref ParamSpecList::integer(const std::string& n, std::optional<long> d, const std::string& doc) {
  return add(declared(n, ParamType::Integer, d, doc));
}
ParamSpecList::Ref ParamSpecList::boolean(const std::string& n, std::optional<bool> d, const std::string& doc) {
  return add(declared(n, ParamType::Boolean, d, doc));
}
ParamSpecList::Ref ParamSpecList::string(const std::string& n, std::optional<std::string> d, const std::string& doc) {
  return add(declared(n, ParamType::String, std::move(d), doc));
}
ParamSpecList::Ref ParamSpecList::real_list(const std::string& n, std::optional<std::vector<double>> d,
                                            const std::string& doc) {
  return add(declared(n, ParamType::RealList, std::move(d), doc));
}

const ParamSpec* ParamSpecList::find(const std::string& name) const {
  for (const auto& s : specs_)
    if (s.name == name) return &s;
  return nullptr;
}

static const ParamValue& lookup(const std::map<std::string, ParamValue>& m, const std::string& n) {
  auto it = m.find(n);
  if (it == m.end()) throw std::out_of_range("parameter '" + n + "' is not set");
  return it->second;
}

double ParamSet::real(const std::string& n) const {
  const auto& v = lookup(values_, n);
  if (auto d = std::get_if<double>(&v)) return *d;
  if (auto i = std::get_if<long>(&v)) return static_cast<double>(*i);
  throw std::invalid_argument("parameter '" + n + "' is not a real number");
}
// The value of `n` if it holds a T, else invalid_argument saying it is not `what`.
template <class T>
static const T& typed(const std::map<std::string, ParamValue>& m, const std::string& n, const char* what) {
  if (auto x = std::get_if<T>(&lookup(m, n))) return *x;
  throw std::invalid_argument("parameter '" + n + "' is not " + what);
}

long ParamSet::integer(const std::string& n) const { return typed<long>(values_, n, "an integer"); }
bool ParamSet::boolean(const std::string& n) const { return typed<bool>(values_, n, "a boolean"); }
const std::string& ParamSet::string(const std::string& n) const { return typed<std::string>(values_, n, "a string"); }
const std::vector<double>& ParamSet::real_list(const std::string& n) const {
  return typed<std::vector<double>>(values_, n, "a list of reals");
}

bool ParamSet::complete(const ParamSpecList& specs, std::string* error) {
  for (const auto& kv : values_) {
    if (!specs.find(kv.first)) {
      if (error) *error = "unknown parameter '" + kv.first + "'";
      return false;
    }
  }
  for (const auto& s : specs.specs()) {
    auto it = values_.find(s.name);
    if (it == values_.end()) {
      if (s.required()) {
        if (error) *error = "missing required parameter '" + s.name + "'";
        return false;
      }
      values_[s.name] = *s.default_value;
      continue;
    }
    // Integers are admitted where reals are declared; store them as reals.
    if (s.type == ParamType::Real)
      if (auto i = std::get_if<long>(&it->second)) it->second = static_cast<double>(*i);
    std::string why;
    if (!s.admits(it->second, &why)) {
      if (error) *error = "parameter '" + s.name + "': " + why;
      return false;
    }
  }
  return true;
}

}  // namespace oristudio
