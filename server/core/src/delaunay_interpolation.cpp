#include "ts/core/delaunay_interpolation.h"

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_cell_base_with_info_3.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <exception>
#include <limits>
#include <numeric>
#include <string>
#include <utility>

#include "affine_span.h"
#include "interpolation_input.h"
#include "scattered_sites.h"

namespace ts::core {
namespace internal {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
// Vertices carry their site's index; cells carry an index into the mesh's own tables (a finite
// cell's barycentric map, an infinite cell's hull facet).
using Tds3 = CGAL::Triangulation_data_structure_3<
    CGAL::Triangulation_vertex_base_with_info_3<std::size_t, K>,
    CGAL::Triangulation_cell_base_with_info_3<std::size_t, K, CGAL::Delaunay_triangulation_cell_base_3<K>>>;
using Dt3 = CGAL::Delaunay_triangulation_3<K, Tds3>;
using Tds2 = CGAL::Triangulation_data_structure_2<CGAL::Triangulation_vertex_base_with_info_2<std::size_t, K>,
                                                  CGAL::Triangulation_face_base_2<K>>;
using Dt2 = CGAL::Delaunay_triangulation_2<K, Tds2>;

using V3 = std::array<double, 3>;

V3 Sub(const V3& a, const V3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double Dot(const V3& a, const V3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
V3 Cross(const V3& a, const V3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

// The point of triangle abc nearest to p, as barycentric weights (Ericson, Real-Time Collision
// Detection, 5.1.5), with its squared distance and whether it lies strictly inside the triangle.
struct Nearest {
  std::array<double, 3> weight{};
  double d2 = std::numeric_limits<double>::infinity();
  bool interior = false;
};

Nearest NearestOnTriangle(const V3& p, const V3& a, const V3& b, const V3& c) {
  const V3 ab = Sub(b, a), ac = Sub(c, a), ap = Sub(p, a);
  Nearest n;
  auto done = [&](double u, double v, double w, bool interior) {
    n.weight = {u, v, w};
    const V3 q{u * a[0] + v * b[0] + w * c[0], u * a[1] + v * b[1] + w * c[1], u * a[2] + v * b[2] + w * c[2]};
    const V3 d = Sub(p, q);
    n.d2 = Dot(d, d);
    n.interior = interior;
    return n;
  };
  const double d1 = Dot(ab, ap), d2 = Dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return done(1, 0, 0, false);
  const V3 bp = Sub(p, b);
  const double d3 = Dot(ab, bp), d4 = Dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return done(0, 1, 0, false);
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    const double t = d1 / (d1 - d3);
    return done(1 - t, t, 0, false);
  }
  const V3 cp = Sub(p, c);
  const double d5 = Dot(ab, cp), d6 = Dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return done(0, 0, 1, false);
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    const double t = d2 / (d2 - d6);
    return done(1 - t, 0, t, false);
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    const double t = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return done(0, 1 - t, t, false);
  }
  const double denom = va + vb + vc;
  const double v = vb / denom, w = vc / denom;
  return done(1 - v - w, v, w, true);
}

// Barycentric weights rounded off a face or edge: clamped at 0 and summing to 1, so that the value
// stays a convex combination of the corners'.
// A sliver (a nearly flat cell of nearly coplanar sensors) can give weights that overflow: then the
// corner of largest weight stands for the cell.
template <std::size_t N>
double ConvexMean(std::array<double, N> w, const std::array<std::size_t, N>& site, const std::vector<double>& values) {
  double sum = 0;
  std::size_t top = 0;
  for (std::size_t i = 0; i < N; ++i) {
    w[i] = std::isnan(w[i]) ? 0.0 : std::max(0.0, w[i]);
    sum += w[i];
    if (w[i] > w[top]) top = i;
  }
  if (!(sum > 0) || !std::isfinite(sum)) return values[site[top]];
  double v = 0;
  for (std::size_t i = 0; i < N; ++i) v += w[i] / sum * values[site[i]];
  return std::isfinite(v) ? v : values[site[top]];
}

}  // namespace

// One set of live positions triangulated in its affine hull, with what the evaluation walks need:
// per finite tetrahedron its barycentric map, the hull's facets (3-D) or edges (2-D) with their
// outward normals and, per site, the hull facets around it.
class DelaunayMesh {
 public:
  struct Cursor {
    Dt3::Cell_handle cell;
    Dt2::Face_handle face;
    std::ptrdiff_t facet = -1;  // the hull facet (3-D) or edge (2-D) the previous point ended on
  };

