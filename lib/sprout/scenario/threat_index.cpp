#include "sprout/scenario/threat_index.hpp"

#include <algorithm>
#include <atomic>
#include <boost/geometry/geometries/box.hpp>
#include <boost/geometry/geometries/point.hpp>
#include <boost/geometry/geometries/segment.hpp>
#include <boost/geometry/index/rtree.hpp>
#include <boost/geometry/strategies/strategies.hpp>  // the segment-box test of along()
#include <boost/iterator/function_output_iterator.hpp>
#include <cmath>
#include <iterator>
#include <numeric>
#include <utility>

namespace sprout {
namespace {

namespace bg = boost::geometry;
namespace bgi = boost::geometry::index;
using IndexPoint = bg::model::point<double, 2, bg::cs::cartesian>;
using IndexBox = bg::model::box<IndexPoint>;
using IndexEntry = std::pair<IndexBox, std::size_t>;
using IndexSegment = bg::model::segment<IndexPoint>;

// A threat's box is padded by this share of its extent (and a micrometre), so that round-off in
// a caller's distance can never reach a threat the box test left out.
constexpr double kRelativePad = 1e-9;
constexpr double kAbsolutePad = 1e-6;

// A long segment is asked about piece by piece, each piece's box no longer than this many times
// the widest reach, so that a line across the map meets the threats along it, not those of the
// whole box it spans; at most kMaxPieces pieces.
constexpr double kPieceReaches = 4;
constexpr std::size_t kMaxPieces = 256;

std::uint64_t next_id() {
  static std::atomic<std::uint64_t> last{0};
  return ++last;
}

void fill_all(std::size_t n, std::vector<std::size_t>& out) {
  out.resize(n);
  std::iota(out.begin(), out.end(), std::size_t{0});
}

}  // namespace

// The threats' horizontal boxes only: a threat's z extent (a sphere's, a cylinder's limits) is
// left to the callers' exact tests. Maps are far wider than they are tall, so height would prune
// little, and an endless cylinder would need infinite coordinates.
struct ThreatIndex::Tree {
  bgi::rtree<IndexEntry, bgi::rstar<16>> tree;
};

double ThreatIndex::extent(const ThreatZone& zone) {
  return std::max({zone.radii.danger, zone.radii.hard, zone.obstacle_radius});
}

ThreatIndex::ThreatIndex(const std::vector<ThreatZone>& zones, std::size_t min_indexed)
    : size_(zones.size()), id_(next_id()) {
  if (zones.size() < min_indexed) return;
  std::vector<double> reach;
  reach.reserve(zones.size());
  for (const ThreatZone& zone : zones) reach.push_back(extent(zone));
  build(zones, reach);
}

ThreatIndex::ThreatIndex(const std::vector<ThreatZone>& zones, const std::vector<double>& reach,
                         std::size_t min_indexed)
    : size_(zones.size()), id_(next_id()) {
  if (zones.size() < min_indexed) return;
  build(zones, reach);
}

void ThreatIndex::build(const std::vector<ThreatZone>& zones, const std::vector<double>& reach) {
  std::vector<IndexEntry> entries;
  entries.reserve(zones.size());
  for (std::size_t o = 0; o < zones.size(); ++o) {
    const ThreatZone& zone = zones[o];
    const double e = reach[o] * (1 + kRelativePad) + kAbsolutePad;
    const double x = zone.center.x(), y = zone.center.y();
    entries.emplace_back(IndexBox({x - e, y - e}, {x + e, y + e}), o);
    widest_ = std::max(widest_, e);
  }
  auto tree = std::make_unique<Tree>();
  tree->tree = decltype(tree->tree)(entries.begin(), entries.end());  // packed (bulk) loading
  tree_ = std::move(tree);
}

ThreatIndex::~ThreatIndex() = default;

void ThreatIndex::near(const Vec3& a, const Vec3& b, double margin, std::vector<std::size_t>& out,
                       bool ordered) const {
  out.clear();
  const bool finite = a.head<2>().allFinite() && b.head<2>().allFinite() && std::isfinite(margin);
  if (!tree_ || !finite) {
    fill_all(size_, out);
    return;
  }
  const double m = std::max(margin, 0.0);
  const double length = (b - a).head<2>().norm();
  const double piece = kPieceReaches * (m + widest_);
  const std::size_t pieces =
      piece > 0 ? std::min(kMaxPieces, static_cast<std::size_t>(std::ceil(length / piece))) : 1;
  for (std::size_t i = 0; i < std::max<std::size_t>(pieces, 1); ++i) {
    // Each piece's box holds its stretch of the segment; together they hold all of it.
    const double t0 = pieces > 1 ? static_cast<double>(i) / static_cast<double>(pieces) : 0.0;
    const double t1 = pieces > 1 ? static_cast<double>(i + 1) / static_cast<double>(pieces) : 1.0;
    const Vec3 p = i == 0 ? a : Vec3(a + t0 * (b - a));
    const Vec3 q = i + 1 >= pieces ? b : Vec3(a + t1 * (b - a));
    const IndexBox query({std::min(p.x(), q.x()) - m, std::min(p.y(), q.y()) - m},
                         {std::max(p.x(), q.x()) + m, std::max(p.y(), q.y()) + m});
    // query() rather than qbegin(): the query iterator is type-erased, a virtual call per step.
    tree_->tree.query(bgi::intersects(query),
                      boost::make_function_output_iterator(
                          [&out](const IndexEntry& entry) { out.push_back(entry.second); }));
  }
  if (!ordered) return;
  // The tree's order is its own; callers sum in threat order, as the plain loop does.
  std::sort(out.begin(), out.end());
  if (pieces > 1) out.erase(std::unique(out.begin(), out.end()), out.end());
}

void ThreatIndex::along(const Vec3& a, const Vec3& b,
                        const std::function<bool(std::size_t)>& visit) const {
  const bool finite = a.head<2>().allFinite() && b.head<2>().allFinite();
  if (!tree_ || !finite) {
    for (std::size_t o = 0; o < size_; ++o) {
      if (!visit(o)) return;
    }
    return;
  }
  const IndexSegment segment({a.x(), a.y()}, {b.x(), b.y()});
  for (auto it = tree_->tree.qbegin(bgi::intersects(segment)); it != tree_->tree.qend(); ++it) {
    if (!visit(it->second)) return;
  }
}

void threats_near(const Scenario& s, const Vec3& a, const Vec3& b, double margin,
                  std::vector<std::size_t>& out, bool ordered) {
  const ThreatIndex* index = s.threat_index.get();
  if (index && index->size() == s.zones.size()) {
    index->near(a, b, margin, out, ordered);
  } else {
    fill_all(s.zones.size(), out);
  }
}

}  // namespace sprout
