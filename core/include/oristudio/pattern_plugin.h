#pragma once
// The pattern plugin kind: a generator of a Pattern (pattern.h) from its declared parameters.
//
//   class OneCrease : public oristudio::PatternGenerator {
//    public:
//     static oristudio::ParamSpecList Params();         // declared once
//     explicit OneCrease(const oristudio::ParamSet& p);
//     oristudio::Pattern generate() const override;
//   };
//   ORISTUDIO_REGISTER_PATTERN(OneCrease, "one-crease", "The paper's Section 2 truss.");
//
// A plugin library is built with the CMake function oristudio_add_plugin(<name> SOURCES ...),
// which names it ori-<name>.so and adds the entry point the loader calls (docs/plugins.md).
#include <memory>
#include <string>
#include <vector>

#include "oristudio/pattern.h"
#include "oristudio/plugin_registration.h"

namespace oristudio {

/// A pattern generator, constructed from its validated parameters.
class PatternGenerator {
 public:
  virtual ~PatternGenerator() = default;
  virtual Pattern generate() const = 0;
  /// Optional: exact d(nodes)/d(parameter) for the named real parameters. Return false if not
  /// provided; the core then differentiates generate() numerically and says so.
  virtual bool jacobian(const std::vector<std::string>& params, PatternJacobian* out) const {
    (void)params;
    (void)out;
    return false;
  }
};

/// The factory the registry stores for a pattern generator (PluginEntry::factory).
using PatternFactory = std::unique_ptr<PatternGenerator> (*)(const ParamSet&);

}  // namespace oristudio

/// Registers a pattern generator class (needs static Params() and a ParamSet constructor).
#define ORISTUDIO_REGISTER_PATTERN(CLASS, NAME, DOC) ORISTUDIO_REGISTER_(Pattern, PatternGenerator, CLASS, NAME, DOC)
