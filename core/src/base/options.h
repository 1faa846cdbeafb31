#pragma once
// Declared options: the single place a core options struct states what it accepts, in the style
// of a plugin's Params() (params.h; MOOSE's validParams is the model).
//
// Each options struct has a static Declared() that lists, once, every option: its key (dotted
// inside groups, e.g. "newton.max_iterations"), type, default (read from the struct's own default
// member values, never restated), admissible range or choices, doc line, and the member it reads
// and sets. From that one list come the struct's IsValid(), the workflow loader (studio/, which
// walks the keys of a YAML section through the declaration), the key reference in docs/ and the
// `settings` of summary.json. The core knows nothing of YAML: a key is only a name here.
//
//   const OptionSpecList<NewtonOptions>& NewtonOptions::Declared() {
//     static const OptionSpecList<NewtonOptions> d = [] {
//       OptionSpecList<NewtonOptions> o;
//       o.integer("max_iterations", &NewtonOptions::max_iterations, "Newton iterations per step").at_least(1);
//       return o;
//     }();
//     return d;
//   }
#include <functional>
#include <limits>
#include <stdexcept>
#include <type_traits>
#include <string>
#include <utility>
#include <vector>

#include "oristudio/params.h"

namespace oristudio {

/// What a declared option is, independently of the struct it belongs to: what messages, the
/// loader and the documentation need.
struct OptionInfo {
  /// name = the key (dotted in groups); type; default (from the struct's default values); range
  /// (lower/upper, open or closed); choices (a String option with fixed values); doc line.
  ParamSpec spec;
  bool infinity_ok = false;     ///< Real: +inf is admitted (means "no limit"); written .inf in YAML
  bool empty_ok = false;        ///< String with choices: "" is admitted too (means "none")
  std::string noun;             ///< String with choices: what a value names, e.g. "NLopt algorithm"
  std::string choices_summary;  ///< String with many choices: shown instead of listing them all
  std::string note;             ///< why the lower bound is there: appended when a value is below it
  std::string upper_note;       ///< why the upper bound is there: appended when a value is above it
  bool required = false;        ///< must be given whenever the mapping it belongs to is given
  std::string when;             ///< in words, when the option has an effect ("control: load"); "" always
  /// String option whose choices are a registry's names (asked at every check, so a name
  /// registered after the declaration was built is admitted too); empty: spec.choices.
  std::function<std::vector<std::string>()> choices_from;

  /// The admissible values of a String option with choices (none: any string).
  std::vector<std::string> choices() const { return choices_from ? choices_from() : spec.choices; }

