#pragma once
// Internal to the core: element factors calibrated from the sheet's material and geometry
// (model_builder.h: Merlin2Calibration), with their derivatives in the undeformed coordinates.
#include <map>
#include <utility>
#include <vector>

#include "oristudio/model.h"
#include "oristudio/model_builder.h"

namespace oristudio::detail {

using EdgeKey = std::pair<int, int>;
inline EdgeKey edge_key(int a, int b) { return a < b ? EdgeKey(a, b) : EdgeKey(b, a); }

/// One calibrated quantity (an area or a stiffness per unit length), its derivative in the
/// triangulation's coordinates (dof = node * 3 + component) at a fixed length scale, and its
/// derivative in the length scale.
struct CalibratedValue {
  double value = 0;
  FactorGradient d;
  double d_scale = 0;
};

struct Merlin2Values {
  std::map<EdgeKey, CalibratedValue> bar_area;  ///< per bar (node pair)
  std::map<EdgeKey, CalibratedValue> hinge_k;   ///< per hinge axis: fold or bend k per unit length
  double length_scale = 0;                      ///< Ls as used
  FactorGradient length_scale_dX0;              ///< dLs/dX0 when Ls defaults to 2 mean(L_F)
};

/// MERLIN2's 'auto' values for a triangulation made with N5B8 and PanelCentre::ShorterDiagonal
/// (Merlin2Calibration in model_builder.h). `faces` are the pattern's faces (the triangulation's
/// face_centre refers to them). Throws std::invalid_argument naming the face for a panel with
/// more than four vertices.
Merlin2Values merlin2_calibration(const Triangulation& tri, const std::vector<std::vector<int>>& faces,
                                  const std::vector<HingeSpec>& fold_hinges, const Merlin2Calibration& cal);

}  // namespace oristudio::detail
