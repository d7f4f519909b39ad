// Uses the installed headers and libraries: detects nothing on a blank frame, converts an
// ellipse to the annotation convention, scores it with the matching rule.
#include <cstdio>
#include <deck/detector.hpp>
#include <deck/eval/matching.hpp>
#include <vector>

int main() {
  std::vector<unsigned char> pixels(640 * 360, 128);
  deck::DeckDetector detector;
  const deck::DeckDetection d = detector.Detect(deck::ImageView(pixels.data(), 640, 360, 640));
  const deck::AnnotatedEllipse a = deck::ToAnnotation(deck::Ellipse{320, 180, 60, 40, 0.3});
  const bool ok = !d.found && deck::MatchEllipses(a, a).match;
  std::printf("consumer: %s\n", ok ? "ok" : "FAILED");
  return ok ? 0 : 1;
}
