// Assembly of the bar-and-hinge energy, internal force, tangent stiffness and the shape
// sensitivities (paper Section 4.2, eq. 33-36, in their exact general form).
#include "model/model.h"
#include "model/element_energies.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "model/element_local.h"
#include "model/elements.h"

namespace oristudio {

bool Family::is_null() const {
  if (kind == ElementKind::Bar) return !bar_law || bar_law->is_null();
  return !spring_law || spring_law->is_null();
}

int Model::find_family(const std::string& name) const {
  for (size_t k = 0; k < families.size(); ++k)
    if (families[k].name == name) return static_cast<int>(k);
  return -1;
}

namespace {

// Bucket index of a family: 0 bar, 1 spring, 2 fold, 3 bend (add_bucket's rule).
int bucket_index(const std::string& bucket) {
  if (bucket == "spring") return 1;
  if (bucket == "fold") return 2;
  if (bucket == "bend") return 3;
  return 0;
}

void add_bucket(EnergySplit& e, const std::string& bucket, double U) {
  if (bucket == "spring")
    e.spring += U;
  else if (bucket == "fold")
    e.fold += U;
  else if (bucket == "bend")
    e.bend += U;
  else
    e.bar += U;
}

}  // namespace

void Model::update_rest_state() {
  for (auto& b : bars) b.L0 = bar_length(&X0[b.n[0] * dim], &X0[b.n[1] * dim], dim, nullptr, nullptr);
  if (dim == 2) {
    for (auto& s : springs) {
      auto P = [&](int n) { return Eigen::Vector2d(X0[2 * n], X0[2 * n + 1]); };
      // Rest angles of planar springs lie in (0, 2pi): the principal branch around pi.
      s.theta0 = planar_angle(P(s.n[0]), P(s.n[1]), P(s.n[2]), M_PI, nullptr, nullptr);
    }
  }
  if (dim == 3) {
    for (auto& h : hinges) {
      auto P = [&](int n) { return Eigen::Vector3d(X0[3 * n], X0[3 * n + 1], X0[3 * n + 2]); };
      h.L0 = (P(h.n[1]) - P(h.n[0])).norm();
      if (h.rest_from_geometry) h.theta0 = dihedral_angle(P(h.n[0]), P(h.n[1]), P(h.n[2]), P(h.n[3]), nullptr, nullptr);
    }
  }
}

namespace {

// Walks the elements that have a law (bars, springs, hinges, in that order) with their local
// values `want` at x, calling visit(L, family, describe) until it returns true; describe() names
// the element for a person ("bar 3 (nodes 1-2, family 'bar', law 'linear-bar', rest length 1)").
template <class F>
void walk_elements(const Model& m, const Eigen::VectorXd& x, int want, F&& visit) {
  Local L;
  auto nodes = [](const int* n, int k) {
    std::string s;
    for (int a = 0; a < k; ++a) s += (a ? "-" : "") + std::to_string(n[a]);
    return s;
  };
  auto family = [&](int f) { return "family '" + m.families[f].name + "', law '" + m.families[f].law_name + "'"; };
  for (size_t k = 0; k < m.bars.size(); ++k) {
    const Bar& b = m.bars[k];
    if (m.families[b.family].is_null()) continue;
    bar_local(m, b, x, want, L);
    if (visit(L, m.families[b.family], [&] {
          return "bar " + std::to_string(k) + " (nodes " + nodes(b.n, 2) + ", " + family(b.family) + ", rest length " +
                 std::to_string(b.L0) + ")";
        }))
      return;
  }
  for (size_t k = 0; k < m.springs.size(); ++k) {
    const PlanarSpring& s = m.springs[k];
    if (m.families[s.family].is_null()) continue;
    spring_local(m, s, x, want, L);
    if (visit(L, m.families[s.family], [&] {
          return "spring " + std::to_string(k) + " (nodes " + nodes(s.n, 3) + ", " + family(s.family) + ")";
        }))
      return;
  }
  for (size_t k = 0; k < m.hinges.size(); ++k) {
    const Hinge& h = m.hinges[k];
    if (m.families[h.family].is_null()) continue;
    hinge_local(m, h, x, want, L);
    if (visit(L, m.families[h.family], [&] {
          return "hinge " + std::to_string(k) + " (nodes " + nodes(h.n, 4) + ", " + family(h.family) + ")";
        }))
      return;
  }
}

// Every element with a law, in the same order, with its family.
template <class F>
void for_each_element(const Model& m, const Eigen::VectorXd& x, int want, F&& f) {
  walk_elements(m, x, want, [&](const Local& L, const Family& family, const auto&) {
    f(L, family);
    return false;
  });
}

}  // namespace

std::string Model::first_nonfinite_element(const Eigen::VectorXd& u) const {
  std::string found;
  walk_elements(*this, X0 + u, kEnergy | kGrad, [&](const Local& L, const Family&, auto describe) {
    if (std::isfinite(L.U) && L.g.head(L.ndof).allFinite()) return false;
    found = describe();
    return true;
  });
  return found;
}

std::string Model::stiffest_element(const Eigen::VectorXd& u, double* largest) const {
  std::string found;
  double best = -1;
  walk_elements(*this, X0 + u, kHess, [&](const Local& L, const Family&, auto describe) {
    const auto K = L.K.topLeftCorner(L.ndof, L.ndof);
    // A non-finite entry is the largest of all.
    const double a = K.allFinite() ? K.cwiseAbs().maxCoeff() : std::numeric_limits<double>::infinity();
    if (a > best) {
      best = a;
      found = describe();
    }
    return !std::isfinite(a);
  });
  if (largest) *largest = best;
  return found;
}

EnergySplit Model::energy(const Eigen::VectorXd& u) const {
  const Eigen::VectorXd x = X0 + u;
  EnergySplit e;
  for_each_element(*this, x, kEnergy, [&](const Local& L, const Family& f) { add_bucket(e, f.bucket, L.U); });
  return e;
}

ElementEnergies element_energies(const Model& m, const Eigen::VectorXd& u) {
  const Eigen::VectorXd x = m.X0 + u;
  ElementEnergies e{Eigen::VectorXd::Zero(static_cast<Eigen::Index>(m.bars.size())),
                    Eigen::VectorXd::Zero(static_cast<Eigen::Index>(m.springs.size())),
                    Eigen::VectorXd::Zero(static_cast<Eigen::Index>(m.hinges.size()))};
  Local L;
  const auto& fam = m.families;
  for (size_t k = 0; k < m.bars.size(); ++k)
    if (!fam[m.bars[k].family].is_null()) bar_local(m, m.bars[k], x, kEnergy, L), e.bar[k] = L.U;
  for (size_t k = 0; k < m.springs.size(); ++k)
    if (!fam[m.springs[k].family].is_null()) spring_local(m, m.springs[k], x, kEnergy, L), e.spring[k] = L.U;
  for (size_t k = 0; k < m.hinges.size(); ++k)
    if (!fam[m.hinges[k].family].is_null()) hinge_local(m, m.hinges[k], x, kEnergy, L), e.hinge[k] = L.U;
  return e;
}

double Model::energy_gradient_hessian(const Eigen::VectorXd& u, Eigen::VectorXd* g,
                                      Eigen::SparseMatrix<double>* K) const {
  if (K) {
    // Through the pattern-once assembly (serial: bit for bit the sum of the element matrices
    // in element order that setFromTriplets forms, at a fraction of its cost).
    Assembler A(*this, {}, 1);
    const double E = A.evaluate(u, g, true);
    *K = A.K();
    return E;
  }
  const Eigen::VectorXd x = X0 + u;
  const int n = num_dofs();
  int want = kEnergy;
  if (g) {
    want |= kGrad;
    g->setZero(n);
  }
  double E = 0;
  for_each_element(*this, x, want, [&](const Local& L, const Family&) {
    E += L.U;
    if (g)
      for (int a = 0; a < L.ndof; ++a) (*g)[L.dofs[a]] += L.g[a];
  });
  return E;
}

namespace {
// Element factors that follow X0 (calibrated areas and stiffnesses): an element stores
// f_e(X0) U1_e(u, X0), so dE/dX0 gains U1_e df_e/dX0 and dR/dX0 gains g1_e df_e/dX0^T, where
// df_e/dX0 includes df_e/ds ds/dX0 for the model's length scale s: summed over the elements
// first, that chain is one rank-one term.
// `mixed(row, col, value)` receives every entry of dR/dX0 (row = u, column = X0) the factors add,
// when `with_mixed` (a template, not a std::function: it is called for every element matrix entry).
template <class Mixed>
void add_factor_sensitivities(const Model& m, const Eigen::VectorXd& x, Eigen::VectorXd* gX, bool with_mixed,
                              const Mixed& mixed) {
  Local L;
  double sU = 0;
  Eigen::VectorXd sg;
  if (with_mixed) sg.setZero(m.num_dofs());
  auto add = [&](const FactorGradient& d, double d_scale) {
    for (const auto& [dof, v] : d) {
      if (gX) (*gX)[dof] += L.U1 * v;
      if (with_mixed)
        for (int a = 0; a < L.ndof; ++a) mixed(L.dofs[a], dof, L.g1[a] * v);
    }
    if (d_scale == 0) return;
    sU += L.U1 * d_scale;
    if (with_mixed)
      for (int a = 0; a < L.ndof; ++a) sg[L.dofs[a]] += L.g1[a] * d_scale;
  };
  for (const auto& b : m.bars) {
    if (b.area_factor_dX0.empty() || m.families[b.family].is_null()) continue;
    bar_local(m, b, x, kEnergy | kUnit, L);
    add(b.area_factor_dX0, 0);
  }
  for (const auto& h : m.hinges) {
    if ((h.stiffness_factor_dX0.empty() && h.stiffness_factor_dscale == 0) || m.families[h.family].is_null()) continue;
    hinge_local(m, h, x, kEnergy | kUnit, L);
    add(h.stiffness_factor_dX0, h.stiffness_factor_dscale);
  }
  for (const auto& [dof, v] : m.length_scale_dX0) {
    if (gX) (*gX)[dof] += sU * v;
    if (with_mixed)
      for (int r = 0; r < sg.size(); ++r)
        if (sg[r] != 0) mixed(r, dof, sg[r] * v);
  }
}

// The element loop of reference_sensitivities: gX and every entry of dR/dX0 through `mixed`.
template <class Mixed>
void reference_loop(const Model& m, const Eigen::VectorXd& u, Eigen::VectorXd* gX, bool with_mixed,
                    const Mixed& mixed) {
  const Eigen::VectorXd x = m.X0 + u;
  int want = 0;
  if (gX) {
    want |= kRefGrad;
    gX->setZero(m.num_dofs());
  }
  if (with_mixed) want |= kMixed;
  for_each_element(m, x, want, [&](const Local& L, const Family&) {
    if (gX)
      for (int a = 0; a < L.ndof; ++a) (*gX)[L.dofs[a]] += L.gX[a];
    if (with_mixed)
      for (int a = 0; a < L.ndof; ++a)
        for (int b = 0; b < L.ndof; ++b) mixed(L.dofs[a], L.dofs[b], L.KuX(a, b));
  });
  add_factor_sensitivities(m, x, gX, with_mixed, mixed);
}
}  // namespace

void Model::reference_sensitivities(const Eigen::VectorXd& u, Eigen::VectorXd* gX,
                                    Eigen::SparseMatrix<double>* KuX) const {
  std::vector<Eigen::Triplet<double>> trip;
  reference_loop(*this, u, gX, KuX != nullptr, [&trip](int r, int c, double v) { trip.emplace_back(r, c, v); });
  if (KuX) {
    KuX->resize(num_dofs(), num_dofs());
    KuX->setFromTriplets(trip.begin(), trip.end());
  }
}

Eigen::VectorXd Model::mixed_sensitivity_product(const Eigen::VectorXd& u, const Eigen::VectorXd& w) const {
  Eigen::VectorXd out = Eigen::VectorXd::Zero(num_dofs());
  reference_loop(*this, u, nullptr, true, [&](int r, int c, double v) { out[c] += w[r] * v; });
  return out;
}

// ---------------------------------------------------------------------------------------------
// Assembler: pattern once, scatter into values.

namespace {

// The element loop's threads (asked 0: one per core; at most 64, each with at least min_work)
// and where each one's contiguous range of elements starts; cum[k] is the work of elements
// 0..k-1, cum.back() the whole. Returns the number of threads; split_at gets T + 1 entries.
int split_work(const std::vector<long>& cum, int threads, long min_work, std::vector<size_t>* split_at) {
  const long work = cum.back();
  const size_t items = cum.size() - 1;
  int hw = static_cast<int>(std::thread::hardware_concurrency());
  if (hw < 1) hw = 1;
  int T = threads == 0 ? hw : std::max(1, threads);
  T = static_cast<int>(std::min<long>(T, std::max<long>(1, work / min_work)));
  T = std::min(T, 64);
  split_at->assign(T + 1, items);
  (*split_at)[0] = 0;
  for (int t = 1; t < T; ++t)
    (*split_at)[t] = static_cast<size_t>(std::lower_bound(cum.begin(), cum.end(), work * t / T) - cum.begin());
  return T;
}

}  // namespace

Assembler::Assembler(const Model& model, std::vector<int> free_dofs, int threads)
    : model_(model), free_(std::move(free_dofs)), shift_(model.tangent_shift) {
  const Model& m = model_;
  const int dim = m.dim, nn = m.num_nodes(), n = m.num_dofs();
  if (dim != 2 && dim != 3) throw std::invalid_argument("Assembler: model dimension must be 2 or 3");
  for (int d : free_)
    if (d < 0 || d >= n) throw std::invalid_argument("Assembler: free dof " + std::to_string(d) + " out of range");
  bucket_.resize(m.families.size());
  for (size_t f = 0; f < m.families.size(); ++f) bucket_[f] = bucket_index(m.families[f].bucket);

  // Elements that take part (null families cost nothing), in Model's order: bars, springs, hinges.
  auto fam_ok = [&](int f) {
    if (f < 0 || f >= static_cast<int>(m.families.size()))
      throw std::invalid_argument("Assembler: element family out of range");
    return !m.families[f].is_null();
  };
  auto nodes_ok = [&](const int* v, int k) {
    for (int a = 0; a < k; ++a)
      if (v[a] < 0 || v[a] >= nn)
        throw std::invalid_argument("Assembler: element refers to a node that does not exist");
  };
  long nslots = 0;
  for (size_t k = 0; k < m.bars.size(); ++k)
    if (fam_ok(m.bars[k].family)) {
      nodes_ok(m.bars[k].n, 2);
      items_.push_back({0, static_cast<int>(k), nslots});
      nslots += 4L * dim * dim;
    }
  for (size_t k = 0; k < m.springs.size(); ++k)
    if (fam_ok(m.springs[k].family)) {
      if (dim != 2) throw std::invalid_argument("Assembler: planar spring in a 3D model");
      nodes_ok(m.springs[k].n, 3);
      items_.push_back({1, static_cast<int>(k), nslots});
      nslots += 36;
    }
  for (size_t k = 0; k < m.hinges.size(); ++k)
    if (fam_ok(m.hinges[k].family)) {
      if (dim != 3) throw std::invalid_argument("Assembler: dihedral hinge in a planar model");
      nodes_ok(m.hinges[k].n, 4);
      items_.push_back({2, static_cast<int>(k), nslots});
      nslots += 144;
    }
  auto item_nodes = [&](const Item& it, int* v) -> int {
    const int* src = it.kind == 0 ? m.bars[it.index].n : it.kind == 1 ? m.springs[it.index].n : m.hinges[it.index].n;
    const int k = it.kind == 0 ? 2 : it.kind == 1 ? 3 : 4;
    std::copy(src, src + k, v);
    return k;
  };

  // Node adjacency -> the CSC pattern of K: node blocks are full, rows sorted.
  std::vector<std::vector<int>> adj(nn);
  int v[4];
  for (const Item& it : items_) {
    const int k = item_nodes(it, v);
    for (int a = 0; a < k; ++a)
      for (int b = 0; b < k; ++b) adj[v[b]].push_back(v[a]);
  }
  for (auto& a : adj) {
    std::sort(a.begin(), a.end());
    a.erase(std::unique(a.begin(), a.end()), a.end());
  }
  std::vector<int> outer(n + 1, 0);
  for (int b = 0; b < nn; ++b)
    for (int d = 0; d < dim; ++d) outer[b * dim + d + 1] = outer[b * dim + d] + static_cast<int>(adj[b].size()) * dim;
  K_.resize(n, n);
  K_.resizeNonZeros(outer[n]);
  std::copy(outer.begin(), outer.end(), K_.outerIndexPtr());
  int* inner = K_.innerIndexPtr();
  for (int b = 0; b < nn; ++b)
    for (int d = 0; d < dim; ++d) {
      int p = outer[b * dim + d];
      for (int a : adj[b])
        for (int c = 0; c < dim; ++c) inner[p++] = a * dim + c;
    }
  std::fill(K_.valuePtr(), K_.valuePtr() + K_.nonZeros(), 0.0);

  // Slots: entry (p, q) of an element matrix (local dofs p = a*dim + c, q = b*dim + d; stored
  // column-major as the element matrices are) lands at
  // outer[col] + (position of node a among node b's neighbours) * dim + c.
  slots_.resize(nslots);
  for (const Item& it : items_) {
    const int k = item_nodes(it, v);
    const int nd = k * dim;
    int* s = &slots_[it.slot];
    for (int b = 0; b < k; ++b)
      for (int a = 0; a < k; ++a) {
        const auto& nb = adj[v[b]];
        const int pos = static_cast<int>(std::lower_bound(nb.begin(), nb.end(), v[a]) - nb.begin());
        for (int d = 0; d < dim; ++d)
          for (int c = 0; c < dim; ++c) s[(a * dim + c) + (b * dim + d) * nd] = outer[v[b] * dim + d] + pos * dim + c;
      }
  }

  // K_ff: the free rows of the free columns, with every diagonal entry present.
  // Free dofs in the caller's order (ascending in practice; any order works).
  std::vector<int> map(n, -1);
  for (size_t k = 0; k < free_.size(); ++k) {
    if (map[free_[k]] >= 0)
      throw std::invalid_argument("Assembler: free dof " + std::to_string(free_[k]) + " listed twice");
    map[free_[k]] = static_cast<int>(k);
  }
  const int nf = static_cast<int>(free_.size());
  std::vector<int> fouter(nf + 1, 0), finner;
  finner.reserve(K_.nonZeros());
  ff_from_.reserve(K_.nonZeros());
  ff_diag_.resize(nf);
  std::vector<std::pair<int, int>> col_entries;  // (row in K_ff, position in K_), one column
  for (int j = 0; j < nf; ++j) {
    const int col = free_[j];
    col_entries.clear();
    bool diag = false;
    for (int p = outer[col]; p < outer[col + 1]; ++p) {
      const int r = map[inner[p]];
      if (r < 0) continue;
      col_entries.emplace_back(r, p);
      diag = diag || r == j;
    }
    // A dof no element touches still gets its (zero) diagonal entry.
    if (!diag) col_entries.emplace_back(j, -1);
    std::sort(col_entries.begin(), col_entries.end());
    for (const auto& e : col_entries) {
      if (e.first == j) ff_diag_[j] = static_cast<int>(finner.size());
      finner.push_back(e.first);
      ff_from_.push_back(e.second);
    }
    fouter[j + 1] = static_cast<int>(finner.size());
  }
  Kff_.resize(nf, nf);
  Kff_.resizeNonZeros(static_cast<Eigen::Index>(finner.size()));
  std::copy(fouter.begin(), fouter.end(), Kff_.outerIndexPtr());
  std::copy(finner.begin(), finner.end(), Kff_.innerIndexPtr());
  std::fill(Kff_.valuePtr(), Kff_.valuePtr() + Kff_.nonZeros(), 0.0);

  // Threads: contiguous element ranges of equal work, only when the work pays for them.
  long work = 0;
  std::vector<long> cum(items_.size() + 1, 0);
  for (size_t k = 0; k < items_.size(); ++k) {
    const long nd = items_[k].kind == 0 ? 2 * dim : items_[k].kind == 1 ? 6 : 12;
    work += nd * nd;
    cum[k + 1] = work;
  }
  work_ = work;
  threads_ = split_work(cum, threads, kParallelMinWork, &split_at_);
  buffers_.resize(threads_ > 1 ? threads_ - 1 : 0);
}

void Assembler::run_range(size_t begin, size_t end, const Eigen::VectorXd& x, bool grad, bool hess, double* E,
                          EnergySplit* split, double* g, double* K) const {
  const Model& m = model_;
  const int want = kEnergy | (grad ? kGrad : 0) | (hess ? kHess : 0);
  Local L;
  double e = 0;
  double b[4] = {0, 0, 0, 0};
  for (size_t k = begin; k < end; ++k) {
    const Item& it = items_[k];
    int fam;
    if (it.kind == 0) {
      const Bar& el = m.bars[it.index];
      bar_local(m, el, x, want, L);
      fam = el.family;
    } else if (it.kind == 1) {
      const PlanarSpring& el = m.springs[it.index];
      spring_local(m, el, x, want, L);
      fam = el.family;
    } else {
      const Hinge& el = m.hinges[it.index];
      hinge_local(m, el, x, want, L);
      fam = el.family;
    }
    e += L.U;
    b[bucket_[fam]] += L.U;
    const int nd = L.ndof;
    if (grad)
      for (int a = 0; a < nd; ++a) g[L.dofs[a]] += L.g[a];
    if (hess) {
      const int* s = &slots_[it.slot];
      const double* kl = L.K.data();
      for (int q = 0; q < nd * nd; ++q) K[s[q]] += kl[q];
    }
  }
  *E = e;
  split->bar = b[0];
  split->spring = b[1];
  split->fold = b[2];
  split->bend = b[3];
}

double Assembler::evaluate(const Eigen::VectorXd& u, Eigen::VectorXd* g, bool hessian, EnergySplit* split) {
  const int n = model_.num_dofs();
  if (u.size() != n) throw std::invalid_argument("Assembler::evaluate: u has the wrong size");
  // The gradient comes with the Hessian at no extra cost: always computed with it.
  const bool want_g = g != nullptr || hessian;
  if (have_last_ && (!want_g || last_grad_) && (!hessian || last_hess_) && (u.array() == u_last_.array()).all()) {
    ++reused_;
    if (g) *g = g_last_;
    if (split) *split = split_last_;
    return E_last_;
  }
  const auto t0 = std::chrono::steady_clock::now();
  const Eigen::VectorXd x = model_.X0 + u;
  if (want_g) g_last_.setZero(n);
  double* Kv = K_.valuePtr();
  const long nnz = K_.nonZeros();
  if (hessian) std::fill(Kv, Kv + nnz, 0.0);
  double E = 0;
  EnergySplit sp;
  if (threads_ <= 1) {
    run_range(0, items_.size(), x, want_g, hessian, &E, &sp, want_g ? g_last_.data() : nullptr, Kv);
  } else {
    auto chunk = [&](int t) {
      Buffers& B = buffers_[t - 1];
      if (want_g) B.g.setZero(n);
      if (hessian) B.K.assign(nnz, 0.0);
      run_range(split_at_[t], split_at_[t + 1], x, want_g, hessian, &B.E, &B.split, want_g ? B.g.data() : nullptr,
                B.K.data());
    };
    // The chunks are the same whether they run in parallel or one after the other, so the
    // results do not depend on it. A gradient alone is too little work for a thread below
    // kParallelMinWorkGradient.
    const bool parallel = hessian || work_ >= kParallelMinWorkGradient;
    std::vector<std::thread> pool;
    if (parallel) {
      pool.reserve(threads_ - 1);
      for (int t = 1; t < threads_; ++t) pool.emplace_back(chunk, t);
    }
    run_range(split_at_[0], split_at_[1], x, want_g, hessian, &E, &sp, want_g ? g_last_.data() : nullptr, Kv);
    if (parallel)
      for (auto& th : pool) th.join();
    else
      for (int t = 1; t < threads_; ++t) chunk(t);
    // Fixed order of the sums: bitwise reproducible.
    for (int t = 1; t < threads_; ++t) {
      const Buffers& B = buffers_[t - 1];
      E += B.E;
      sp.bar += B.split.bar;
      sp.spring += B.split.spring;
      sp.fold += B.split.fold;
      sp.bend += B.split.bend;
      if (want_g) g_last_ += B.g;
      if (hessian)
        for (long k = 0; k < nnz; ++k) Kv[k] += B.K[k];
    }
  }
  if (hessian) {
    double* fv = Kff_.valuePtr();
    const long nf = Kff_.nonZeros();
    for (long k = 0; k < nf; ++k) fv[k] = ff_from_[k] >= 0 ? Kv[ff_from_[k]] : 0.0;
    if (shift_ != 0)
      for (int k : ff_diag_) fv[k] += shift_;
    ++hessians_;
  }
  ++evaluations_;
  u_last_ = u;
  E_last_ = E;
  split_last_ = sp;
  have_last_ = true;
  last_grad_ = want_g;
  last_hess_ = hessian;
  if (g) *g = g_last_;
  if (split) *split = sp;
  seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return E;
}

double Assembler::max_abs_diagonal() const {
  double kmax = 0;
  const double* v = Kff_.valuePtr();
  for (int k : ff_diag_) kmax = std::max(kmax, std::abs(v[k]));
  return kmax;
}

Eigen::SparseMatrix<double> Assembler::shifted_Kff(double shift) const {
  Eigen::SparseMatrix<double> S = Kff_;
  double* v = S.valuePtr();
  for (int k : ff_diag_) v[k] = v[k] + shift;
  return S;
}

}  // namespace oristudio
