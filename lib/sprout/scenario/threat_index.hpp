#pragma once
// Which threats are near a point or a segment: an R-tree over the threats' horizontal extents, so
// that a question about one segment costs log(threats) instead of a pass over all of them. Every
// query returns a superset of the threats that can matter, in ascending index order, and callers
// keep their exact test and their order of summation: the answers are those of the plain loop.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "sprout/base/types.hpp"
#include "sprout/scenario/scenario.hpp"
#include "sprout/scenario/threat.hpp"

namespace sprout {

class ThreatIndex {
 public:
  // Below this many threats a query returns every threat: the plain loop is as fast there.
  // Measured by `sprout_bench_scaling --threshold` (one exact evaluation, 1 km map, 2026-12-18):
  // the tree took 1.08x the plain loop's time at 4 threats, 0.93x at 8, 0.72x at 16.
  static constexpr std::size_t kMinIndexed = 8;

  explicit ThreatIndex(const std::vector<ThreatZone>& zones, std::size_t min_indexed = kMinIndexed);
  // An index whose box for zone o reaches reach[o] (one per zone) from its centre instead of
  // extent(zone): for a caller whose exact test asks about a radius of its own (a solid radius
  // widened by a search range, say), so that the boxes are no wider than that test needs.
  ThreatIndex(const std::vector<ThreatZone>& zones, const std::vector<double>& reach,
              std::size_t min_indexed = kMinIndexed);
  ~ThreatIndex();
  ThreatIndex(const ThreatIndex&) = delete;
  ThreatIndex& operator=(const ThreatIndex&) = delete;

  // The number of threats indexed (the zones it was built from).
  std::size_t size() const { return size_; }
  // Whether queries go through the tree (false: below min_indexed, every threat is returned).
  bool indexed() const { return tree_ != nullptr; }
  // A number no other index of this process has: an answer remembered for it
  // (recent_threat_answers.hpp) is never taken for another's, even one built at the same address.
  std::uint64_t id() const { return id_; }

  // Fills `out` (ascending, each once) with the threats whose extent comes within `margin`,
  // horizontally, of the segment from a to b (a = b: a point): those that meet the box it spans
  // widened by margin, a long segment asking piece by piece. A threat left out is farther than
  // extent(zone) + margin horizontally from every point of the segment, so every distance l it
  // measures there (a sphere's 3-D one too) exceeds each of its radii by more than margin. A
  // non-finite end or margin returns every threat. Safe to call from many threads at once.
  // Unordered: in the tree's order, a threat perhaps twice, for a caller that asks whether any
  // threat does something (the sort is a quarter of a dense scene's seeding).
  void near(const Vec3& a, const Vec3& b, double margin, std::vector<std::size_t>& out,
            bool ordered = true) const;

  // Calls visit(o) for each threat whose box meets the segment from a to b horizontally (a = b: a
  // point), in the tree's order, each once, until visit returns false. A threat left out is
  // farther than its reach (extent(zone), or the reach given) horizontally from every point of the
  // segment. One pass of the tree along the segment, however long: no pieces, no sort. Below
  // min_indexed, or for a non-finite end, every threat is visited, in threat order.
  void along(const Vec3& a, const Vec3& b, const std::function<bool(std::size_t)>& visit) const;

  // The largest radius any test asks of the zone: danger L, hard R_hard or obstacle R_o.
  static double extent(const ThreatZone& zone);

 private:
  struct Tree;
  void build(const std::vector<ThreatZone>& zones, const std::vector<double>& reach);
  std::unique_ptr<const Tree> tree_;
  std::size_t size_;
  std::uint64_t id_;
  double widest_ = 0;  // the largest padded extent
};

// The threats of s near the box spanned by a and b (ThreatIndex::near), through s.threat_index
// when it indexes s.zones, else every threat (a scenario built by hand, or with its zones changed).
void threats_near(const Scenario& s, const Vec3& a, const Vec3& b, double margin,
                  std::vector<std::size_t>& out, bool ordered = true);

}  // namespace sprout