  static Result<std::shared_ptr<const DelaunayMesh>> Build(std::span<const PointSample> live, const Metric& metric) {
    auto mesh = std::make_shared<DelaunayMesh>();
    mesh->metric_ = metric;
    mesh->key_.reserve(live.size());
    for (const PointSample& s : live) mesh->key_.push_back(s.position);
    const Sites sites = MergedSites(live, metric, &mesh->site_of_);
    const std::size_t n = sites.size();
    mesh->site_.resize(n);
    for (std::size_t i = 0; i < n; ++i) mesh->site_[i] = {sites.x[i], sites.y[i], sites.z[i]};
    for (int a = 0; a < 3; ++a) {
      const std::vector<double>& axis = a == 0 ? sites.x : (a == 1 ? sites.y : sites.z);
      mesh->centre_[a] = std::accumulate(axis.begin(), axis.end(), 0.0) / static_cast<double>(n);
    }
    mesh->basis_ = SpanningDirections(sites.x, sites.y, sites.z, mesh->centre_, kCoincidentM);
    switch (mesh->basis_.size()) {
      case 0: break;
      case 1: mesh->BuildLine(); break;
      case 2: TS_RETURN_IF_ERROR(mesh->BuildPlane()); break;
      default: TS_RETURN_IF_ERROR(mesh->BuildSpace()); break;
    }
    return std::shared_ptr<const DelaunayMesh>(std::move(mesh));
  }

  bool Matches(std::span<const PointSample> live, const Metric& metric) const {
    if (metric.x_scale != metric_.x_scale || metric.y_scale != metric_.y_scale || live.size() != key_.size())
      return false;
    for (std::size_t i = 0; i < live.size(); ++i)
      if (!(live[i].position == key_[i])) return false;
    return true;
  }

  std::size_t site_count() const { return site_.size(); }
  int dimension() const { return static_cast<int>(basis_.size()); }
  const std::vector<std::size_t>& site_of() const { return site_of_; }
  const Metric& metric() const { return metric_; }

  // The value at `q` (metric coordinates) from the sites' `values`.
  double At(const V3& q, const std::vector<double>& values, DelaunayOutside outside, Cursor& cursor) const {
    switch (basis_.size()) {
      case 0: return values[0];
      case 1: return AtLine(q, values);
      case 2: return AtPlane(q, values, outside, cursor);
      default: return AtSpace(q, values, outside, cursor);
    }
  }

 private:
  // ---- 1-D: sites along one line, piecewise linear between them, the end values beyond.
  void BuildLine() {
    line_.resize(site_.size());
    for (std::size_t i = 0; i < site_.size(); ++i) line_[i] = {Dot(Sub(site_[i], centre_), basis_[0]), i};
    std::sort(line_.begin(), line_.end());
  }

  double AtLine(const V3& q, const std::vector<double>& values) const {
    const double t = Dot(Sub(q, centre_), basis_[0]);
    if (t <= line_.front().first) return values[line_.front().second];
    if (t >= line_.back().first) return values[line_.back().second];
    const auto hi = std::upper_bound(line_.begin(), line_.end(), std::make_pair(t, std::size_t{0}),
                                     [](const auto& a, const auto& b) { return a.first < b.first; });
    const auto lo = hi - 1;
    const double w = (t - lo->first) / (hi->first - lo->first);
    return (1 - w) * values[lo->second] + w * values[hi->second];
  }

  // ---- 2-D: a triangulation in the sites' plane; a point off the plane is taken at its projection.
  // The plane is triangulated on two of the metric coordinates (dropping the one its normal is
  // most along), not on rotated ones: rounding then cannot make exactly collinear sensors (a row at
  // one height on the centreline) slightly bent, and the barycentric weights, which any affine map
  // keeps, are the same. Distances to the hull are taken in the metric itself.
  Dt2::Point Project(const V3& q) const { return {q[plane_axes_[0]], q[plane_axes_[1]]}; }

