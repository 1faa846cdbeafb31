#pragma once
// The law plugin kinds: the energy of a bar (BarLaw) or of a rotational spring (SpringLaw) as a
// function of its deformation measure (law.h), from the law's declared parameters.
//
//   class LinearBar : public oristudio::BarLaw {
//    public:
//     static oristudio::ParamSpecList Params();
//     explicit LinearBar(const oristudio::ParamSet& p);
//     oristudio::BarLawEval evaluate(double l, double L) const override;
//   };
//   ORISTUDIO_REGISTER_BAR_LAW(LinearBar, "linear-bar", "Linear bar: U = 1/2 k (l - L)^2.");
#include <memory>

#include "oristudio/law.h"
#include "oristudio/plugin_registration.h"

namespace oristudio {

/// The factories the registry stores for laws (PluginEntry::factory).
using BarLawFactory = std::unique_ptr<BarLaw> (*)(const ParamSet&);
using SpringLawFactory = std::unique_ptr<SpringLaw> (*)(const ParamSet&);

}  // namespace oristudio

/// Registers a bar law / a rotational spring law class (static Params(), ParamSet constructor).
#define ORISTUDIO_REGISTER_BAR_LAW(CLASS, NAME, DOC) ORISTUDIO_REGISTER_(BarLaw, BarLaw, CLASS, NAME, DOC)
#define ORISTUDIO_REGISTER_SPRING_LAW(CLASS, NAME, DOC) ORISTUDIO_REGISTER_(SpringLaw, SpringLaw, CLASS, NAME, DOC)
