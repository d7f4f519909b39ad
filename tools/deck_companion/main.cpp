// deck_companion: the program for the companion computer. Camera frames in (OpenCV camera,
// GStreamer pipeline, video file, folder, or deck's frame stream), MAVLink 2 to PX4 or ArduPilot
// (UDP or serial), the paper pipeline in between; see docs/flight-stack.md.
//
//   deck_companion --autopilot px4 --mode servo --mavlink udpin:0.0.0.0:14540 --camera 0
//   deck_companion --autopilot ardupilot --mode precland --mavlink serial:/dev/ttyAMA0:921600
//       --camera "v4l2src ! videoconvert ! appsink" --calibration cam.yaml
#include <poll.h>
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "deck/flight/companion.hpp"
#include "deck/flight/controller.hpp"
#include "deck/flight/transport.hpp"
#include "deck/io/image_io.hpp"
#include "deck/io/natural_sort.hpp"

namespace {

volatile std::sig_atomic_t g_stop = 0;
void OnSignal(int) { g_stop = 1; }

enum Exit { kOk = 0, kUsage = 1, kInput = 2, kOutput = 3 };

// Frames from OpenCV (camera index, GStreamer pipeline, video file) or a folder of images.
class CvSource {
 public:
  deck::Status Open(const std::string& spec, double fps) {
    period_ns_ = static_cast<std::int64_t>(1e9 / fps);
    namespace fs = std::filesystem;
    std::error_code ec;
    if (fs::is_directory(spec, ec)) {
      for (const auto& e : fs::directory_iterator(spec, ec))
        if (e.is_regular_file()) files_.push_back(e.path().string());
      std::sort(files_.begin(), files_.end(), deck::NaturalLess);
      if (files_.empty()) return deck::Status::Error("camera '" + spec + "': empty folder");
      return deck::Status::Ok();
    }
    const bool index = !spec.empty() && spec.find_first_not_of("0123456789") == std::string::npos;
    const bool ok = index                                 ? cap_.open(std::stoi(spec), cv::CAP_V4L2)
                    : spec.find('!') != std::string::npos ? cap_.open(spec, cv::CAP_GSTREAMER)
                                                          : cap_.open(spec);
    live_ = index || spec.find('!') != std::string::npos;
    if (!ok || !cap_.isOpened()) return deck::Status::Error("camera '" + spec + "': cannot open");
    return deck::Status::Ok();
  }
  /// A frame when one is due; exposure = its capture time.
  bool Next(std::int64_t now, cv::Mat* gray, std::int64_t* exposure_ns) {
    if (!live_ && now < next_ns_) return false;
    cv::Mat raw;
    if (!files_.empty()) {
      if (index_ >= files_.size()) index_ = 0;  // loop the folder
      if (!deck::LoadGray(files_[index_++], gray).ok()) return false;
    } else {
      if (!cap_.read(raw) || raw.empty()) return false;
      if (!deck::ToGray(raw, "camera", gray).ok()) return false;
    }
    *exposure_ns = deck::flight::MonotonicNowNs();
    next_ns_ = std::max(next_ns_ + period_ns_, now);
    return true;
  }
  std::int64_t next_ns() const { return live_ ? 0 : next_ns_; }