  Status BuildPlane() {
    const V3 normal = Cross(basis_[0], basis_[1]);
    int drop = 0;
    for (int a = 1; a < 3; ++a)
      if (std::abs(normal[a]) > std::abs(normal[drop])) drop = a;
    plane_axes_ = {drop == 0 ? 1 : 0, drop == 2 ? 1 : 2};
    std::vector<std::pair<Dt2::Point, std::size_t>> points;
    points.reserve(site_.size());
    for (std::size_t i = 0; i < site_.size(); ++i) points.push_back({Project(site_[i]), i});
    plane_.insert(points.begin(), points.end());
    if (plane_.dimension() != 2) return Status::Internal("delaunay: the sensors' plane did not triangulate");
    auto circulator = plane_.incident_vertices(plane_.infinite_vertex()), end = circulator;
    do {
      hull_.push_back(circulator->info());
    } while (++circulator != end);
    // Counter-clockwise in the projection, so that (dy, -dx) of each edge points out.
    double area = 0;
    for (std::size_t k = 0; k < hull_.size(); ++k) {
      const auto a = Project(site_[hull_[k]]), b = Project(site_[hull_[(k + 1) % hull_.size()]]);
      area += a.x() * b.y() - b.x() * a.y();
    }
    if (area < 0) std::reverse(hull_.begin(), hull_.end());
    hull_pos_.assign(site_.size(), 0);
    for (std::size_t k = 0; k < hull_.size(); ++k) hull_pos_[hull_[k]] = k;
    return Status::Ok();
  }

  struct EdgePoint {
    double w = 0, d2 = std::numeric_limits<double>::infinity();  // weight of the edge's end
    bool interior = false;
  };

  // In the metric: q's offset from the plane adds the same to every edge's distance.
  EdgePoint NearestOnEdge(const V3& q, std::size_t e) const {
    const V3& a = site_[hull_[e]];
    const V3 ab = Sub(site_[hull_[(e + 1) % hull_.size()]], a), aq = Sub(q, a);
    const double t = std::clamp(Dot(aq, ab) / Dot(ab, ab), 0.0, 1.0);
    const V3 d{aq[0] - t * ab[0], aq[1] - t * ab[1], aq[2] - t * ab[2]};
    return {t, Dot(d, d), t > 0 && t < 1};
  }

  bool EdgeSees(const Dt2::Point& p, std::size_t e) const {
    const auto a = Project(site_[hull_[e]]), b = Project(site_[hull_[(e + 1) % hull_.size()]]);
    return (p.x() - a.x()) * (b.y() - a.y()) - (p.y() - a.y()) * (b.x() - a.x()) > 0;
  }

  // The value at the point of the hull polygon nearest to p, walking from edge e to the edge
  // whose nearest point is nearer, among the edges p sees, until none is.
  double OnHullPolygon(const V3& q, const Dt2::Point& p, std::size_t e, const std::vector<double>& values,
                       Cursor& cursor) const {
    const std::size_t h = hull_.size();
    EdgePoint best = NearestOnEdge(q, e);
    for (std::size_t step = 0; step < h && !best.interior; ++step) {
      const std::size_t next = best.w <= 0 ? (e + h - 1) % h : (e + 1) % h;
      if (!EdgeSees(p, next)) break;
      const EdgePoint there = NearestOnEdge(q, next);
      if (!(there.d2 < best.d2)) break;
      e = next;
      best = there;
    }
    cursor.facet = static_cast<std::ptrdiff_t>(e);
    return (1 - best.w) * values[hull_[e]] + best.w * values[hull_[(e + 1) % h]];
  }

