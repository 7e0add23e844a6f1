// grid-linear: P(t) x = q(t) = P(t) x*(t) on an s^dim grid (problems/sparse.hpp).
//
// Every coefficient is a + b sin t + c cos t with (a, b, c) hashed from the
// entry, so P(t), Ṗ(t), x*(t) and ẋ*(t) are computed entry by entry, in
// parallel, with nothing stored but the grid's size.
#include "tvsolve/parallel_for.hpp"
#include "tvsolve/problems/sparse.hpp"

#include "sizing.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace tvsolve {

using sparse_problems::draw;

namespace {

constexpr double kHalfOverRoot2 = 0.35355339059327373;  // ½ / √2: |b sin + c cos| ≤ √2

struct Geometry {
  int s = 0, dim = 2;
  long nodes = 0;
  long stride[3] = {1, 1, 1};

  Geometry(int side, int dimension) : s(side), dim(dimension) {
    nodes = 1;
    for (int d = 0; d < dim; ++d) {
      stride[d] = nodes;
      nodes *= s;
    }
  }
  int coord(long i, int d) const { return static_cast<int>((i / stride[d]) % s); }
  long face() const { return nodes / s; }  // nodes on one face
  // Node f of the face where axis d is 0 (the other axes in increasing order).
  long low_face_node(int d, long f) const {
    long node = 0;
    for (int a = 0; a < dim; ++a) {
      if (a == d) continue;
      node += (f % s) * stride[a];
      f /= s;
    }
    return node;
  }
};

double unknowns_for(GridKind kind, double s, int dim) {
  const double nodes = std::pow(s, dim);
  return kind == GridKind::Well ? nodes : dim * nodes + dim * nodes / s;
}

// The side whose unknowns come nearest to n.
int side_for(GridKind kind, double n, int dim) {
  double guess = std::pow(kind == GridKind::Well ? n : n / dim, 1.0 / dim);
  guess = std::max(2.0, std::round(guess));
  double best = guess;
  for (double s = std::max(2.0, guess - 1); s <= guess + 1; ++s)
    if (std::abs(unknowns_for(kind, s, dim) - n) < std::abs(unknowns_for(kind, best, dim) - n))
      best = s;
  if (best > 2147483647.0) throw std::invalid_argument("grid-linear: n is too large for a grid");
  return static_cast<int>(best);
}

}  // namespace

// The row and value rule of the entries of one column.
struct GridLinearSystem::Entry {
  const GridLinearOptions& o;
  Geometry g;
  long m;

  // Calls add(row) for the rows of column j, ascending, below m.
  template <class Add>
  void rows_of(long j, Add add) const {
    if (o.kind == GridKind::Well) {
      for (int d = g.dim - 1; d >= 0; --d)
        if (g.coord(j, d) > 0 && j - g.stride[d] < m) add(j - g.stride[d]);
      if (j < m) add(j);
      for (int d = 0; d < g.dim; ++d)
        if (g.coord(j, d) < g.s - 1 && j + g.stride[d] < m) add(j + g.stride[d]);
      return;
    }
    const long forward = g.dim * g.nodes;
    if (j < forward) {
      const int d = static_cast<int>(j / g.nodes);
      const long node = j % g.nodes;
      if (node < m) add(node);
      if (g.coord(node, d) < g.s - 1 && node + g.stride[d] < m) add(node + g.stride[d]);
    } else {
      const long e = j - forward;
      const long node = g.low_face_node(static_cast<int>(e / g.face()), e % g.face());
      if (node < m) add(node);
    }
  }

  // P_ij(t) with sin t = s, cos t = c; its time derivative when `derivative`.
  double value(long i, long j, double s, double c, bool derivative) const {
    const auto vary = [&](const sparse_problems::Draw& w) {  // b sin + c cos, or its derivative
      return derivative ? w.b * c - w.c * s : w.b * s + w.c * c;
    };
    if (o.kind == GridKind::Well) {
      if (i == j) {  // 2.5 ± ½: in [2, 3]
        const auto w = draw(o.seed, 1, static_cast<std::uint64_t>(i));
        return (derivative ? 0.0 : 2.5) + kHalfOverRoot2 * vary(w);
      }
      // |coupling| ≤ 1 / (2 dim): each row and column of E sums to at most 1 in magnitude.
      const long diff = j - i;
      int d = 0;
      while (std::abs(diff) != g.stride[d]) ++d;
      const auto slot = static_cast<std::uint64_t>(2 * d + (diff > 0 ? 1 : 0));
      const auto w = draw(o.seed, 2, static_cast<std::uint64_t>(i) * 2 * g.dim + slot);
      return ((derivative ? 0.0 : 0.5 * w.a) + kHalfOverRoot2 * vary(w)) / (2.0 * g.dim);
    }
    // The edge weight, in [0.5, 1.5]; + at the edge's first node, − at its second.
    const auto w = draw(o.seed, 3, static_cast<std::uint64_t>(j));
    const double weight = (derivative ? 0.0 : 1.0 + 0.25 * w.a) + 0.5 * kHalfOverRoot2 * vary(w);
    const bool second = j < g.dim * g.nodes && i != j % g.nodes;
    return second ? -weight : weight;
  }
};