 private:
  cv::VideoCapture cap_;
  std::vector<std::string> files_;
  std::size_t index_ = 0;
  std::int64_t period_ns_ = 33'333'333, next_ns_ = 0;
  bool live_ = false;
};

// Intrinsics from an OpenCV calibration file (camera_matrix, image_width/height). Distortion
// must be zero here: distorted cameras need the calibration loader of issue #16.
deck::Status LoadCalibration(const std::string& path, deck::CameraIntrinsics* K) {
  cv::FileStorage fs;
  try {
    if (!fs.open(path, cv::FileStorage::READ)) return deck::Status::Error(path + ": cannot open");
    cv::Mat M, D;
    fs["camera_matrix"] >> M;
    fs["distortion_coefficients"] >> D;
    int w = 0, h = 0;
    fs["image_width"] >> w;
    fs["image_height"] >> h;
    if (M.rows != 3 || M.cols != 3) return deck::Status::Error(path + ": no 3x3 camera_matrix");
    M.convertTo(M, CV_64F);
    if (!D.empty() && cv::norm(D) > 1e-9)
      return deck::Status::Error(path +
                                 ": non-zero distortion_coefficients (undistorted "
                                 "frames only until the calibration loader lands)");
    *K = deck::CameraIntrinsics{
        M.at<double>(0, 0), M.at<double>(1, 1), M.at<double>(0, 2), M.at<double>(1, 2), w, h};
  } catch (const cv::Exception& e) {
    return deck::Status::Error(path + ": " + e.what());
  }
  std::string why;
  if (!K->IsValid(&why)) return deck::Status::Error(path + ": " + why);
  return deck::Status::Ok();
}

struct Latency {
  std::vector<double> ms;
  void Add(double v) {
    if (ms.size() < 100000) ms.push_back(v);
  }
  nlohmann::json Json() const {
    std::vector<double> s = ms;
    std::sort(s.begin(), s.end());
    auto q = [&](double f) {
      return s.empty() ? 0.0 : s[static_cast<std::size_t>(f * (s.size() - 1))];
    };
    return {{"n", s.size()},
            {"median_ms", q(0.5)},
            {"p95_ms", q(0.95)},
            {"max_ms", s.empty() ? 0.0 : s.back()}};
  }
};

// Counts the MAVLink datagrams that left (lockstep: the simulator waits for exactly these).
class CountingLink final : public deck::flight::ByteSink {
 public:
  explicit CountingLink(deck::flight::MavlinkLink* link) : link_(link) {}
  void Write(const std::uint8_t* data, std::size_t size) noexcept override {
    const std::uint64_t errors = link_->send_errors();
    link_->Write(data, size);
    if (link_->send_errors() == errors) ++sent_;
  }
  std::uint64_t sent() const { return sent_; }

 private:
  deck::flight::MavlinkLink* link_;
  std::uint64_t sent_ = 0;
};

// Counts the frames the controller ran on (the companion skips it without telemetry or in hold).
class CountingController final : public deck::flight::Controller {
 public:
  explicit CountingController(deck::flight::Controller* c) : c_(c) {}
  void OnLasers(const deck::LaserReading& r) noexcept override { c_->OnLasers(r); }
  deck::flight::ControllerOutput OnFrame(const deck::flight::OnboardInputs& in) noexcept override {
    ++frames_;
    return c_->OnFrame(in);
  }
  void Reset() noexcept override { c_->Reset(); }
  const char* name() const noexcept override { return c_->name(); }
  const deck::sim::PipelineOutput* last_pipeline_output() const noexcept override {
    return c_->last_pipeline_output();
  }
  std::uint64_t frames() const { return frames_; }

