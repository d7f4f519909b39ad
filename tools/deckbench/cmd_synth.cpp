// deckbench synth: seeded synthesized frames with exact annotations.
#include <cstdio>
#include <string>

#include <CLI/CLI.hpp>

#include "commands.hpp"
#include "deck/io/calibration.hpp"
#include "deck/synth/synthesizer.hpp"

namespace deckbench {
namespace {

struct SynthOptions {
  std::string out;
  int frames = 100;
  std::uint64_t seed = 1;
  bool close_range = false;
  int sequences = 0;
  std::string camera;  // calibration file: render through its lens
  bool no_distortion = false;
  deck::synth::SynthParams params;
};

int RunSynth(SynthOptions& o) {
  deck::synth::SynthParams p = o.params;
  p.frames = o.frames;
  p.seed = o.seed;
  p.close_range = o.close_range;
  if (!o.camera.empty()) {
    const deck::Status cs = deck::LoadCameraModel(o.camera, &p.camera);
    if (!cs.ok()) {
      std::fprintf(stderr, "deckbench synth: --camera: %s\n", cs.message().c_str());
      return kExitUsage;
    }
    p.width = p.camera.K.width;
    p.height = p.camera.K.height;
    p.apply_distortion = !o.no_distortion;
  } else if (o.no_distortion) {
    std::fprintf(stderr, "deckbench synth: --no-distortion needs --camera\n");
    return kExitUsage;
  }
  std::string why;
  if (o.sequences < 0) {
    std::fprintf(stderr, "deckbench synth: --sequences must be >= 0\n");
    return kExitUsage;
  }
  if (!p.IsValid(&why)) {
    std::fprintf(stderr, "deckbench synth: invalid parameter: %s\n", why.c_str());
    return kExitUsage;
  }
  int total_pos = 0, total_cut = 0;
  const int nseq = o.sequences == 0 ? 1 : o.sequences;
  for (int k = 0; k < nseq; ++k) {
    deck::synth::SynthParams pk = p;
    std::string dir = o.out;
    if (o.sequences > 0) {
      char sub[32];
      std::snprintf(sub, sizeof(sub), "/seq%02d", k);
      dir += sub;
      pk.seed = p.seed + static_cast<std::uint64_t>(k);
    }
    int pos = 0, cut = 0;
    const deck::Status st = deck::synth::WriteSynthSet(pk, dir, &pos, &cut);
    if (!st.ok()) {
      std::fprintf(stderr, "deckbench synth: %s\n", st.message().c_str());
      return kExitOutput;
    }
    total_pos += pos;
    total_cut += cut;
    if (!o.camera.empty()) {  // the set describes its camera (what the frames went through)
      deck::CameraModel used = p.camera;
      if (o.no_distortion) used = deck::CameraModel::Pinhole(p.camera.K);
      const deck::Status cs = deck::SaveCameraModel(dir + "/camera.yaml", used);
      if (!cs.ok()) {
        std::fprintf(stderr, "deckbench synth: %s\n", cs.message().c_str());
        return kExitOutput;
      }
    }
  }
  std::printf(
      "synth: %d frames (%d with the deck, %d border-cut) in %d %s under %s, seed %llu%s%s%s\n",
      nseq * p.frames, total_pos, total_cut, nseq, nseq == 1 ? "folder" : "sequence folders",
      o.out.c_str(), static_cast<unsigned long long>(p.seed),
      p.close_range ? ", close-range descent" : "",
      o.camera.empty() ? "" : (o.no_distortion ? ", pinhole of " : ", through the lens of "),
      o.camera.c_str());
  return kExitOk;
}

}  // namespace

void AddSynthCommand(CLI::App& app, int* exit_code) {
  auto opt = std::make_shared<SynthOptions>();
  CLI::App* cmd = app.add_subcommand(
      "synth",
      "Render seeded synthetic MBZIRC deck frames with exact annotations: DIR/frameNNNN.jpg, "
      "DIR/ground_truth.txt (the dataset's 7 columns), DIR/deck_centers.txt (image of the "
      "deck centre, flags, camera distance, homography) and DIR/deck_pose.txt (the ring's "
      "undistorted ellipse and the deck's position and normal in the camera frame). The same "
      "seed gives the same bytes.");
  cmd->add_option("--out", opt->out, "output folder (created if missing)")->required();
  cmd->add_option("--frames", opt->frames, "frames per folder (>= 1)")->capture_default_str();
  cmd->add_option("--seed", opt->seed, "random seed")->capture_default_str();
  cmd->add_flag("--close-range", opt->close_range,
                "render a descent: the camera comes down until the deck overflows the view");
  cmd->add_option("--sequences", opt->sequences,
                  "write K subfolders seq00..seqK-1 (sequence k uses seed S+k); 0 = one folder")
      ->capture_default_str();
  cmd->add_option("--camera", opt->camera,
                  "calibration file (OpenCV YAML/XML or ROS camera_info YAML): its intrinsics and "
                  "frame size, frames rendered through its distortion; written to DIR/camera.yaml")
      ->check(CLI::ExistingFile);
  cmd->add_flag("--no-distortion", opt->no_distortion,
                "with --camera: the same scenes through the pinhole of its intrinsics (the "
                "undistorted render)");
  auto& p = opt->params;
  cmd->add_option("--max-tilt", p.max_tilt_deg, "largest deck tilt from the line of sight, deg")
      ->capture_default_str();
  cmd->add_option("--min-radius", p.min_ring_radius_px, "smallest ring radius, px")
      ->capture_default_str();
  cmd->add_option("--max-radius", p.max_ring_radius_px, "largest ring radius, px")
      ->capture_default_str();
  cmd->add_option("--negatives", p.negative_probability, "probability of a frame without deck")
      ->capture_default_str();
  cmd->add_option("--border-cut", p.border_cut_probability,
                  "probability that a positive's ring is cut by the image border")
      ->capture_default_str();
  cmd->add_option("--partial", p.partial_probability, "probability of an occluded positive")
      ->capture_default_str();
  cmd->add_option("--thin", p.thin_pattern_probability, "probability of the thin pattern")
      ->capture_default_str();
  cmd->add_option("--width", p.width, "image width, px")->capture_default_str();
  cmd->add_option("--height", p.height, "image height, px")->capture_default_str();
  cmd->add_option("--jpeg-quality", p.jpeg_quality, "JPEG quality 1-100")->capture_default_str();
  cmd->callback([opt, exit_code]() { *exit_code = RunSynth(*opt); });
}

}  // namespace deckbench
