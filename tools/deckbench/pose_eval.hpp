// deckbench eval --camera: the deck in metres and the undistorted ellipse, scored against the
// synthesizer's exact truth (deck_pose.txt beside ground_truth.txt) when a sequence has it.
#pragma once

#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "deck/core/ellipse.hpp"
#include "deck/pose/deck_pose.hpp"

namespace deckbench {

/// One row of deck_pose.txt.
struct PoseTruth {
  bool valid = false;
  deck::AnnotatedEllipse undistorted;  ///< the ring in undistorted px
  deck::Vec3d p_m{}, n{};              ///< deck centre and normal, camera frame
};

/// Reads DIR/deck_pose.txt (written by deckbench synth); empty map when absent. Bad rows are
/// reported in *problems ("file:line: ...").
std::map<std::string, PoseTruth> LoadPoseTruth(const std::string& dir,
                                               std::vector<std::string>* problems);

/// Per-frame pose errors of a true positive with pose truth.
struct PoseError {
  double undistorted_center_px = 0;  ///< centre of ellipse_undistorted vs the truth's
  double position_m = 0, range_m = 0;
  double normal_deg = 0;
  double other_normal_deg = 0;  ///< of the solution not chosen
  deck::PoseAmbiguity resolved_by = deck::PoseAmbiguity::kUnresolved;
  bool cross_tested = false;  ///< the cross test ran (the disc inside the ring in view)
};

PoseError ScorePose(const deck::DeckPose& pose, const deck::Ellipse& undistorted,
                    const PoseTruth& truth);

/// Medians and ambiguity counts over frames, printed as a block and as JSON.
struct PoseSummary {
  std::vector<PoseError> errors;
  void Add(const PoseError& e) { errors.push_back(e); }
  /// Prints the block for frames with range in [min_range_m, max_range_m].
  void Print(FILE* out, double min_range_m, double max_range_m) const;
  nlohmann::json ToJson(double min_range_m, double max_range_m) const;
};

}  // namespace deckbench
