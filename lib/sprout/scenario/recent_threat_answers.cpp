#include "sprout/scenario/recent_threat_answers.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

#include "sprout/scenario/threat_index.hpp"

namespace sprout {
namespace {

// Segments remembered per thread: a few times a path's (evaluation.samples, 100 by default), so
// that one pass's answers are still there for the next; a segment shares its slot with others.
constexpr std::size_t kSlots = 1024;  // top 10 bits of the hash below

struct Answer {
  std::uint64_t index = 0;  // ThreatIndex::id(); 0: empty
  Vec3 a = Vec3::Zero(), b = Vec3::Zero();
  double margin = 0;
  std::vector<std::size_t> threats;
};

// Spreads the segments over the slots: the bits of both ends' x and y (a path's segments differ
// there), mixed by multiplication.
std::size_t slot_of(const Vec3& a, const Vec3& b) {
  std::uint64_t h = std::bit_cast<std::uint64_t>(a.x());
  h = (h ^ std::bit_cast<std::uint64_t>(a.y())) * 0x9e3779b97f4a7c15ull;
  h = (h ^ std::bit_cast<std::uint64_t>(b.x())) * 0x9e3779b97f4a7c15ull;
  h = (h ^ std::bit_cast<std::uint64_t>(b.y())) * 0x9e3779b97f4a7c15ull;
  return static_cast<std::size_t>(h >> 54) % kSlots;  // the well-mixed top bits
}

}  // namespace

const std::vector<std::size_t>& threats_near_recalled(const Scenario& s, const Vec3& a,
                                                      const Vec3& b, double margin) {
  struct Memory {
    std::vector<Answer> answers = std::vector<Answer>(kSlots);
    std::vector<std::size_t> unremembered;
  };
  thread_local Memory memory;
  const ThreatIndex* index = s.threat_index.get();
  if (!recalls_answers(s)) {
    threats_near(s, a, b, margin, memory.unremembered, /*ordered=*/false);
    return memory.unremembered;
  }
  // A non-finite end or margin needs no case of its own: near() answers every threat, and a NaN
  // is never equal, so such an answer is only read back for the same infinite query.
  Answer& answer = memory.answers[slot_of(a, b)];
  const double m = std::max(margin, 0.0);  // near() reads a negative margin as 0
  if (answer.index == index->id() && answer.a == a && answer.b == b && answer.margin >= m &&
      answer.margin <= m + kRecalledSlack) {
    return answer.threats;
  }
  index->near(a, b, margin, answer.threats, /*ordered=*/false);
  answer.index = index->id();
  answer.a = a;
  answer.b = b;
  answer.margin = m;
  return answer.threats;
}

}  // namespace sprout
