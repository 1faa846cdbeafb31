#include "common/pattern_report.h"

#include <cmath>
#include <sstream>

namespace oristudio::studio {

namespace {

nlohmann::json number(double v) {
  if (std::isfinite(v) && v == std::floor(v) && std::abs(v) < 9e15) return static_cast<long long>(v);
  return v;
}

std::string show(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

}  // namespace

nlohmann::json pattern_report_json(const PatternReport& report) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [name, value] : report.figures) {
    nlohmann::json* at = &j;
    std::string rest = name;
    for (size_t dot; (dot = rest.find('.')) != std::string::npos; rest = rest.substr(dot + 1)) {
      nlohmann::json& next = (*at)[rest.substr(0, dot)];
      if (!next.is_object()) next = nlohmann::json::object();
      at = &next;
    }
    (*at)[rest] = number(value);
  }
  return j;
}

std::string pattern_report_text(const PatternReport& report) {
  std::string out, group;
  for (const auto& [name, value] : report.figures) {
    const size_t dot = name.find('.');
    const std::string g = dot == std::string::npos ? "" : name.substr(0, dot);
    const std::string leaf = dot == std::string::npos ? name : name.substr(dot + 1);
    if (g.empty() || g != group)
      out += (out.empty() ? "" : ", ") + (g.empty() ? leaf : g + " " + leaf);
    else
      out += " " + leaf;
    out += " " + show(value);
    group = g;
  }
  return out;
}

}  // namespace oristudio::studio