GridLinearSystem::Shape GridLinearSystem::shape_of(const GridLinearOptions& options) {
  if (options.dim != 2 && options.dim != 3)
    throw std::invalid_argument("grid-linear: dim = " + std::to_string(options.dim) +
                                " must be 2 or 3");
  if (options.n < 4)
    throw std::invalid_argument("grid-linear: n = " + std::to_string(options.n) +
                                " must be at least 4");
  if (!(options.ratio > 0.0 && options.ratio <= 1.0))
    throw std::invalid_argument("grid-linear: ratio must be in (0, 1]");
  Shape shape;
  shape.side = side_for(options.kind, static_cast<double>(options.n), options.dim);
  const double nodes = std::pow(static_cast<double>(shape.side), options.dim);
  const double unknowns = unknowns_for(options.kind, shape.side, options.dim);
  const double max_rows = options.kind == GridKind::Well ? unknowns : nodes;
  const double rows =
      options.m > 0 ? static_cast<double>(options.m)
                    : std::min(max_rows, std::max(1.0, std::round(options.ratio * unknowns)));
  const char* kind = options.kind == GridKind::Well ? "well" : "laplacian";
  if (rows > max_rows)
    throw std::invalid_argument(
        "grid-linear: m = " + std::to_string(options.m) + " exceeds the " +
        std::to_string(static_cast<long long>(max_rows)) + " equations kind=" + kind +
        " has at n = " + std::to_string(static_cast<long long>(unknowns)) +
        (options.kind == GridKind::Well ? " (m <= n)" : " (one per grid node)"));
  const double entries_bound =
      options.kind == GridKind::Well ? rows * (2 * options.dim + 1) : 2 * unknowns;
  sparse_problems::check_size("grid-linear", "n = " + std::to_string(options.n), rows, unknowns,
                              entries_bound);
  shape.nodes = static_cast<long>(nodes);
  shape.rows = static_cast<int>(rows);
  shape.cols = static_cast<int>(unknowns);
  return shape;
}

GridLinearSystem::GridLinearSystem(const GridLinearOptions& options)
    : GridLinearSystem(options, shape_of(options)) {}

GridLinearSystem::GridLinearSystem(const GridLinearOptions& options, const Shape& shape)
    : SparseLinearProblem(shape.rows, shape.cols),
      options_(options),
      side_(shape.side),
      nodes_(shape.nodes) {
  const Entry entry{options_, Geometry(side_, options_.dim), rows()};
  for (long j = 0; j < cols(); ++j) entry.rows_of(j, [this](long) { ++nonzeros_; });
}

std::string GridLinearSystem::name() const {
  return std::string("grid-linear (") + (options_.kind == GridKind::Well ? "well" : "laplacian") +
         ", " + std::to_string(options_.dim) + "-D grid " + std::to_string(side_) + "^" +
         std::to_string(options_.dim) + ", " + std::to_string(rows()) + " x " +
         std::to_string(cols()) + ")";
}

Eigen::SparseMatrix<double> GridLinearSystem::jacobian_pattern() const {
  const Entry entry{options_, Geometry(side_, options_.dim), rows()};
  Eigen::SparseMatrix<double> P(rows(), cols());
  P.resizeNonZeros(static_cast<Eigen::Index>(nonzeros_));
  int* outer = P.outerIndexPtr();
  int* inner = P.innerIndexPtr();
  int k = 0;
  for (long j = 0; j < cols(); ++j) {
    outer[j] = k;
    entry.rows_of(j, [&](long i) { inner[k++] = static_cast<int>(i); });
  }
  outer[cols()] = k;
  std::fill(P.valuePtr(), P.valuePtr() + k, 0.0);
  return P;
}

template <class Value>
void GridLinearSystem::fill(Eigen::SparseMatrix<double>& out, Value value) const {
  const int* outer = out.outerIndexPtr();
  const int* inner = out.innerIndexPtr();
  double* values = out.valuePtr();
  const long n = cols();
  parallel_for(n, [&](long j) {
    for (int k = outer[j]; k < outer[j + 1]; ++k) values[k] = value(inner[k], j);
  });
}

void GridLinearSystem::P_values(double t, ProblemWorkspace*, Eigen::SparseMatrix<double>& out) const {
  const Entry entry{options_, Geometry(side_, options_.dim), rows()};
  const double s = std::sin(t), c = std::cos(t);
  fill(out, [&](long i, long j) { return entry.value(i, j, s, c, false); });
}

void GridLinearSystem::P_dot_values(double t, ProblemWorkspace*,
                                    Eigen::SparseMatrix<double>& out) const {
  const Entry entry{options_, Geometry(side_, options_.dim), rows()};
  const double s = std::sin(t), c = std::cos(t);
  fill(out, [&](long i, long j) { return entry.value(i, j, s, c, true); });
}

