#pragma once
// MERLIN2's 'auto' material model (PrepareData.m with MaterCalib = 'auto', MERLIN2 v1.1) as a
// SheetCalibrator (model/model_builder.h): MERLIN2 compatibility,
// chosen by `model: {calibration: merlin2-auto, ...}` (studio/workflow/calibration.h, docs/merlin.md).
// With the plate modulus G = E t^3 / (12 (1 - nu^2)):
//  * bar areas (Filipov et al., IJSS 2017, as MERLIN2 applies them): a quad with edges 1..4 (in
//    face order, edge k from vertex k to k+1), W = (L1 + L3)/2, H = (L2 + L4)/2, gives edges 1
//    and 3 t |H^2 - nu W^2| / (2 H (1 - nu^2)), edges 2 and 4 t |W^2 - nu H^2| / (2 W (1 - nu^2))
//    and each spoke t nu (H^2 + W^2)^(3/2) / (2 H W (1 - nu^2)); a triangle gives each edge
//    2 t S / (perimeter (1 - nu)), S its area. An edge of two panels sums both. The absolute
//    values mean no panel is refused;
//  * fold hinges, k per unit length = [1 / (1/Kl + 1/Km)] / L_F, Kl = G / Ls,
//    Km = 0.55 G (L_F / t)^(1/3), L_F the fold length and Ls `length_scale` used as a length
//    (MERLIN2's LScaleFactor; its comment calls it a ratio, its code does not multiply by L_F),
//    by default 2 mean(L_F) over the folds;
//  * bending hinges (one per spoke), k per unit length = G (D / t)^(1/3) / D, D the panel's full
//    diagonal through the centre node (the spoke and its opposite spoke).
// MERLIN2 pairs values with elements in sorted node-id order (MATLAB's intersect): the bending
// stiffness computed for a quad's k-th corner goes to the spoke of its k-th smallest corner id,
// and in a quad whose four edges all fold the area computed for its k-th edge goes to the edge
// with the k-th smallest node pair. `merlin2_order` reproduces that (the shared unit-cell run
// differs by 5 % without it); false pairs each value with its own element.
// Every value is differentiated in the undeformed coordinates (shape design).
#include <string>

#include "model/model_builder.h"

namespace oristudio {

struct Merlin2AutoOptions {
  double E = 0;               ///< ModElastic
  double nu = 0.33;           ///< Poisson (MERLIN2's default)
  double thickness = 0;       ///< Thickness
  double length_scale = 0;    ///< LScaleFactor, a length; 0: 2 mean(L_F), MERLIN2's default
  bool merlin2_order = true;  ///< pair values with elements as MERLIN2 does (above)
  bool IsValid(std::string* error) const;
};

class Merlin2Auto : public SheetCalibrator {
 public:
  /// Throws std::invalid_argument when !options.IsValid().
  explicit Merlin2Auto(const Merlin2AutoOptions& options);
  std::string name() const override { return "merlin2-auto"; }
  /// Needs N5B8 panels with MERLIN2's centre nodes (PanelCentre::ShorterDiagonal).
  bool check(const ModelOptions& options, std::string* error) const override;
  /// Throws std::invalid_argument naming a face with more than four vertices (MERLIN2 places the
  /// centre of a larger polygon by an optimisation, FindOptCenter, not reproduced here).
  SheetCalibration calibrate(const Triangulation& tri, const std::vector<std::vector<int>>& faces) const override;

 private:
  Merlin2AutoOptions o_;
};

}  // namespace oristudio
