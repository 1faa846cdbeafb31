// node-target: an objective written out of tree. J = 1/2 |x_n(u_k) - x*|^2, the squared distance
// of node n at path state k (the end by default) from a target point x*, where the node's position
// is x_n = X0_n + u_n: a designer asks where a chosen point of the sheet ends up.
//
// An objective returns J and, for the adjoint (docs/adjoint.md), its partial derivatives at the
// state it reads: dJ/du (u held at state k) and the explicit dJ/dX0 (u fixed). Here both are
// x_n - x* on node n's dofs, since x_n depends on X0 and u alike.
#include <oristudio/objective_plugin.h>

#include <string>

namespace {

class NodeTarget : public oristudio::Objective {
 public:
  static oristudio::ParamSpecList Params() {
    oristudio::ParamSpecList p;
    p.integer("node", std::nullopt, "index of the node whose final position is compared with the target").at_least(0);
    p.real("x", 0.0, "target x");
    p.real("y", 0.0, "target y");
    p.real("z", 0.0, "target z (ignored by planar patterns)");
    p.integer("state", -1L, "path state: -1 = the end of the path, k = increment k");
    return p;
  }
  explicit NodeTarget(const oristudio::ParamSet& p)
      : node_(p.integer("node")), target_{p.real("x"), p.real("y"), p.real("z")}, state_(p.integer("state")) {}

  oristudio::ObjectiveValue evaluate(const oristudio::ObjectiveContext& ctx, bool with_gradient) const override {
    oristudio::ObjectiveValue v;
    const int n = ctx.num_states();
    const long k = state_ < 0 ? n + state_ : state_;
    const int dim = ctx.dim();
    if (k < 0 || k >= n) {
      v.status = oristudio::ObjectiveStatus::Error;
      v.message = "node-target: state " + std::to_string(state_) + " is not a state of a path of " + std::to_string(n) +
                  " states";
      return v;
    }
    if ((node_ + 1) * dim > ctx.num_dofs()) {
      v.status = oristudio::ObjectiveStatus::Error;
      v.message = "node-target: node " + std::to_string(node_) + " is not a node of the pattern (" +
                  std::to_string(ctx.num_dofs() / dim) + " nodes)";
      return v;
    }
    oristudio::StateSensitivity s;
    s.state = static_cast<int>(k);
    if (with_gradient) {
      s.dJ_du = Eigen::VectorXd::Zero(ctx.num_dofs());
      s.dJ_dX0 = Eigen::VectorXd::Zero(ctx.num_dofs());
    }
    for (int c = 0; c < dim; ++c) {
      const long dof = node_ * dim + c;
      const double d = ctx.X0()[dof] + ctx.u(static_cast<int>(k))[dof] - target_[c];
      v.value += 0.5 * d * d;
      if (with_gradient) s.dJ_du[dof] = s.dJ_dX0[dof] = d;
    }
    v.terms.push_back(std::move(s));
    return v;
  }

 private:
  long node_;
  double target_[3];
  long state_;
};

}  // namespace

ORISTUDIO_REGISTER_OBJECTIVE(NodeTarget, "node-target",
                             "Half the squared distance of a node's final position from a target point.");