// x*_j(t) = a + (b sin t + c cos t) / 2, or its derivative.
double GridLinearSystem::exact(long j, double s, double c, bool derivative) const {
  const auto w = draw(options_.seed, 4, static_cast<std::uint64_t>(j));
  return derivative ? 0.5 * (w.b * c - w.c * s) : w.a + 0.5 * (w.b * s + w.c * c);
}

void GridLinearSystem::fill_exact(double t, bool derivative, Eigen::Ref<Eigen::VectorXd> out) const {
  const double s = std::sin(t), c = std::cos(t);
  double* x = out.data();
  const long n = out.size();
  parallel_for(n, [&](long j) { x[j] = exact(j, s, c, derivative); });
}

double GridLinearSystem::coefficient(long i, long j, double s, double c, bool derivative) const {
  const Entry entry{options_, Geometry(side_, options_.dim), rows()};
  return entry.value(i, j, s, c, derivative);
}

// Node-major numbering (kind=laplacian): node i has its dim forward edges, then
// one edge to ground per axis on whose low face it lies. Nodes before i on the
// low face of axis d: whole periods of s·stride hold stride each.
long GridLinearSystem::node_major_first(long node) const {
  if (options_.kind == GridKind::Well) return node;
  const Geometry g(side_, options_.dim);
  long first = g.dim * node;
  for (int d = 0; d < g.dim; ++d) {
    const long period = g.stride[d] * g.s;
    first += (node / period) * g.stride[d] + std::min(node % period, g.stride[d]);
  }
  return first;
}

namespace {

// The index of `node` among the nodes of the low face of axis d (Geometry::low_face_node's inverse).
long face_index(const Geometry& g, long node, int d) {
  long f = 0, place = 1;
  for (int a = 0; a < g.dim; ++a) {
    if (a == d) continue;
    f += g.coord(node, a) * place;
    place *= g.s;
  }
  return f;
}

}  // namespace

long GridLinearSystem::to_node_major(long column) const {
  if (options_.kind == GridKind::Well) return column;
  const Geometry g(side_, options_.dim);
  const long forward = g.dim * g.nodes;
  if (column < forward) return node_major_first(column % g.nodes) + column / g.nodes;
  const long e = column - forward;
  const int d = static_cast<int>(e / g.face());
  const long node = g.low_face_node(d, e % g.face());
  long slot = g.dim;
  for (int a = 0; a < d; ++a) slot += g.coord(node, a) == 0 ? 1 : 0;
  return node_major_first(node) + slot;
}

long GridLinearSystem::from_node_major(long unknown) const {
  if (options_.kind == GridKind::Well) return unknown;
  const Geometry g(side_, options_.dim);
  long lo = 0, hi = g.nodes;  // the node with node_major_first(node) <= unknown < next one's
  while (hi - lo > 1) {
    const long mid = lo + (hi - lo) / 2;
    (node_major_first(mid) <= unknown ? lo : hi) = mid;
  }
  long slot = unknown - node_major_first(lo);
  if (slot < g.dim) return slot * g.nodes + lo;
  slot -= g.dim;
  for (int d = 0; d < g.dim; ++d)
    if (g.coord(lo, d) == 0 && slot-- == 0) return g.dim * g.nodes + d * g.face() + face_index(g, lo, d);
  throw std::logic_error("grid-linear: unknown " + std::to_string(unknown) + " is past the grid");
}

void GridLinearSystem::row_columns(long i, std::vector<long>& out) const {
  out.clear();
  const Geometry g(side_, options_.dim);
  for (int d = 0; d < g.dim; ++d) {
    const int at = g.coord(i, d);
    if (options_.kind == GridKind::Well) {  // the neighbors the coupling reaches, and i
      if (at > 0) out.push_back(i - g.stride[d]);
      if (at < g.s - 1) out.push_back(i + g.stride[d]);
      continue;
    }
    out.push_back(d * g.nodes + i);                               // i's forward edge
    if (at > 0) out.push_back(d * g.nodes + i - g.stride[d]);     // the edge that ends at i
    else out.push_back(g.dim * g.nodes + d * g.face() + face_index(g, i, d));  // i to ground
  }
  if (options_.kind == GridKind::Well) out.push_back(i);
}

void GridLinearSystem::q(double t, const SparseLinearTerms& terms,
                         Eigen::Ref<Eigen::VectorXd> out) const {
  fill_exact(t, false, terms.scratch);
  terms.rows.multiply(terms.P, terms.scratch, out);  // q = P x*
}

void GridLinearSystem::q_dot(double t, const SparseLinearTerms& terms,
                             Eigen::Ref<Eigen::VectorXd> out) const {
  fill_exact(t, false, terms.scratch);
  terms.rows.multiply(*terms.P_dot, terms.scratch, out);  // q̇ = Ṗ x* + P ẋ*
  fill_exact(t, true, terms.scratch);
  terms.rows.multiply_add(terms.P, terms.scratch, out);
}

Eigen::VectorXd GridLinearSystem::exact_solution(double t) const {
  Eigen::VectorXd x(cols());
  fill_exact(t, false, x);
  return x;
}

}  // namespace tvsolve
