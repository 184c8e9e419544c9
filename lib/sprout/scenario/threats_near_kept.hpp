#pragma once
// A caller's exact test applied to the threat index's unordered answer, so that only the threats
// it keeps are sorted into threat order.
#include <algorithm>
#include <cstddef>
#include <vector>

#include "sprout/scenario/recent_threat_answers.hpp"
#include "sprout/scenario/threat_index.hpp"

namespace sprout {

// The threats of threats_near(s, a, b, margin) that keep(o) accepts, ascending, each once; returns
// how many the unordered answer held (a threat perhaps twice: an upper bound of the distinct). The
// test runs on the index's unordered answer, so that only the threats kept are sorted: at thousands
// of threats most of the answer lies beyond the caller's exact test, and sorting all of it was a
// large share of an evaluation. The answer may be one remembered from this thread's last pass over
// the same segment (recent_threat_answers.hpp): a superset too, so keep() decides alone, as ever.
template <class Keep>
std::size_t threats_near_kept(const Scenario& s, const Vec3& a, const Vec3& b, double margin,
                              std::vector<std::size_t>& out, Keep&& keep) {
  std::size_t answered = 0;
  // A wide margin's answer would only be read back for the same wide margin (the collision
  // check's reach along a clear path, which changes as the path does): searched, not remembered.
  if (recalls_answers(s) && margin <= kRecalledSlack) {
    const std::vector<std::size_t>& answer = threats_near_recalled(s, a, b, margin);
    answered = answer.size();
    out.clear();
    for (const std::size_t o : answer) {
      if (keep(o)) out.push_back(o);
    }
  } else {
    threats_near(s, a, b, margin, out, /*ordered=*/false);
    answered = out.size();
    out.erase(std::remove_if(out.begin(), out.end(), [&](std::size_t o) { return !keep(o); }),
              out.end());
  }
  if (!std::is_sorted(out.begin(), out.end())) std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return answered;
}

}  // namespace sprout
