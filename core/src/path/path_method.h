#pragma once
// Path methods: how an equilibrium path is driven, one registered strategy per name.
// solve_path() (solver.h) runs the method PathOptions::control names; the workflow's
// analysis.control accepts the registered names. Built in: "displacement" (prescribed
// displacements stepped, solve_displacement_path) and "load" (MGDCM on the nodal loads,
// solve_load_path). A new method is one class and one registration line:
//
//   class ArcLength : public oristudio::PathMethod {
//    public:
//     oristudio::PathResult solve(const oristudio::Model& model, const oristudio::BoundaryConditions& bc,
//                                 const oristudio::PathOptions& options) const override;
//   };
//   ORISTUDIO_REGISTER_PATH_METHOD(ArcLength, "arc-length", Displacements, "Arc length on the displacement.");
#include <memory>
#include <string>
#include <vector>

namespace oristudio {

class Model;
struct BoundaryConditions;
struct PathOptions;
struct PathResult;

/// The name of a registered path method (PathOptions::control).
struct PathControl {
  std::string name = "displacement";
  static const PathControl Displacement;  ///< "displacement": prescribed dofs stepped from 0 to their values
  static const PathControl Load;          ///< "load": nodal loads scaled by a load factor found by MGDCM
  bool operator==(const PathControl& o) const { return name == o.name; }
  bool operator!=(const PathControl& o) const { return name != o.name; }
};
inline const PathControl PathControl::Displacement{"displacement"};
inline const PathControl PathControl::Load{"load"};

/// What a path method moves: the prescribed displacements (bc.prescribed) or the nodal loads
/// (bc.loads). A workflow must give what its method drives.
enum class PathDrive { Displacements, Loads };

/// A way of following an equilibrium path.
class PathMethod {
 public:
  virtual ~PathMethod() = default;
  /// Follows the path of `model` under `bc` with `options` (checked by the method: a result
  /// with summary Failed or Infeasible on bad input, as solve_displacement_path()).
  /// Output: states[0] the undeformed state, then every accepted state; events; summary.
  virtual PathResult solve(const Model& model, const BoundaryConditions& bc, const PathOptions& options) const = 0;
};

struct PathMethodEntry {
  std::string name;
  PathDrive drive = PathDrive::Displacements;
  std::string doc;  ///< one sentence
  std::shared_ptr<const PathMethod> method;
};

/// Registers a method. Throws std::invalid_argument for an empty name, a name already
/// registered or a missing method. Returns true (for static registration).
bool register_path_method(PathMethodEntry entry);
/// The registered method called `name`, or nullptr.
const PathMethodEntry* find_path_method(const std::string& name);
/// The registered names, sorted.
std::vector<std::string> path_method_names();

}  // namespace oristudio

#define ORISTUDIO_PATH_METHOD_CONCAT_(a, b) a##b
#define ORISTUDIO_PATH_METHOD_CONCAT(a, b) ORISTUDIO_PATH_METHOD_CONCAT_(a, b)
/// Registers CLASS (default-constructible PathMethod) under NAME; DRIVE: Displacements or Loads.
#define ORISTUDIO_REGISTER_PATH_METHOD(CLASS, NAME, DRIVE, DOC)                                                   \
  static const bool ORISTUDIO_PATH_METHOD_CONCAT(ori_path_method_, __LINE__) = ::oristudio::register_path_method( \
      ::oristudio::PathMethodEntry{NAME, ::oristudio::PathDrive::DRIVE, DOC, std::make_shared<const CLASS>()})