  const std::string& key() const { return spec.name; }
  /// The admissible values in words: "[0, 60]", "(0, 1)", "[0, inf]", "one of: a, b".
  std::string range_string() const;
  /// Checks a value of the declared type against the declared range or choices; false with *why
  /// set, e.g. "value 61 is out of range [0, 60]". NaN is never admitted, +inf only with
  /// infinity_ok.
  bool admits(const ParamValue& v, std::string* why) const;
};

/// One declared option of the options struct S: its description and the member it reads and sets.
template <class S>
struct OptionSpec : OptionInfo {
  std::function<ParamValue(const S&)> get;
  std::function<void(S&, const ParamValue&)> set;  ///< takes a value of the declared type
  std::function<bool(const S&)> applies;           ///< empty: always in effect (see `when`)
};

/// Smallest relative tolerance a solve accepts: below it the roundoff of double precision
/// (machine epsilon 2.2e-16, summed over many element terms) is larger than the tolerance.
constexpr double kMinRelativeTolerance = 1e-15;
/// Largest relative tolerance a solve accepts: a converged state may miss equilibrium by the
/// tolerance times the force scale, and above 1e-3 the reported reactions could be off by more
/// than a tenth of a percent (at 1 they were 18 % off).
constexpr double kMaxRelativeTolerance = 1e-3;

/// The declaration of an options struct S: an ordered list of OptionSpec<S>, built by the calls
/// below. A field is named by a member pointer (&S::increments) or by a callable S& -> T& (for a
/// member of a member: [](S& s) -> bool& { return s.bar_areas.enabled; }).
///
/// A Boolean option whose key is also the group of other keys ("png" and "png.every") is a
/// switch: its sub-options have effect, and are checked, only when it is true; a workflow turns it
/// on by giving the group as a mapping.
template <class S>
class OptionSpecList {
 public:
  class Ref {
   public:
    Ref(OptionSpecList* list, size_t index) : list_(list), index_(index) {}
    Ref& greater_than(double v) {
      o().spec.lower = v;
      o().spec.lower_open = true;
      return *this;
    }
    Ref& at_least(double v) {
      o().spec.lower = v;
      o().spec.lower_open = false;
      return *this;
    }
    Ref& less_than(double v) {
      o().spec.upper = v;
      o().spec.upper_open = true;
      return *this;
    }
    Ref& at_most(double v) {
      o().spec.upper = v;
      o().spec.upper_open = false;
      return *this;
    }
    /// +inf is admitted as well (the default may be infinite: "no limit").
    Ref& or_infinity() {
      o().infinity_ok = true;
      return *this;
    }
    /// Choices: "" is admitted as well (none).
    Ref& or_empty() {
      o().empty_ok = true;
      return *this;
    }
    Ref& noun(std::string n, std::string summary = "") {
      o().noun = std::move(n);
      o().choices_summary = std::move(summary);
      return *this;
    }
    Ref& note(std::string n) {
      o().note = std::move(n);
      return *this;
    }
    Ref& upper_note(std::string n) {
      o().upper_note = std::move(n);
      return *this;
    }
    /// A solver's relative tolerance: in [kMinRelativeTolerance, kMaxRelativeTolerance], with
    /// the reason for each bound in the message of a value outside.
    Ref& relative_tolerance() {
      return at_least(kMinRelativeTolerance)
          .at_most(kMaxRelativeTolerance)
          .note(
              "a relative tolerance below 1e-15 is under the roundoff of double precision (machine epsilon "
              "2.2e-16) and cannot be reached")
          .upper_note(
              "a looser tolerance lets a 'converged' state miss equilibrium by that fraction of the forces "
              "(its reactions and energies would be wrong by as much)");
    }
    /// A String option's choices are what `names` returns when a value is checked.
    Ref& choices_from(std::function<std::vector<std::string>()> names) {
      o().spec.choices = names();
      o().choices_from = std::move(names);
      return *this;
    }
    Ref& required() {
      o().required = true;
      return *this;
    }
    /// The option has an effect only when `pred` holds; `words` says when (docs, settings).
    Ref& when(std::function<bool(const S&)> pred, std::string words) {
      o().applies = std::move(pred);
      o().when = std::move(words);
      return *this;
    }

   private:
    OptionSpec<S>& o() { return list_->options_[index_]; }
    OptionSpecList* list_;
    size_t index_;
  };

  template <class F>
  Ref real(const std::string& key, F field, const std::string& doc) {
    return add<double>(key, ParamType::Real, field, doc);
  }
  /// An int member: 64-bit values are read and checked against the range, which never exceeds
  /// the range of int (so a value can never wrap when it is stored).
  template <class F>
  Ref integer(const std::string& key, F field, const std::string& doc) {
    OptionSpec<S> o = make(key, ParamType::Integer, doc);
    o.spec.lower = std::numeric_limits<int>::min();
    o.spec.upper = std::numeric_limits<int>::max();
    o.get = [field](const S& s) { return ParamValue(static_cast<long>(std::invoke(field, const_cast<S&>(s)))); };
    o.set = [field](S& s, const ParamValue& v) { std::invoke(field, s) = static_cast<int>(std::get<long>(v)); };
    return push(std::move(o));
  }
  template <class F>
  Ref boolean(const std::string& key, F field, const std::string& doc) {
    return add<bool>(key, ParamType::Boolean, field, doc);
  }
  template <class F>
  Ref string(const std::string& key, F field, const std::string& doc) {
    return add<std::string>(key, ParamType::String, field, doc);
  }
  template <class F>
  Ref real_list(const std::string& key, F field, const std::string& doc) {
    return add<std::vector<double>>(key, ParamType::RealList, field, doc);
  }
  /// A field of any type E (an enum, a bool, an int) written as one of the given names.
  template <class F, class E>
  Ref choice(const std::string& key, F field, std::vector<std::pair<std::string, E>> names, const std::string& doc) {
    OptionSpec<S> o = make(key, ParamType::String, doc);
    for (const auto& n : names) o.spec.choices.push_back(n.first);
    o.get = [field, names](const S& s) {
      const E& v = std::invoke(field, const_cast<S&>(s));
      if constexpr (std::is_same_v<E, std::string>) return ParamValue(v);  // checked against the names by admits()
      for (const auto& n : names)
        if (n.second == v) return ParamValue(n.first);
      return ParamValue(std::string("<invalid>"));  // an enum value no name stands for
    };
    o.set = [field, names](S& s, const ParamValue& v) {
      if constexpr (std::is_same_v<E, std::string>) {
        std::invoke(field, s) = std::get<std::string>(v);
        return;
      }
      for (const auto& n : names)
        if (n.first == std::get<std::string>(v)) std::invoke(field, s) = n.second;
    };
    return push(std::move(o));
  }

