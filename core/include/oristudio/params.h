#pragma once
// Declared parameters: the single place a plugin states what it accepts.
//
// A plugin declares its parameters once (name, type, default, bounds, doc line) in a static
// `Params()` function. That declaration drives workflow validation (studio/), error messages
// and the `oristudio plugins` listing, so no parameter is described twice.
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace oristudio {

enum class ParamType { Real, Integer, Boolean, String, RealList };

/// Name of a ParamType as shown to users ("real", "integer", ...).
const char* to_string(ParamType t);

using ParamValue = std::variant<double, long, bool, std::string, std::vector<double>>;

/// One declared parameter.
struct ParamSpec {
  std::string name;
  ParamType type = ParamType::Real;
  std::optional<ParamValue> default_value;  ///< empty: the parameter is required
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
  bool lower_open = false;           ///< true: value must be > lower (else >=)
  bool upper_open = false;           ///< true: value must be < upper (else <=)
  std::vector<std::string> choices;  ///< for String: allowed values (empty: any)
  /// For String: the value is a file path; a workflow gives it relative to the workflow file.
  bool is_path = false;
  std::string doc;

  bool required() const { return !default_value.has_value(); }
  /// Human description of the admissible range, e.g. "(0, inf)" or "one of: a, b".
  std::string range_string() const;
  /// Checks a value of the right type against bounds/choices. Returns false and sets *why.
  bool admits(const ParamValue& v, std::string* why) const;
};

/// Builder used inside a plugin's static Params():
///   ParamSpecList p;
///   p.real("l0", 2.0, "half span of the truss").greater_than(0);
///   p.real("h0", 1.0, "height of the middle joint").greater_than(0);
///   return p;
class ParamSpecList {
 public:
  class Ref {
   public:
    explicit Ref(ParamSpec* s) : s_(s) {}
    Ref& greater_than(double v) {
      s_->lower = v;
      s_->lower_open = true;
      return *this;
    }
    Ref& at_least(double v) {
      s_->lower = v;
      s_->lower_open = false;
      return *this;
    }
    Ref& less_than(double v) {
      s_->upper = v;
      s_->upper_open = true;
      return *this;
    }
    Ref& at_most(double v) {
      s_->upper = v;
      s_->upper_open = false;
      return *this;
    }
    Ref& choices(std::vector<std::string> c) {
      s_->choices = std::move(c);
      return *this;
    }
    /// A file path: relative values in a workflow are taken relative to the workflow file.
    Ref& path() {
      s_->is_path = true;
      return *this;
    }

   private:
    ParamSpec* s_;
  };
  Ref real(const std::string& name, std::optional<double> def, const std::string& doc);
  Ref integer(const std::string& name, std::optional<long> def, const std::string& doc);
  Ref boolean(const std::string& name, std::optional<bool> def, const std::string& doc);
  Ref string(const std::string& name, std::optional<std::string> def, const std::string& doc);
  Ref real_list(const std::string& name, std::optional<std::vector<double>> def, const std::string& doc);

  const std::vector<ParamSpec>& specs() const { return specs_; }
  const ParamSpec* find(const std::string& name) const;

 private:
  Ref add(ParamSpec s);
  std::vector<ParamSpec> specs_;
};

/// Values of declared parameters, after validation and defaults.
class ParamSet {
 public:
  ParamSet() = default;
  void set(const std::string& name, ParamValue v) { values_[name] = std::move(v); }
  bool has(const std::string& name) const { return values_.count(name) != 0; }
  double real(const std::string& name) const;  ///< Real (or Integer, widened)
  long integer(const std::string& name) const;
  bool boolean(const std::string& name) const;
  const std::string& string(const std::string& name) const;
  const std::vector<double>& real_list(const std::string& name) const;
  const std::map<std::string, ParamValue>& values() const { return values_; }

  /// Fills unset parameters with their defaults and checks every value against `specs`.
  /// Returns false with a message naming the first offending parameter.
  bool complete(const ParamSpecList& specs, std::string* error);

 private:
  std::map<std::string, ParamValue> values_;
};

/// Renders a value for messages and docs.
std::string to_string(const ParamValue& v);

}  // namespace oristudio