  double AtPlane(const V3& q, const std::vector<double>& values, DelaunayOutside outside, Cursor& cursor) const {
    const Dt2::Point p = Project(q);
    // Beyond the previous point's hull edge is outside the hull: no need to locate.
    if (outside == DelaunayOutside::kNearestHullPoint && cursor.facet >= 0 &&
        EdgeSees(p, static_cast<std::size_t>(cursor.facet)))
      return OnHullPolygon(q, p, static_cast<std::size_t>(cursor.facet), values, cursor);
    Dt2::Locate_type type;
    int li = 0;
    const Dt2::Face_handle f = plane_.locate(p, type, li, cursor.face);
    cursor.facet = -1;
    if (!plane_.is_infinite(f)) {
      cursor.face = f;
      if (type == Dt2::VERTEX) return values[f->vertex(li)->info()];
      const std::array<std::size_t, 3> s{f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()};
      const Dt2::Point a = f->vertex(0)->point(), b = f->vertex(1)->point(), c = f->vertex(2)->point();
      const double det = (b.x() - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (b.y() - a.y());
      const double u = ((p.x() - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (p.y() - a.y())) / det;
      const double v = ((b.x() - a.x()) * (p.y() - a.y()) - (p.x() - a.x()) * (b.y() - a.y())) / det;
      return ConvexMean<3>({1 - u - v, u, v}, s, values);
    }
    const int inf = f->index(plane_.infinite_vertex());
    if (type == Dt2::OUTSIDE_CONVEX_HULL && outside == DelaunayOutside::kNearestSensor)
      return values[plane_.nearest_vertex(p, f)->info()];
    const std::size_t a = hull_pos_[f->vertex(f->ccw(inf))->info()], b = hull_pos_[f->vertex(f->cw(inf))->info()];
    const std::size_t e = (a + 1) % hull_.size() == b ? a : b;
    return OnHullPolygon(q, p, e, values, cursor);
  }

  // ---- 3-D: tetrahedra inside; outside, the hull's facets.
  struct Cell {
    V3 origin;
    std::array<double, 9> inverse;  // of the matrix whose columns are the edges from vertex 0
    std::array<std::size_t, 4> site;
  };
  struct Facet {
    std::array<std::size_t, 3> site;
    V3 normal;  // outward
    double offset;  // normal . a point of the facet
  };

  Status BuildSpace() {
    std::vector<std::pair<Dt3::Point, std::size_t>> points;
    points.reserve(site_.size());
    for (std::size_t i = 0; i < site_.size(); ++i) points.push_back({{site_[i][0], site_[i][1], site_[i][2]}, i});
    space_.insert(points.begin(), points.end());
    if (space_.dimension() != 3) return Status::Internal("delaunay: the sensors did not triangulate in 3-D");
    std::vector<std::vector<std::size_t>> around(site_.size());
    for (Dt3::Cell_handle c : space_.all_cell_handles()) {
      if (space_.is_infinite(c)) {
        const int inf = c->index(space_.infinite_vertex());
        Facet f;
        for (int k = 0; k < 3; ++k) f.site[k] = c->vertex((inf + 1 + k) & 3)->info();
        const V3& a = site_[f.site[0]];
        f.normal = Cross(Sub(site_[f.site[1]], a), Sub(site_[f.site[2]], a));
        if (Dot(f.normal, Sub(centre_, a)) > 0) f.normal = {-f.normal[0], -f.normal[1], -f.normal[2]};
        f.offset = Dot(f.normal, a);
        c->info() = facets_.size();
        for (std::size_t s : f.site) around[s].push_back(facets_.size());
        facets_.push_back(f);
        continue;
      }
      Cell cell;
      for (int k = 0; k < 4; ++k) cell.site[k] = c->vertex(k)->info();
      cell.origin = site_[cell.site[0]];
      const V3 e1 = Sub(site_[cell.site[1]], cell.origin), e2 = Sub(site_[cell.site[2]], cell.origin),
               e3 = Sub(site_[cell.site[3]], cell.origin);
      // The inverse of [e1 e2 e3]: its rows are the cross products of pairs of columns over the determinant.
      const V3 r1 = Cross(e2, e3), r2 = Cross(e3, e1), r3 = Cross(e1, e2);
      const double det = Dot(e1, r1);
      cell.inverse = {r1[0] / det, r1[1] / det, r1[2] / det, r2[0] / det, r2[1] / det,
                      r2[2] / det, r3[0] / det, r3[1] / det, r3[2] / det};
      c->info() = cells_.size();
      cells_.push_back(cell);
    }
    around_start_.assign(site_.size() + 1, 0);
    for (std::size_t s = 0; s < site_.size(); ++s) around_start_[s + 1] = around_start_[s] + around[s].size();
    for (const auto& list : around) around_.insert(around_.end(), list.begin(), list.end());
    return Status::Ok();
  }

  bool FacetSees(const V3& q, std::size_t f) const { return Dot(facets_[f].normal, q) > facets_[f].offset; }

  Nearest NearestOnFacet(const V3& q, std::size_t f) const {
    const Facet& x = facets_[f];
    return NearestOnTriangle(q, site_[x.site[0]], site_[x.site[1]], site_[x.site[2]]);
  }

  // The value at the point of the hull nearest to q: from facet f, on to the facet (among those
  // sharing a corner with it that q sees) whose nearest point is nearer, until none is. The part of
  // a convex hull a point sees is connected and so is every part of it within a distance, so the
  // walk cannot stop short of the nearest point.
  double OnHull(const V3& q, std::size_t f, const std::vector<double>& values, Cursor& cursor) const {
    Nearest best = NearestOnFacet(q, f);
    for (std::size_t step = 0; step < facets_.size() && !best.interior; ++step) {
      std::size_t pick = f;
      Nearest pick_point = best;
      for (std::size_t s : facets_[f].site)
        for (std::size_t k = around_start_[s]; k < around_start_[s + 1]; ++k) {
          const std::size_t g = around_[k];
          if (g == f || !FacetSees(q, g)) continue;
          const Nearest there = NearestOnFacet(q, g);
          if (there.d2 < pick_point.d2) {
            pick = g;
            pick_point = there;
          }
        }
      if (pick == f) break;
      f = pick;
      best = pick_point;
    }
    cursor.facet = static_cast<std::ptrdiff_t>(f);
    return ConvexMean<3>(best.weight, facets_[f].site, values);
  }

  double AtSpace(const V3& q, const std::vector<double>& values, DelaunayOutside outside, Cursor& cursor) const {
    // Beyond the previous point's hull facet is outside the hull: no need to locate.
    if (outside == DelaunayOutside::kNearestHullPoint && cursor.facet >= 0 &&
        FacetSees(q, static_cast<std::size_t>(cursor.facet)))
      return OnHull(q, static_cast<std::size_t>(cursor.facet), values, cursor);
    const Dt3::Point p(q[0], q[1], q[2]);
    Dt3::Locate_type type;
    int li = 0, lj = 0;
    const Dt3::Cell_handle c = space_.locate(p, type, li, lj, cursor.cell);
    cursor.facet = -1;
    if (!space_.is_infinite(c)) {
      cursor.cell = c;
      if (type == Dt3::VERTEX) return values[c->vertex(li)->info()];
      const Cell& cell = cells_[c->info()];
      const V3 d = Sub(q, cell.origin);
      const auto& m = cell.inverse;
      const double u = m[0] * d[0] + m[1] * d[1] + m[2] * d[2];
      const double v = m[3] * d[0] + m[4] * d[1] + m[5] * d[2];
      const double w = m[6] * d[0] + m[7] * d[1] + m[8] * d[2];
      return ConvexMean<4>({1 - u - v - w, u, v, w}, cell.site, values);
    }
    if (type == Dt3::OUTSIDE_CONVEX_HULL && outside == DelaunayOutside::kNearestSensor)
      return values[space_.nearest_vertex(p, c)->info()];
    return OnHull(q, c->info(), values, cursor);
  }

  Metric metric_;
  std::vector<Vec3> key_;               // the live positions it was built for, in order
  std::vector<std::size_t> site_of_;    // per live sample, its site
  std::vector<V3> site_;                // metric coordinates
  V3 centre_{};
  std::vector<Direction> basis_;        // of the sites' affine hull
  std::vector<std::pair<double, std::size_t>> line_;  // 1-D: position along basis_[0], site
  Dt2 plane_;                           // 2-D, on the metric coordinates plane_axes_
  std::array<int, 2> plane_axes_{0, 2};
  std::vector<std::size_t> hull_, hull_pos_;
  Dt3 space_;                           // 3-D
  std::vector<Cell> cells_;
  std::vector<Facet> facets_;
  std::vector<std::size_t> around_start_, around_;  // per site, the hull facets it is a corner of
};

}  // namespace internal

namespace {

Status CheckOptions(const DelaunayOptions& o) {
  TS_RETURN_IF_ERROR(internal::CheckXScale(o.x_scale));
  TS_RETURN_IF_ERROR(internal::CheckYScale(o.y_scale));
  if (o.outside != DelaunayOutside::kNearestHullPoint && o.outside != DelaunayOutside::kNearestSensor)
    return Status::InvalidArgument("delaunay: unknown extrapolation");
  return Status::Ok();
}

}  // namespace

Result<DelaunayInterpolator> DelaunayInterpolator::Create(std::span<const PointSample> samples,
                                                          const DelaunayOptions& options) {
  return Create(samples, options, {});
}

Result<DelaunayInterpolator> DelaunayInterpolator::Create(
    std::span<const PointSample> samples, const DelaunayOptions& options,
    std::span<const std::shared_ptr<const internal::DelaunayMesh>> kept) {
  return internal::GuardAllocation([&]() -> Result<DelaunayInterpolator> {
    TS_RETURN_IF_ERROR(CheckOptions(options));
    auto live = internal::LiveSamples(samples);
    if (!live.ok()) return live.status();
    const internal::Metric metric{options.x_scale, options.y_scale};
    std::shared_ptr<const internal::DelaunayMesh> mesh;
    for (const auto& m : kept)
      if (m && m->Matches(*live, metric)) {
        mesh = m;
        break;
      }
    if (!mesh) {
      // CGAL reports a broken precondition by throwing; it must not leave the library.
      try {
        auto built = internal::DelaunayMesh::Build(*live, metric);
        if (!built.ok()) return built.status();
        mesh = std::move(*built);
      } catch (const std::bad_alloc&) {
        throw;
      } catch (const std::exception& e) {
        return Status::Internal(std::string("delaunay: ") + e.what());
      }
    }
    // Each site's value: the mean of its sensors'.
    std::vector<double> values(mesh->site_count(), 0.0), count(mesh->site_count(), 0.0);
    for (std::size_t i = 0; i < live->size(); ++i) {
      values[mesh->site_of()[i]] += (*live)[i].value;
      count[mesh->site_of()[i]] += 1;
    }
    for (std::size_t s = 0; s < values.size(); ++s) values[s] /= count[s];
    return DelaunayInterpolator(options, std::move(mesh), std::move(values));
  });
}

std::size_t DelaunayInterpolator::site_count() const { return mesh_->site_count(); }

int DelaunayInterpolator::dimension() const { return mesh_->dimension(); }

Result<std::vector<double>> DelaunayInterpolator::Evaluate(std::span<const Vec3> points) const {
  return internal::GuardAllocation([&]() -> Result<std::vector<double>> {
    TS_RETURN_IF_ERROR(internal::CheckPoints(points));
    std::vector<double> out;
    out.reserve(points.size());
    internal::DelaunayMesh::Cursor cursor;
    const internal::Metric& m = mesh_->metric();
    try {
      for (const Vec3& p : points)
        out.push_back(mesh_->At({p.x * m.x_scale, p.y * m.y_scale, p.z}, values_, options_.outside, cursor));
    } catch (const std::bad_alloc&) {
      throw;
    } catch (const std::exception& e) {
      return Status::Internal(std::string("delaunay: ") + e.what());
    }
    return out;
  });
}

Result<ScalarField> DelaunayInterpolator::Evaluate(const GridSpec& grid) const {
  return internal::EvaluateField(grid, [this](const GridSpec& g, std::span<float> out) { return Evaluate(g, out); });
}

Status DelaunayInterpolator::Evaluate(const GridSpec& grid, std::span<float> out) const {
  TS_RETURN_IF_ERROR(internal::CheckGrid(grid));
  if (out.size() != grid.size()) return Status::InvalidArgument("output size differs from the grid's");
  internal::DelaunayMesh::Cursor cursor;
  const internal::Metric& m = mesh_->metric();
  std::size_t at = 0;
  // CGAL reports a broken precondition by throwing; it must not leave the library.
  try {
    // In index order (z innermost), so that each walk starts next to where the previous one ended.
    for (int i = 0; i < grid.nx; ++i)
      for (int j = 0; j < grid.ny; ++j)
        for (int k = 0; k < grid.nz; ++k) {
          const Vec3 p = grid.Point(i, j, k);
          out[at++] = internal::ToFieldValue(
              mesh_->At({p.x * m.x_scale, p.y * m.y_scale, p.z}, values_, options_.outside, cursor));
        }
  } catch (const std::exception& e) {
    return Status::Internal(std::string("delaunay: ") + e.what());
  }
  return Status::Ok();
}

}  // namespace ts::core
