#pragma once
// A scene: a pattern with its parameters, materials, supports and loads, resolved through the
// plugin loader into a Model and BoundaryConditions. The studio fills a SceneDescription from
// a workflow; the optimizer rebuilds the scene for each design.
#include <Eigen/Dense>
#include <array>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "oristudio/boundary.h"
#include "model/model.h"
#include "model/model_builder.h"
#include "oristudio/params.h"
#include "oristudio/pattern.h"
#include "oristudio/plugin_loader.h"

namespace oristudio {

/// Selects nodes of a pattern.
struct NodeSelector {
  /// Boundary: the nodes on edges of one face only; Interior: all the other nodes.
  enum class Kind { Ids, Set, All, Boundary, Interior, Nearest, Below, Above };
  Kind kind = Kind::Ids;
  std::vector<int> ids;                             ///< Ids
  std::string set;                                  ///< Set: a pattern node set name
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  ///< Nearest
  int axis = 2;                                     ///< Below/Above: 0=x, 1=y, 2=z
  double value = 0;                                 ///< Below/Above threshold (inclusive, with 1e-9 slack)
  std::string where;                                ///< "file:line:col: key.path" for messages
};

/// Resolves a selector against a pattern. Throws std::invalid_argument (with `where`) when it
/// selects nothing or names an unknown set / out-of-range id.
std::vector<int> select_nodes(const Pattern& pattern, const NodeSelector& sel);

struct SupportSpec {
  NodeSelector nodes;
  std::vector<int> components;  ///< 0=x, 1=y, 2=z; -1 = every component of the model
};

struct DisplacementSpec {
  NodeSelector nodes;
  /// Final displacement per component; NaN = not imposed.
  std::array<double, 3> value{{std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN(),
                               std::numeric_limits<double>::quiet_NaN()}};
};

struct LoadSpec {
  NodeSelector nodes;
  std::array<double, 3> force{{0, 0, 0}};
};

struct MaterialSpec {
  std::string family;
  std::string law;
  ParamSet params;
  std::string where;
};

struct SceneDescription {
  std::string pattern;
  ParamSet pattern_params;
  std::string pattern_where;
  std::vector<MaterialSpec> materials;
  ModelOptions model_options;
  std::vector<SupportSpec> supports;
  std::vector<DisplacementSpec> displacements;
  std::vector<LoadSpec> loads;
  /// A geometric imperfection: #nodes x dim offsets added to the pattern's node coordinates each
  /// time the pattern is generated (before design coordinates are assigned, which replace a
  /// coordinate). Empty: none. A pattern with another number of nodes is an error.
  Eigen::MatrixXd node_offsets;
};

/// An undeformed node coordinate set by a design: pattern node `node`, component 0/1/2.
struct CoordinateAssignment {
  int node = 0;
  int component = 0;
  double value = 0;
};

/// One built instance of a scene.
struct SceneInstance {
  Pattern pattern;
  Model model;
  BoundaryConditions bc;
};

/// Builds scenes through the plugin loader; caches the law instances across designs.
class SceneBuilder {
 public:
  SceneBuilder(PluginLoader& loader, SceneDescription description);
  /// Builds with the description's pattern parameters, overridden by `overrides`
  /// (name -> value, real parameters). Throws std::invalid_argument / PluginError.
  SceneInstance build(const std::map<std::string, double>& overrides = {},
                      const std::vector<CoordinateAssignment>& coordinates = {}) const;
  /// The pattern alone (parameters and coordinates applied), without building the model.
  Pattern pattern(const std::map<std::string, double>& overrides = {},
                  const std::vector<CoordinateAssignment>& coordinates = {}) const;
  /// d(X0)/d(p) for the named real pattern parameters at `overrides`: #dofs x #params.
  /// Uses the plugin's exact jacobian() when provided, else central differences of generate()
  /// (and sets *numerical = true).
  Eigen::MatrixXd node_jacobian(const std::map<std::string, double>& overrides, const std::vector<std::string>& params,
                                bool* numerical) const;
  const SceneDescription& description() const { return desc_; }
  /// Replaces a material family's law parameters (staged continuation).
  void set_material_param(const std::string& family, const std::string& name, double value);
  /// Current value of a material family's real law parameter (after defaults).
  double material_param(const std::string& family, const std::string& name) const;

 private:
  Pattern generate(const std::map<std::string, double>& overrides) const;
  PluginLoader& loader_;
  SceneDescription desc_;
  std::map<std::string, FamilyLaw> laws_;
  void make_laws();
};

}  // namespace oristudio
