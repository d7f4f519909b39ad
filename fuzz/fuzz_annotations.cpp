// libFuzzer target: deck::ParseAnnotations on arbitrary text. Every returned row must be
// usable (a name, finite positive axes for positives) and every problem must name the file.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "deck/io/dataset.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<deck::Problem> problems;
  const std::vector<deck::FrameEntry> rows = deck::ParseAnnotations(text, "fuzz.txt", &problems);
  for (const deck::FrameEntry& r : rows) {
    if (r.name.empty() || r.line < 1) std::abort();
    if (r.truth == deck::Truth::kPositive) {
      const deck::AnnotatedEllipse& e = r.ellipse;
      if (!std::isfinite(e.cx) || !std::isfinite(e.cy) || !std::isfinite(e.angle_deg) ||
          !(e.width > 0.0) || !(e.height > 0.0) || !std::isfinite(e.width) ||
          !std::isfinite(e.height))
        std::abort();
    }
  }
  for (const deck::Problem& p : problems) {
    if (p.file != "fuzz.txt" || p.message.empty()) std::abort();
  }
  return 0;
}
