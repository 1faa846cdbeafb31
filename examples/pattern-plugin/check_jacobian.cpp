// check_jacobian: compares a pattern plugin's exact node Jacobian (PatternGenerator::jacobian)
// with central differences of its generate(), for every real parameter it declares.
//
//   check_jacobian PLUGIN_DIR PATTERN [name=value ...]
//
// Loads PATTERN from PLUGIN_DIR as oristudio does, at the given parameters (the others at their
// defaults). Prints the largest relative difference per parameter; exits 1 if one exceeds 1e-7
// or the plugin gives no Jacobian, 2 on bad arguments. The built-in patterns are checked the
// same way by OriStudio's own tests (tests/plugins/).
#include <oristudio/plugin_loader.h>

#include <cmath>
#include <cstdio>
#include <string>

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s PLUGIN_DIR PATTERN [name=value ...]\n", argv[0]);
    return 2;
  }
  try {
    oristudio::PluginLoader loader;
    loader.prepend_path(argv[1]);
    const std::string name = argv[2];
    const oristudio::LoadedPlugin& plugin = loader.get(oristudio::PluginKind::Pattern, name);
    oristudio::ParamSet base;
    for (int i = 3; i < argc; ++i) {
      const std::string arg = argv[i];
      const auto eq = arg.find('=');
      const oristudio::ParamSpec* spec = eq == std::string::npos ? nullptr : plugin.params.find(arg.substr(0, eq));
      if (!spec) throw std::invalid_argument("'" + arg + "' is not name=value of a parameter of " + name);
      if (spec->type == oristudio::ParamType::Integer)
        base.set(spec->name, std::stol(arg.substr(eq + 1)));
      else
        base.set(spec->name, std::stod(arg.substr(eq + 1)));
    }
    std::string why;
    if (!base.complete(plugin.params, &why)) throw std::invalid_argument(why);
    std::vector<std::string> reals;
    for (const auto& s : plugin.params.specs())
      if (s.type == oristudio::ParamType::Real) reals.push_back(s.name);
    oristudio::PatternJacobian exact;
    if (!loader.make_pattern(name, base)->jacobian(reals, &exact)) {
      std::printf("%s gives no exact Jacobian: the core differentiates generate() numerically\n", name.c_str());
      return 1;
    }
    bool ok = true;
    for (const auto& r : reals) {
      const double v = base.real(r), h = 1e-6 * std::max(1.0, std::abs(v));
      oristudio::ParamSet up = base, down = base;
      up.set(r, v + h);
      down.set(r, v - h);
      const Eigen::MatrixXd fd =
          (loader.make_pattern(name, up)->generate().nodes - loader.make_pattern(name, down)->generate().nodes) /
          (2 * h);
      const double err = (exact.at(r) - fd).norm() / std::max(1.0, fd.norm());
      std::printf("d(nodes)/d(%s): |exact - central differences| / max(1, |fd|) = %.2e\n", r.c_str(), err);
      ok = ok && err <= 1e-7;
    }
    return ok ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "check_jacobian: %s\n", e.what());
    return 2;
  }
}
