#include "base/options.h"

#include <cmath>

#include "base/text.h"

namespace oristudio {

namespace {

std::string num(double v) { return to_string(ParamValue(v)); }

bool infinite_ok(const OptionInfo& o, double x) { return o.infinity_ok && x > 0 && std::isinf(o.spec.upper); }

// A real or integer value against the bounds.
bool in_range(const OptionInfo& o, double x, const std::string& shown, std::string* why) {
  auto fail = [&](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  if (std::isnan(x)) return fail("value " + shown + " is not a number (NaN is not accepted)");
  if (std::isinf(x) && !infinite_ok(o, x))
    return fail("value " + shown + " is infinite: only finite numbers are accepted" +
                (o.range_string().empty() ? std::string() : " (range " + o.range_string() + ")"));
  if (std::isinf(x)) return true;
  const ParamSpec& s = o.spec;
  const bool above_lower = s.lower_open ? x > s.lower : x >= s.lower;
  const bool ok = above_lower && (s.upper_open ? x < s.upper : x <= s.upper);
  // A note says why its bound is there: a value beyond that bound is told.
  const std::string& note = above_lower ? o.upper_note : o.note;
  if (!ok) return fail("value " + shown + " is out of range " + o.range_string() + (note.empty() ? "" : ": " + note));
  return true;
}

}  // namespace

std::string OptionInfo::range_string() const {
  const ParamSpec& s = spec;
  const std::vector<std::string> names = choices();
  if (!names.empty()) {
    if (!choices_summary.empty()) return choices_summary;
    std::string r = "one of: ";
    for (size_t k = 0; k < names.size(); ++k) r += (k ? ", " : "") + names[k];
    return r + (empty_ok ? " (or empty)" : "");
  }
  if (s.type != ParamType::Real && s.type != ParamType::Integer && s.type != ParamType::RealList) return "";
  if (std::isinf(s.lower) && std::isinf(s.upper) && !infinity_ok) return "";
  // An infinite end is never attained, unless +inf is admitted ("no limit").
  const bool lo = s.lower_open || std::isinf(s.lower);
  const bool hi = (s.upper_open || std::isinf(s.upper)) && !(infinity_ok && std::isinf(s.upper));
  return std::string(lo ? "(" : "[") + num(s.lower) + ", " + num(s.upper) + (hi ? ")" : "]");
}

bool OptionInfo::admits(const ParamValue& v, std::string* why) const {
  auto fail = [&](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  switch (spec.type) {
    case ParamType::Real: {
      if (auto d = std::get_if<double>(&v)) return in_range(*this, *d, num(*d), why);
      if (auto i = std::get_if<long>(&v)) return in_range(*this, static_cast<double>(*i), std::to_string(*i), why);
      return fail("expected a real number");
    }
    case ParamType::Integer: {
      auto i = std::get_if<long>(&v);
      if (!i) return fail("expected an integer");
      return in_range(*this, static_cast<double>(*i), std::to_string(*i), why);
    }
    case ParamType::Boolean:
      return std::holds_alternative<bool>(v) ? true : fail("expected true or false");
    case ParamType::String: {
      auto s = std::get_if<std::string>(&v);
      if (!s) return fail("expected a string");
      const std::vector<std::string> names = choices();
      if (names.empty() || (empty_ok && s->empty())) return true;
      for (const auto& c : names)
        if (c == *s) return true;
      return fail("unknown " + (noun.empty() ? std::string("value") : noun) + " '" + *s + "'" +
                  did_you_mean(*s, names) + "; expected " + range_string());
    }
    case ParamType::RealList: {
      auto l = std::get_if<std::vector<double>>(&v);
      if (!l) return fail("expected a list of real numbers");
      for (size_t k = 0; k < l->size(); ++k) {
        std::string w;
        if (!in_range(*this, (*l)[k], num((*l)[k]), &w)) return fail("element " + std::to_string(k) + ": " + w);
      }
      return true;
    }
  }
  return false;
}

}  // namespace oristudio
