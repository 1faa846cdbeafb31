#pragma once
// The objective plugin kind: a scalar J of the solved path and its partial derivatives
// (objective.h), read through an ObjectiveContext (objective_context.h).
//
//   class StoredEnergy : public oristudio::Objective {
//    public:
//     static oristudio::ParamSpecList Params();
//     explicit StoredEnergy(const oristudio::ParamSet& p);
//     oristudio::ObjectiveValue evaluate(const oristudio::ObjectiveContext& ctx, bool with_gradient) const override;
//   };
//   ORISTUDIO_REGISTER_OBJECTIVE(StoredEnergy, "stored-energy", "Energy at the end of the path.");
#include <memory>

#include "oristudio/objective.h"
#include "oristudio/plugin_registration.h"

namespace oristudio {

/// The factory the registry stores for an objective (PluginEntry::factory).
using ObjectiveFactory = std::unique_ptr<Objective> (*)(const ParamSet&);

}  // namespace oristudio

/// Registers an objective class (needs static Params() and a ParamSet constructor).
#define ORISTUDIO_REGISTER_OBJECTIVE(CLASS, NAME, DOC) ORISTUDIO_REGISTER_(Objective, Objective, CLASS, NAME, DOC)
