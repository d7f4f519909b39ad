// The companion as its own process, in lockstep over loopback UDP and the frame stream. See
// remote_companion.hpp and deck/flight/transport.hpp (the lockstep protocol).
#include "remote_companion.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

extern char** environ;

namespace deck::sim::internal {
namespace {

std::string Num(double v) {
  char b[40];
  std::snprintf(b, sizeof(b), "%.17g", v);
  return b;
}

// For messages: a few digits.
std::string Short(double v) {
  char b[40];
  std::snprintf(b, sizeof(b), "%.3g", v);
  return b;
}

}  // namespace

RemoteCompanion::~RemoteCompanion() { Stop(); }

bool RemoteCompanion::Fail(const std::string& why) {
  if (error_.empty()) error_ = "companion process: " + why;
  // A companion that failed is not asked again: end it now.
  if (pid_ > 0) {
    ::kill(pid_, SIGKILL);
    ::waitpid(pid_, nullptr, 0);
    pid_ = -1;
  }
  stream_.DropClient();
  return false;
}

// How the child ended ("" while it runs). wait: give it up to a second to end.
std::string RemoteCompanion::ChildStatus(bool wait) {
  if (pid_ <= 0) return "";
  int status = 0;
  pid_t r = 0;
  for (int i = 0; i < (wait ? 100 : 1); ++i) {
    r = ::waitpid(pid_, &status, WNOHANG);
    if (r != 0) break;
    if (wait) ::usleep(10'000);
  }
  if (r <= 0) return "";
  pid_ = -1;
  char b[96];
  if (WIFEXITED(status))
    std::snprintf(b, sizeof(b), "exited with status %d", WEXITSTATUS(status));
  else if (WIFSIGNALED(status))
    std::snprintf(b, sizeof(b), "was killed by signal %d", WTERMSIG(status));
  else
    std::snprintf(b, sizeof(b), "ended (status 0x%x)", status);
  return b;
}

void RemoteCompanion::Stop() {
  stream_.DropClient();  // the companion's end of a run: it exits
  if (pid_ > 0 && ChildStatus(/*wait=*/true).empty() && pid_ > 0) {
    ::kill(pid_, SIGKILL);
    ::waitpid(pid_, nullptr, 0);
  }
  pid_ = -1;
  link_.Close();
}

bool RemoteCompanion::Start(const RemoteCompanionSetup& s) {
  setup_ = s;
  rx_.resize(65536);
  Status st = link_.Open("udpin:127.0.0.1:0");
  if (st.ok()) st = stream_.Listen("tcp://127.0.0.1:0");
  if (!st.ok()) return Fail(st.message());
  const std::string mav = "udpout:127.0.0.1:" + std::to_string(link_.local_port());
  const std::string cam = "tcp://127.0.0.1:" + std::to_string(stream_.port());
  std::vector<std::string> args = {s.executable,
                                   "--autopilot",
                                   s.ardupilot ? "ardupilot" : "px4",
                                   "--mode",
                                   "servo",
                                   "--engage",
                                   "auto",
                                   "--mavlink",
                                   mav,
                                   "--camera",
                                   cam,
                                   "--lockstep",
                                   "--lockstep-timeout",
                                   Num(std::max(1.0, 2.0 * s.timeout_s)),
                                   "--width",
                                   std::to_string(s.width),
                                   "--height",
                                   std::to_string(s.height),
                                   "--intrinsics",
                                   Num(s.fx),
                                   Num(s.fy),
                                   Num(s.cx),
                                   Num(s.cy),
                                   "--target-speed-kmh",
                                   Num(s.target_speed_kmh),
                                   "--target-course-deg",
                                   "0",
                                   "--deck-radius",
                                   Num(s.deck_radius_m),
                                   "--camera-offset",
                                   Num(s.camera_offset_m[0]),
                                   Num(s.camera_offset_m[1]),
                                   Num(s.camera_offset_m[2]),
                                   "--max-horizontal",
                                   Num(s.max_horizontal_m_s),
                                   "--max-vertical",
                                   Num(s.max_vertical_m_s),
                                   "--max-yaw-rate",
                                   Num(s.max_yaw_rate_rad_s * 180.0 / M_PI),
                                   "--engage-after",
                                   Num(s.engage_after_s),
                                   "--controller",
                                   s.controller,
                                   "--legs-below-body",
                                   Num(s.legs_below_body_m),
                                   "--command-latency-ms",
                                   Num(1e3 * s.command_latency_s)};
  if (s.verbose) args.push_back("-v");
  args.insert(args.end(), s.extra_args.begin(), s.extra_args.end());
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  if (!s.verbose) posix_spawn_file_actions_addopen(&fa, 2, "/dev/null", O_WRONLY, 0);
  const int rc = posix_spawn(&pid_, s.executable.c_str(), &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) {
    pid_ = -1;
    return Fail("cannot start '" + s.executable + "': " + std::strerror(rc));
  }
  // Its connection on the frame stream, then its hello on the MAVLink link.
  const int timeout_ms = static_cast<int>(s.timeout_s * 1e3);
  for (int waited = 0; !stream_.Accept(); waited += 2) {
    const std::string end = ChildStatus(false);
    if (!end.empty()) return Fail("'" + s.executable + "' " + end + " before connecting");
    if (waited > timeout_ms)
      return Fail("'" + s.executable + "' did not connect within " + Short(s.timeout_s) + " s");
    ::usleep(2000);
  }
  pollfd pfd{link_.fd(), POLLIN, 0};
  if (::poll(&pfd, 1, timeout_ms) <= 0) return Fail("no hello on the MAVLink link");
  if (link_.Read(rx_.data(), rx_.size()) != 1 || rx_[0] != 0)
    return Fail("the first datagram was not the lockstep hello");
  return true;
}

void RemoteCompanion::SendMavlink(const std::uint8_t* data, std::size_t size) {
  if (failed()) return;
  const std::uint64_t errors = link_.send_errors();
  link_.Write(data, size);
  if (link_.send_errors() != errors) {
    Fail("a MAVLink datagram could not be sent");
    return;
  }
  ++sent_;
}

bool RemoteCompanion::Exchange(const flight::FrameHeader& h, const std::uint8_t* pixels,
                               std::int64_t finish_ns, std::int64_t now_ns,
                               StampedSink* to_autopilot, flight::FrameRelease* rel) {
  if (failed()) return false;
  const std::int64_t wall0 = flight::MonotonicNowNs();
  if (!stream_.Send(h, pixels)) {
    const std::string end = ChildStatus(true);
    return Fail(end.empty() ? "the frame stream broke" : "'" + setup_.executable + "' " + end);
  }
  const int timeout_ms = static_cast<int>(setup_.timeout_s * 1e3);
  if (!stream_.ReadRelease(rel, timeout_ms)) {
    if (stream_.connected())
      return Fail("no answer within " + Short(setup_.timeout_s) +
                  " s (stalled) at t = " + Short(1e-9 * static_cast<double>(now_ns)) + " s");
    const std::string end = ChildStatus(true);
    return Fail(end.empty() ? "closed the frame stream" : "'" + setup_.executable + "' " + end);
  }
  if (rel->seq != h.seq)
    return Fail("answered message " + std::to_string(rel->seq) + " for " + std::to_string(h.seq));
  // Its datagrams, in the order sent (one socket pair on loopback keeps the order).
  const std::uint64_t before = received_;
  while (received_ < rel->mavlink_sent) {
    const std::size_t n = link_.Read(rx_.data(), rx_.size());
    if (n > 0) {
      const bool by_finish = finish_ns >= 0 && received_ < rel->mavlink_sent_at_finish;
      to_autopilot->WriteAt(rx_.data(), n, by_finish ? finish_ns : now_ns);
      ++received_;
      continue;
    }
    pollfd pfd{link_.fd(), POLLIN, 0};
    if (::poll(&pfd, 1, timeout_ms) <= 0)
      return Fail("sent " + std::to_string(rel->mavlink_sent - before) + " MAVLink datagrams, " +
                  std::to_string(received_ - before) + " arrived within " +
                  Short(setup_.timeout_s) + " s");
  }
  const double ms = 1e-6 * static_cast<double>(flight::MonotonicNowNs() - wall0);
  if (pixels) {
    ++frames_;
    frame_wall_ms_ += ms;
    frame_wall_max_ms_ = std::max(frame_wall_max_ms_, ms);
  } else {
    ++ticks_;
    tick_wall_ms_ += ms;
  }
  return true;
}

bool RemoteCompanion::Frame(const ImageView& image, std::int64_t exposure_ns, std::int64_t done_ns,
                            std::int64_t now_ns, StampedSink* to_autopilot,
                            flight::FrameRelease* rel) {
  if (failed()) return false;
  const int w = image.width, hgt = image.height;
  if (w != setup_.width || hgt != setup_.height) return Fail("frame size changed");
  pixels_.resize(static_cast<std::size_t>(w) * hgt);
  for (int r = 0; r < hgt; ++r)
    std::memcpy(&pixels_[static_cast<std::size_t>(r) * w], image.row(r), w);
  flight::FrameHeader h;
  h.seq = seq_++;
  h.exposure_ns = exposure_ns;
  h.width = w;
  h.height = hgt;
  h.stride = w;
  h.payload = static_cast<std::uint32_t>(pixels_.size());
  h.flags = flight::FrameHeader::kFlagLockstep;
  h.mavlink_sent = sent_;
  h.now_ns = done_ns;
  return Exchange(h, pixels_.data(), -1, now_ns, to_autopilot, rel);
}

bool RemoteCompanion::Receive(std::int64_t arrival_ns, std::int64_t stamp_ns,
                              StampedSink* to_autopilot, flight::FrameRelease* rel) {
  if (failed()) return false;
  flight::FrameHeader h;
  h.seq = seq_++;
  h.exposure_ns = -1;
  h.width = static_cast<std::uint32_t>(setup_.width);
  h.height = static_cast<std::uint32_t>(setup_.height);
  h.stride = h.width;
  h.payload = 0;
  h.flags = flight::FrameHeader::kFlagLockstep | flight::FrameHeader::kFlagTick |
            flight::FrameHeader::kFlagReceiveOnly;
  h.mavlink_sent = sent_;
  h.now_ns = arrival_ns;
  return Exchange(h, nullptr, -1, stamp_ns, to_autopilot, rel);
}

bool RemoteCompanion::Tick(std::int64_t now_ns, std::int64_t finish_ns, StampedSink* to_autopilot,
                           flight::FrameRelease* rel) {
  if (failed()) return false;
  flight::FrameHeader h;
  h.seq = seq_++;
  h.exposure_ns = finish_ns;
  h.width = static_cast<std::uint32_t>(setup_.width);
  h.height = static_cast<std::uint32_t>(setup_.height);
  h.stride = h.width;
  h.payload = 0;
  h.flags = flight::FrameHeader::kFlagLockstep | flight::FrameHeader::kFlagTick;
  h.mavlink_sent = sent_;
  h.now_ns = now_ns;
  return Exchange(h, nullptr, finish_ns, now_ns, to_autopilot, rel);
}

}  // namespace deck::sim::internal