  /// Declares every option of `sub` again under `prefix` ("newton." or "" for a base class),
  /// read and set through `part` (a member pointer or a callable S& -> T&). With `pred`, all of
  /// them have an effect only when it holds (`words` says when).
  template <class T, class F>
  void include(const std::string& prefix, F part, const OptionSpecList<T>& sub,
               std::function<bool(const S&)> pred = nullptr, const std::string& words = "") {
    for (const auto& so : sub.options()) {
      if (find(prefix + so.spec.name)) throw std::logic_error("option '" + prefix + so.spec.name + "' declared twice");
      OptionSpec<S> o;
      static_cast<OptionInfo&>(o) = so;
      o.spec.name = prefix + so.spec.name;
      const auto g = so.get;
      const auto st = so.set;
      o.get = [part, g](const S& s) { return g(std::invoke(part, const_cast<S&>(s))); };
      o.set = [part, st](S& s, const ParamValue& v) { st(std::invoke(part, s), v); };
      const auto sa = so.applies;
      if (pred && sa)
        o.applies = [part, pred, sa](const S& s) { return pred(s) && sa(std::invoke(part, const_cast<S&>(s))); };
      else if (sa)
        o.applies = [part, sa](const S& s) { return sa(std::invoke(part, const_cast<S&>(s))); };
      else
        o.applies = pred;
      if (!words.empty()) o.when = so.when.empty() ? words : words + ", " + so.when;
      o.spec.default_value = o.get(S{});
      push(std::move(o));
    }
  }

  const std::vector<OptionSpec<S>>& options() const { return options_; }
  const OptionSpec<S>* find(const std::string& key) const {
    for (const auto& o : options_)
      if (o.spec.name == key) return &o;
    return nullptr;
  }

  /// The switch `o` belongs to and that is off in s, or nullptr: `o` is then in its group.
  const OptionSpec<S>* off_switch(const S& s, const OptionSpec<S>& o) const {
    for (auto dot = o.spec.name.find('.'); dot != std::string::npos; dot = o.spec.name.find('.', dot + 1)) {
      const OptionSpec<S>* sw = find(o.spec.name.substr(0, dot));
      if (sw && sw->spec.type == ParamType::Boolean && !std::get<bool>(sw->get(s))) return sw;
    }
    return nullptr;
  }
  /// True when `o` has an effect in s: every switch above it is on and its condition holds.
  bool in_force(const S& s, const OptionSpec<S>& o) const { return !off_switch(s, o) && (!o.applies || o.applies(s)); }
  /// Checks every option of s against its declaration (options under a switch that is off are
  /// not checked); false with "key: why" in *error.
  bool check(const S& s, std::string* error) const {
    for (const auto& o : options_) {
      if (off_switch(s, o)) continue;
      std::string why;
      if (!o.admits(o.get(s), &why)) {
        if (error) *error = o.spec.name + ": " + why;
        return false;
      }
    }
    return true;
  }

 private:
  OptionSpec<S> make(const std::string& key, ParamType type, const std::string& doc) const {
    if (find(key)) throw std::logic_error("option '" + key + "' declared twice");
    OptionSpec<S> o;
    o.spec.name = key;
    o.spec.type = type;
    o.spec.doc = doc;
    return o;
  }
  template <class T, class F>
  Ref add(const std::string& key, ParamType type, F field, const std::string& doc) {
    OptionSpec<S> o = make(key, type, doc);
    o.get = [field](const S& s) { return ParamValue(T(std::invoke(field, const_cast<S&>(s)))); };
    o.set = [field](S& s, const ParamValue& v) { std::invoke(field, s) = std::get<T>(v); };
    return push(std::move(o));
  }
  Ref push(OptionSpec<S> o) {
    if (!o.spec.default_value) o.spec.default_value = o.get(S{});
    options_.push_back(std::move(o));
    return Ref(this, options_.size() - 1);
  }
  std::vector<OptionSpec<S>> options_;
};

}  // namespace oristudio