 private:
  deck::flight::Controller* c_;
  std::uint64_t frames_ = 0;
};

// A fault to inject in lockstep (tests of the simulator's side): after `step` messages, stop
// answering (stall) or exit (crash).
struct LockstepFault {
  std::string kind;  // "", "stall", "exit"
  long step = -1;
};

std::uint64_t RxErrors(const deck::flight::MavlinkRxCounters& rx) {
  return rx.bad_crc + rx.unknown_msgid + rx.invalid_fields + rx.seq_gaps + rx.mavlink1;
}

// Lockstep with the simulator (deckbench sim --mavlink-udp; the protocol is in
// deck/flight/transport.hpp): the frame stream carries the simulator's clock, frames and ticks;
// MAVLink crosses the UDP link. Returns the exit code.
int RunLockstep(deck::flight::Companion* companion, CountingController* counting,
                const deck::flight::Controller* controller, deck::flight::MavlinkLink* link,
                const CountingLink* sent, deck::flight::FrameStreamClient* client, double timeout_s,
                const LockstepFault& fault, bool verbose) {
  const int timeout_ms = static_cast<int>(timeout_s * 1e3);
  // The hello: one byte that no MAVLink parser takes for a start byte, so that the simulator
  // learns this link's address.
  const std::uint8_t hello = 0;
  link->Write(&hello, 1);
  std::vector<std::uint8_t> rx(65536);
  std::uint64_t received = 0;
  std::int64_t now = 0;
  for (long step = 0;; ++step) {
    deck::flight::StreamFrame f;
    bool have = client->Poll(&f);
    while (!have && client->connected()) {
      pollfd pfd{client->fd(), POLLIN, 0};
      if (::poll(&pfd, 1, timeout_ms) == 0) {
        std::fprintf(stderr, "deck_companion: lockstep: no message from the simulator for %.1f s\n",
                     timeout_s);
        return kInput;
      }
      have = client->Poll(&f);
    }
    if (!have) {  // the simulator closed the stream: the run is over
      if (verbose) std::fprintf(stderr, "deck_companion: lockstep: %s\n", client->error().c_str());
      return kOk;
    }
    const deck::flight::FrameHeader& h = f.header;
    if (!(h.flags & deck::flight::FrameHeader::kFlagLockstep)) {
      std::fprintf(stderr, "deck_companion: lockstep: the stream is not in lockstep\n");
      return kInput;
    }
    if (fault.step >= 0 && step >= fault.step) {
      if (fault.kind == "exit") {
        std::fprintf(stderr, "deck_companion: lockstep: injected exit at step %ld\n", step);
        std::_Exit(kInput);
      }
      while (!g_stop) ::poll(nullptr, 0, 100);  // stall: never answer
      return kInput;
    }
    const bool tick = (h.flags & deck::flight::FrameHeader::kFlagTick) != 0;
    const bool receive_only = (h.flags & deck::flight::FrameHeader::kFlagReceiveOnly) != 0;
    // The time the datagrams of this message arrived (a frame brings none).
    const std::int64_t rx_ns = tick ? h.now_ns : now;
    // Everything the simulator sent before this message, stamped with the step's time.
    while (received < h.mavlink_sent) {
      const std::size_t n = link->Read(rx.data(), rx.size());
      if (n > 0) {
        companion->OnMavlinkBytes(rx.data(), n, rx_ns);
        ++received;
        continue;
      }
      pollfd pfd{link->fd(), POLLIN, 0};
      if (::poll(&pfd, 1, timeout_ms) == 0) {
        std::fprintf(stderr,
                     "deck_companion: lockstep: %llu of %llu MAVLink datagrams after %.1f s\n",
                     static_cast<unsigned long long>(received),
                     static_cast<unsigned long long>(h.mavlink_sent), timeout_s);
        return kInput;
      }
    }
    deck::flight::FrameRelease rel;
    rel.seq = h.seq;
    if (receive_only) {
      rel.mavlink_sent_at_finish = sent->sent();
      rel.done_ns = rx_ns;
    } else if (tick) {
      now = h.now_ns;
      if (h.exposure_ns >= 0) companion->FinishFrame(h.exposure_ns);
      rel.mavlink_sent_at_finish = sent->sent();
      companion->Tick(now);
      rel.done_ns = now;
    } else {
      const std::uint64_t before = counting->frames();
      companion->OnFrame(f.view, h.exposure_ns, h.now_ns);
      rel.mavlink_sent_at_finish = sent->sent();
      rel.done_ns = h.now_ns;
      if (counting->frames() != before && controller->last_pipeline_output()) {
        const deck::sim::PipelineStatus& st = controller->last_pipeline_output()->status;
        rel.ran = 1;
        rel.mission_state = static_cast<std::uint8_t>(st.state);
        rel.abort_reason = static_cast<std::uint8_t>(st.abort_reason);
        rel.trigger = static_cast<std::uint8_t>(st.trigger);
        rel.t_trigger_s = st.t_trigger_s;
        rel.deck_detected = st.deck_detected ? 1 : 0;
      }
    }
    rel.mavlink_sent = sent->sent();
    const deck::flight::CompanionCounters& c = companion->counters();
    rel.setpoints_tx = c.setpoints_tx;
    rel.companion_state = static_cast<std::uint8_t>(companion->state());
    rel.hold_reason = static_cast<std::uint8_t>(companion->hold_reason());
    rel.rx_errors = RxErrors(c.rx);
    client->Release(rel);
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "deck_companion: find the deck in camera frames and land on it through PX4 or "
      "ArduPilot over MAVLink 2 (docs/flight-stack.md). Exit codes: 0 ok, 1 bad usage, "
      "2 camera or link unusable, 3 output not written."};
  std::string autopilot, mode, engage = "", mavlink = "udpin:0.0.0.0:14540", camera, calibration,
                               json_path, controller = "paper";
  std::vector<double> intrinsics;
  double fps = 30.0, duration_s = 0.0, target_kmh = 15.0, target_course_deg = 0.0,
         deck_radius = 0.525, frame_budget_ms = 50.0, camera_timeout_ms = 250.0,
         telemetry_timeout_ms = 300.0, max_h = 8.5, max_v = 2.0, max_yaw_deg_s = -1.0,
         legs_below_body_m = 0.15, command_latency_ms = 60.0;
  int width = 640, height = 360;
  bool verbose = false, lockstep = false;
  double engage_after_s = -1.0, lockstep_timeout_s = 10.0;
  std::vector<double> camera_offset;
  LockstepFault fault;
  app.add_option("--autopilot", autopilot,
                 "px4 or ardupilot (sets LANDING_TARGET semantics, modes)")
      ->required()
      ->check(CLI::IsMember({"px4", "ardupilot"}));
  app.add_option("--mode", mode,
                 "precland (the autopilot lands on LANDING_TARGET) or servo "
                 "(deck flies: velocity set-points, gimbal)")
      ->required()
      ->check(CLI::IsMember({"precland", "servo"}));
  app.add_option("--engage", engage,
                 "auto: deck requests OFFBOARD/GUIDED (servo) or "
                 "PRECLAND/LAND (precland); pilot: wait for it "
                 "(default: auto for servo, pilot for precland)")
      ->check(CLI::IsMember({"auto", "pilot"}));
  app.add_option("--mavlink", mavlink, "udpin:HOST:PORT, udpout:HOST:PORT or serial:DEV:BAUD")
      ->capture_default_str();
  app.add_option("--camera", camera,
                 "camera index (V4L2), GStreamer pipeline (contains '!'), "
                 "video file, folder of images, or tcp://HOST:PORT "
                 "(deck frame stream)")
      ->required();
  app.add_option("--fps", fps, "frame rate of a folder or video file")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 240.0));
  app.add_option("--calibration", calibration,
                 "OpenCV calibration file (camera_matrix, "
                 "image_width, image_height)")
      ->check(CLI::ExistingFile);
  app.add_option("--intrinsics", intrinsics, "fx fy cx cy, px (default 380 380 320 180)")
      ->expected(4);
  app.add_option("--width", width, "frame width, px")->capture_default_str();
  app.add_option("--height", height, "frame height, px")->capture_default_str();
  app.add_option("--controller", controller,
                 "the controller: paper (DeckTracker -> IBVS + gimbal law -> mission) or ours "
                 "(DeckTracker -> deck motion estimator -> rendezvous guidance, soft descent, "
                 "go-around; docs/control.md)")
      ->capture_default_str()
      ->check(CLI::IsMember({"paper", "ours"}));
  app.add_option("--legs-below-body", legs_below_body_m,
                 "ours: how far the landing legs reach below the body origin, m")
      ->capture_default_str()
      ->check(CLI::Range(0.01, 2.0));
  app.add_option("--command-latency-ms", command_latency_ms,
                 "ours: the autopilot's latency from set-point to response, ms (its estimate is "
                 "predicted over it)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1000.0));
  app.add_option("--target-speed-kmh", target_kmh, "ground vehicle speed, known a priori")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 200.0));
  app.add_option("--target-course-deg", target_course_deg,
                 "its direction of travel in the local frame, from north, clockwise")
      ->capture_default_str();
  app.add_option("--deck-radius", deck_radius, "outer radius of the deck's ring, m")
      ->capture_default_str();
  app.add_option("--frame-budget-ms", frame_budget_ms, "a frame later than this is an overrun")
      ->capture_default_str();
  app.add_option("--camera-timeout-ms", camera_timeout_ms, "no frame this long: hold")
      ->capture_default_str();
  app.add_option("--telemetry-timeout-ms", telemetry_timeout_ms,
                 "no ATTITUDE/LOCAL_POSITION_NED "
                 "this long: hold")
      ->capture_default_str();
  app.add_option("--max-horizontal", max_h, "limit of every velocity set-point, m/s")
      ->capture_default_str();
  app.add_option("--max-vertical", max_v, "limit of every vertical set-point, m/s")
      ->capture_default_str();
  app.add_option("--engage-after", engage_after_s,
                 "seconds of set-point streaming before the mode request (default 1)")
      ->check(CLI::Range(0.0, 60.0));
  app.add_option("--camera-offset", camera_offset,
                 "camera centre in the body frame (FRD), x y z, m (default 0.10 0 0.10)")
      ->expected(3);
  app.add_flag("--lockstep", lockstep,
               "run in lockstep with a simulator on the frame stream (tcp:// camera; the "
               "simulator's clock, see docs/flight-stack.md)");
  app.add_option("--lockstep-timeout", lockstep_timeout_s,
                 "lockstep: give up when the simulator is silent this long, s")
      ->capture_default_str()
      ->check(CLI::Range(0.1, 600.0));
  app.add_option("--lockstep-fault", fault.kind,
                 "lockstep fault injection for tests: stall (stop answering) or exit")
      ->check(CLI::IsMember({"stall", "exit"}));
  app.add_option("--lockstep-fault-step", fault.step,
                 "lockstep: inject the fault at this message (frame or tick), from 0");
  app.add_option("--max-yaw-rate", max_yaw_deg_s,
                 "limit of every yaw-rate set-point, deg/s (default 57.3)")
      ->check(CLI::Range(1.0, 720.0));
  app.add_option("--duration", duration_s, "stop after this many seconds (0: until Ctrl-C)");
  app.add_option("--json", json_path, "write the counters and latencies here on exit");
  app.add_flag("-v,--verbose", verbose, "print state changes");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? kOk : kUsage;
  }

  deck::flight::CompanionParams cp = deck::flight::CompanionParams::For(
      autopilot == "px4" ? deck::flight::AutopilotProfile::kPx4
                         : deck::flight::AutopilotProfile::kArduPilot,
      mode == "servo" ? deck::flight::CompanionMode::kVisualServoing
                      : deck::flight::CompanionMode::kPrecisionLanding);
  if (!engage.empty())
    cp.engage =
        engage == "auto" ? deck::flight::EngagePolicy::kAuto : deck::flight::EngagePolicy::kPilot;
  cp.camera = deck::CameraIntrinsics{380.0, 380.0, 320.0, 180.0, width, height};
  if (intrinsics.size() == 4)
    cp.camera = {intrinsics[0], intrinsics[1], intrinsics[2], intrinsics[3], width, height};
  if (!calibration.empty()) {
    const deck::Status s = LoadCalibration(calibration, &cp.camera);
    if (!s.ok()) {
      std::fprintf(stderr, "deck_companion: %s\n", s.message().c_str());
      return kInput;
    }
  }
  cp.deck_radius_m = deck_radius;
  cp.target_speed_m_s = target_kmh / 3.6;
  cp.target_course_rad = target_course_deg * M_PI / 180.0;
  cp.frame_budget_s = frame_budget_ms * 1e-3;
  cp.camera_timeout_s = camera_timeout_ms * 1e-3;
  cp.telemetry_timeout_s = telemetry_timeout_ms * 1e-3;
  cp.limits.max_horizontal_m_s = max_h;
  cp.limits.max_vertical_m_s = max_v;
  if (max_yaw_deg_s > 0) cp.limits.max_yaw_rate_rad_s = max_yaw_deg_s * M_PI / 180.0;
  if (engage_after_s >= 0) cp.engage_after_s = engage_after_s;
  if (camera_offset.size() == 3)
    cp.t_body_cam_m = {camera_offset[0], camera_offset[1], camera_offset[2]};
  if (!fault.kind.empty() && fault.step < 0) fault.step = 0;
  std::string why;
  if (!cp.IsValid(&why)) {
    std::fprintf(stderr, "deck_companion: %s\n", why.c_str());
    return kUsage;
  }
  // The paper pipeline with the in-process simulator's tuning (deck 2.2 m behind the front of
  // the vehicle, legs 0.15 m below the body origin).
  deck::flight::PaperControllerParams pp = deck::flight::PaperControllerParams::Default();
  pp.ibvs.deck_radius_m = deck_radius;
  pp.ibvs.t_body_cam_m = cp.t_body_cam_m;
  pp.ibvs.limits.max_horizontal_m_s = std::min(pp.ibvs.limits.max_horizontal_m_s, max_h);
  pp.mission.max_horizontal_m_s = std::min(pp.mission.max_horizontal_m_s, max_h);
  pp.mission.max_vertical_m_s = std::min(pp.mission.max_vertical_m_s, max_v);
  std::unique_ptr<deck::flight::Controller> ctl;
  if (controller == "ours") {
    // Ours with the in-process simulator's tuning (deck::sim::OursParamsFor) for this vehicle.
    deck::sim::PipelineSetup setup;
    setup.K = cp.camera;
    setup.deck.ring_outer_radius_m = deck_radius;
    setup.t_body_cam_m = cp.t_body_cam_m;
    setup.gimbal_search_pitch_rad = pp.hover_pitch_rad;
    ctl = deck::flight::OursController::Create(
        deck::flight::OursController::DefaultParams(target_kmh, legs_below_body_m,
                                                    1e-3 * command_latency_ms),
        setup, &why);
  } else {
    ctl = deck::flight::PaperController::Create(pp, cp.camera, &why);
  }
  if (!ctl) {
    std::fprintf(stderr, "deck_companion: controller: %s\n", why.c_str());
    return kUsage;
  }

  deck::flight::MavlinkLink link;
  deck::Status s = link.Open(mavlink);
  if (!s.ok()) {
    std::fprintf(stderr, "deck_companion: %s\n", s.message().c_str());
    return kInput;
  }
  const bool stream = camera.rfind("tcp://", 0) == 0;
  if (lockstep && !stream) {
    std::fprintf(stderr, "deck_companion: --lockstep needs a tcp:// frame stream as --camera\n");
    return kUsage;
  }
  deck::flight::FrameStreamClient client;
  CvSource cv_source;
  s = stream ? client.Connect(camera, width, height) : cv_source.Open(camera, fps);
  if (!s.ok()) {
    std::fprintf(stderr, "deck_companion: %s\n", s.message().c_str());
    return kInput;
  }
  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);

  if (lockstep) {
    CountingLink sent(&link);
    CountingController counting(ctl.get());
    deck::flight::Companion companion(cp, &counting, &sent);
    const int rc = RunLockstep(&companion, &counting, ctl.get(), &link, &sent, &client,
                               lockstep_timeout_s, fault, verbose);
    if (verbose)
      std::fprintf(stderr, "deck_companion: lockstep: %s, hold %s, %llu frames, %llu set-points\n",
                   deck::flight::ToString(companion.state()),
                   deck::flight::ToString(companion.hold_reason()),
                   static_cast<unsigned long long>(companion.counters().frames),
                   static_cast<unsigned long long>(companion.counters().setpoints_tx));
    return rc;
  }
  deck::flight::Companion companion(cp, ctl.get(), &link);
  Latency frame_to_output, processing;
  std::vector<std::uint8_t> rx(4096);
  cv::Mat gray;
  const std::int64_t t0 = deck::flight::MonotonicNowNs();
  deck::flight::CompanionState last_state = companion.state();
  std::int64_t t_done = -1;
  while (!g_stop) {
    std::int64_t now = deck::flight::MonotonicNowNs();
    if (duration_s > 0 && now - t0 > static_cast<std::int64_t>(duration_s * 1e9)) break;
    if (t_done >= 0 && now - t_done > 2'000'000'000) break;
    pollfd fds[2] = {{link.fd(), POLLIN, 0}, {stream ? client.fd() : -1, POLLIN, 0}};
    int wait_ms = 5;
    if (!stream)
      wait_ms =
          static_cast<int>(std::clamp<std::int64_t>((cv_source.next_ns() - now) / 1'000'000, 0, 5));
    ::poll(fds, 2, wait_ms);
    now = deck::flight::MonotonicNowNs();
    for (std::size_t n; (n = link.Read(rx.data(), rx.size())) > 0;)
      companion.OnMavlinkBytes(rx.data(), n, now);
    deck::flight::StreamFrame f;
    std::int64_t exposure = 0;
    bool have = false;
    deck::ImageView view;
    if (stream) {
      have = client.Poll(&f);
      if (have) {
        exposure = f.header.exposure_ns;
        view = f.view;
      }
    } else if (cv_source.Next(now, &gray, &exposure)) {
      if (gray.cols == width && gray.rows == height) {
        have = true;
        view = deck::ViewOf(gray);
      }
    }
    if (have) {
      const std::int64_t arrival = deck::flight::MonotonicNowNs();
      companion.OnFrame(view, std::min(exposure, arrival), arrival);
      const std::int64_t done = deck::flight::MonotonicNowNs();
      companion.FinishFrame(done);
      processing.Add((done - arrival) * 1e-6);
      frame_to_output.Add((done - exposure) * 1e-6);
      if (stream) client.Release(f.header.seq, companion.counters().tx.packets, done);
    }
    companion.Tick(deck::flight::MonotonicNowNs());
    if (stream && !client.connected() && companion.state() != deck::flight::CompanionState::kHold) {
      // The camera is gone; the companion's camera timeout holds (keep servicing MAVLink).
    }
    if (companion.state() != last_state) {
      if (verbose)
        std::fprintf(stderr, "deck_companion: %s -> %s%s%s\n", deck::flight::ToString(last_state),
                     deck::flight::ToString(companion.state()),
                     companion.state() == deck::flight::CompanionState::kHold ? ": " : "",
                     companion.state() == deck::flight::CompanionState::kHold
                         ? deck::flight::ToString(companion.hold_reason())
                         : "");
      last_state = companion.state();
      if (last_state == deck::flight::CompanionState::kDone) t_done = now;
    }
  }

  const deck::flight::CompanionCounters& c = companion.counters();
  const double run_s = (deck::flight::MonotonicNowNs() - t0) * 1e-9;
  nlohmann::json j = {
      {"autopilot", autopilot},
      {"mode", mode},
      {"controller", ctl->name()},
      {"state", deck::flight::ToString(companion.state())},
      {"hold_reason", deck::flight::ToString(companion.hold_reason())},
      {"run_s", run_s},
      {"frames", c.frames},
      {"frames_deck", c.frames_deck},
      {"frames_rejected", c.frames_rejected},
      {"overruns", c.overruns},
      {"setpoints_tx", c.setpoints_tx},
      {"landing_targets_tx", c.landing_targets_tx},
      {"gimbal_tx", c.gimbal_tx},
      {"statustext_tx", c.statustext_tx},
      {"heartbeats_rx", c.heartbeats_rx},
      {"timesync",
       {{"converged", companion.timesync().converged()},
        {"offset_ns", companion.timesync().offset_ns()},
        {"rtt_ns", companion.timesync().rtt_ns()}}},
      {"rx",
       {{"packets", c.rx.packets},
        {"bad_crc", c.rx.bad_crc},
        {"unknown_msgid", c.rx.unknown_msgid},
        {"unexpected", c.rx.unexpected},
        {"foreign", c.rx.foreign},
        {"invalid_fields", c.rx.invalid_fields},
        {"seq_gaps", c.rx.seq_gaps},
        {"used", c.rx.used}}},
      {"tx",
       {{"packets", c.tx.packets}, {"guarded", c.tx.guarded}, {"send_errors", link.send_errors()}}},
      {"frame_to_output", frame_to_output.Json()},
      {"processing", processing.Json()},
  };
  if (stream) j["stream"] = {{"frames", client.frames()}, {"dropped", client.dropped()}};
  std::fprintf(
      stderr,
      "deck_companion: %s after %.1f s: %llu frames (%llu with the deck), %llu set-points, "
      "%llu landing targets, frame to output median %.1f ms%s%s\n",
      deck::flight::ToString(companion.state()), run_s, static_cast<unsigned long long>(c.frames),
      static_cast<unsigned long long>(c.frames_deck),
      static_cast<unsigned long long>(c.setpoints_tx),
      static_cast<unsigned long long>(c.landing_targets_tx),
      j["frame_to_output"]["median_ms"].get<double>(),
      companion.state() == deck::flight::CompanionState::kHold ? ", hold: " : "",
      companion.state() == deck::flight::CompanionState::kHold
          ? deck::flight::ToString(companion.hold_reason())
          : "");
  if (!json_path.empty()) {
    std::ofstream out(json_path);
    out << j.dump(2) << "\n";
    if (!out) {
      std::fprintf(stderr, "deck_companion: cannot write %s\n", json_path.c_str());
      return kOutput;
    }
  }
  return kOk;
}
