#pragma once
// A pattern plugin's report (oristudio::PatternReport: an importer's summary) for people:
// as summary.json's "import" object and as the lines `oristudio validate` prints.
#include <nlohmann/json.hpp>
#include <string>

#include <oristudio/pattern.h>

namespace oristudio::studio {

/// The figures as a JSON object; a dotted name nests ("edges.M": 4 -> {"edges": {"M": 4}}).
/// Whole numbers are written as integers. Warnings are not included (run lists them with the
/// workflow's warnings).
nlohmann::json pattern_report_json(const PatternReport& report);

/// The figures as one line, e.g. "vertices 25, edges B 8 M 4 V 4, faces 8, merged_vertices 3";
/// groups of a dotted name are written once.
std::string pattern_report_text(const PatternReport& report);

}  // namespace oristudio::studio
