// POSIX sockets and serial ports for the companion's links.
#include "deck/flight/transport.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <termios.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace deck::flight {
namespace {

constexpr std::uint32_t kFrameMagic = 0x53464B44;    // "DKFS" little-endian
constexpr std::uint32_t kReleaseMagic = 0x52464B44;  // "DKFR"

template <typename T>
void Put(std::uint8_t* p, T v) {
  for (std::size_t i = 0; i < sizeof(T); ++i)
    p[i] = static_cast<std::uint8_t>(static_cast<std::uint64_t>(v) >> (8 * i));
}
template <typename T>
T Get(const std::uint8_t* p) {
  std::uint64_t v = 0;
  for (std::size_t i = 0; i < sizeof(T); ++i) v |= static_cast<std::uint64_t>(p[i]) << (8 * i);
  return static_cast<T>(v);
}

// "HOST:PORT" (IPv4 or localhost) -> sockaddr_in.
bool ParseHostPort(const std::string& s, sockaddr_in* out, std::string* why) {
  const std::size_t colon = s.rfind(':');
  if (colon == std::string::npos) {
    *why = "expected HOST:PORT";
    return false;
  }
  std::string host = s.substr(0, colon);
  const std::string port = s.substr(colon + 1);
  char* end = nullptr;
  const long p = std::strtol(port.c_str(), &end, 10);
  if (port.empty() || *end != '\0' || p < 0 || p > 65535) {
    *why = "bad port '" + port + "'";
    return false;
  }
  if (host == "localhost" || host.empty()) host = "127.0.0.1";
  std::memset(out, 0, sizeof(*out));
  out->sin_family = AF_INET;
  out->sin_port = htons(static_cast<std::uint16_t>(p));
  if (inet_pton(AF_INET, host.c_str(), &out->sin_addr) != 1) {
    *why = "bad IPv4 address '" + host + "'";
    return false;
  }
  return true;
}

bool SetNonBlocking(int fd) {
  const int fl = fcntl(fd, F_GETFL, 0);
  return fl >= 0 && fcntl(fd, F_SETFL, fl | O_NONBLOCK) == 0;
}

speed_t BaudConstant(long baud) {
  switch (baud) {
    case 57600:
      return B57600;
    case 115200:
      return B115200;
    case 230400:
      return B230400;
    case 460800:
      return B460800;
    case 500000:
      return B500000;
    case 921600:
      return B921600;
    case 1000000:
      return B1000000;
    case 1500000:
      return B1500000;
    case 2000000:
      return B2000000;
    case 3000000:
      return B3000000;
    default:
      return 0;
  }
}

}  // namespace

std::int64_t MonotonicNowNs() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

// ------------------------------------------------------------------------- MAVLink link ----

MavlinkLink::~MavlinkLink() { Close(); }

void MavlinkLink::Close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  kind_ = Kind::kNone;
  have_peer_ = false;
}

Status MavlinkLink::Open(const std::string& address) {
  Close();
  auto err = [&](const std::string& m) {
    return Status::Error("MAVLink link '" + address + "': " + m);
  };
  std::string why;
  if (address.rfind("udpin:", 0) == 0 || address.rfind("udpout:", 0) == 0) {
    const bool in = address.rfind("udpin:", 0) == 0;
    sockaddr_in addr{};
    if (!ParseHostPort(address.substr(in ? 6 : 7), &addr, &why)) return err(why);
    fd_ = ::socket(AF_INET, SOCK_DGRAM, 0);
    if (fd_ < 0) return err(std::strerror(errno));
    if (in) {
      const int one = 1;
      setsockopt(fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof(one));
      if (::bind(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) != 0) {
        const std::string e = std::strerror(errno);
        Close();
        return err("cannot bind: " + e);
      }
      kind_ = Kind::kUdpIn;
    } else {
      std::memcpy(peer_, &addr, sizeof(addr));
      peer_len_ = sizeof(addr);
      have_peer_ = true;
      kind_ = Kind::kUdpOut;
    }
    const int buf = 1 << 20;
    setsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &buf, sizeof(buf));
    SetNonBlocking(fd_);
    return Status::Ok();
  }
  if (address.rfind("serial:", 0) == 0) {
    const std::string rest = address.substr(7);
    const std::size_t colon = rest.rfind(':');
    const std::string dev = colon == std::string::npos ? rest : rest.substr(0, colon);
    const long baud =
        colon == std::string::npos ? 921600 : std::strtol(rest.c_str() + colon + 1, nullptr, 10);
    const speed_t speed = BaudConstant(baud);
    if (speed == 0) return err("unsupported baud rate " + std::to_string(baud));
    fd_ = ::open(dev.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK);
    if (fd_ < 0) return err("cannot open " + dev + ": " + std::strerror(errno));
    termios t{};
    if (tcgetattr(fd_, &t) != 0) {
      Close();
      return err(dev + " is not a serial port");
    }
    cfmakeraw(&t);
    t.c_cflag |= CLOCAL | CREAD;
    t.c_cflag &= ~CRTSCTS;
    cfsetispeed(&t, speed);
    cfsetospeed(&t, speed);
    if (tcsetattr(fd_, TCSANOW, &t) != 0) {
      Close();
      return err("cannot configure " + dev);
    }
    kind_ = Kind::kSerial;
    have_peer_ = true;
    return Status::Ok();
  }
  return err("expected udpin:HOST:PORT, udpout:HOST:PORT or serial:DEVICE:BAUD");
}

std::size_t MavlinkLink::Read(std::uint8_t* buffer, std::size_t capacity) noexcept {
  if (fd_ < 0 || capacity == 0) return 0;
  if (kind_ == Kind::kSerial) {
    const ssize_t n = ::read(fd_, buffer, capacity);
    return n > 0 ? static_cast<std::size_t>(n) : 0;
  }
  sockaddr_storage from{};
  socklen_t len = sizeof(from);
  const ssize_t n = ::recvfrom(fd_, buffer, capacity, 0, reinterpret_cast<sockaddr*>(&from), &len);
  if (n <= 0) return 0;
  if (kind_ == Kind::kUdpIn) {  // reply to whoever spoke last
    std::memcpy(peer_, &from, std::min<std::size_t>(len, sizeof(peer_)));
    peer_len_ = len;
    have_peer_ = true;
  }
  return static_cast<std::size_t>(n);
}

int MavlinkLink::local_port() const noexcept {
  if (fd_ < 0 || kind_ == Kind::kSerial) return 0;
  sockaddr_in addr{};
  socklen_t len = sizeof(addr);
  if (getsockname(fd_, reinterpret_cast<sockaddr*>(&addr), &len) != 0) return 0;
  return ntohs(addr.sin_port);
}

void MavlinkLink::Write(const std::uint8_t* data, std::size_t size) noexcept {
  if (fd_ < 0 || !have_peer_) {
    ++send_errors_;
    return;
  }
  ssize_t n;
  if (kind_ == Kind::kSerial) {
    n = ::write(fd_, data, size);
  } else {
    n = ::sendto(fd_, data, size, MSG_DONTWAIT, reinterpret_cast<const sockaddr*>(peer_),
                 peer_len_);
  }
  if (n != static_cast<ssize_t>(size)) ++send_errors_;
}

// ------------------------------------------------------------------------- frame stream ----

void FrameHeader::Encode(std::uint8_t out[kSize]) const noexcept {
  std::memset(out, 0, kSize);
  Put<std::uint32_t>(out + 0, kFrameMagic);
  Put<std::uint16_t>(out + 4, 1);
  Put<std::uint16_t>(out + 6, static_cast<std::uint16_t>(kSize));
  Put<std::uint64_t>(out + 8, seq);
  Put<std::int64_t>(out + 16, exposure_ns);
  Put<std::uint32_t>(out + 24, width);
  Put<std::uint32_t>(out + 28, height);
  Put<std::uint32_t>(out + 32, stride);
  Put<std::uint32_t>(out + 36, format);
  Put<std::uint32_t>(out + 40, payload);
  Put<std::uint32_t>(out + 44, flags);
  Put<std::uint64_t>(out + 48, mavlink_sent);
  Put<std::int64_t>(out + 56, now_ns);
}

bool FrameHeader::Decode(const std::uint8_t in[kSize]) noexcept {
  if (Get<std::uint32_t>(in) != kFrameMagic || Get<std::uint16_t>(in + 4) != 1 ||
      Get<std::uint16_t>(in + 6) != kSize)
    return false;
  seq = Get<std::uint64_t>(in + 8);
  exposure_ns = Get<std::int64_t>(in + 16);
  width = Get<std::uint32_t>(in + 24);
  height = Get<std::uint32_t>(in + 28);
  stride = Get<std::uint32_t>(in + 32);
  format = Get<std::uint32_t>(in + 36);
  payload = Get<std::uint32_t>(in + 40);
  flags = Get<std::uint32_t>(in + 44);
  mavlink_sent = Get<std::uint64_t>(in + 48);
  now_ns = Get<std::int64_t>(in + 56);
  const bool tick = (flags & kFlagTick) != 0;
  return format == 1 && width > 0 && height > 0 && width <= 16384 && height <= 16384 &&
         stride >= width && stride <= 65536 &&
         (tick
              ? payload == 0
              : static_cast<std::uint64_t>(payload) == static_cast<std::uint64_t>(stride) * height);
}

void FrameRelease::Encode(std::uint8_t out[kSize]) const noexcept {
  std::memset(out, 0, kSize);
  Put<std::uint32_t>(out + 0, kReleaseMagic);
  Put<std::uint16_t>(out + 4, 2);
  Put<std::uint64_t>(out + 8, seq);
  Put<std::uint64_t>(out + 16, mavlink_sent);
  Put<std::int64_t>(out + 24, done_ns);
  Put<std::uint64_t>(out + 32, mavlink_sent_at_finish);
  Put<std::uint64_t>(out + 40, setpoints_tx);
  std::uint64_t bits = 0;
  std::memcpy(&bits, &t_trigger_s, sizeof(bits));
  Put<std::uint64_t>(out + 48, bits);
  const std::uint8_t b[7] = {mission_state, abort_reason,    trigger,    deck_detected,
                             ran,           companion_state, hold_reason};
  std::memcpy(out + 56, b, sizeof(b));
  Put<std::uint64_t>(out + 64, rx_errors);
}

bool FrameRelease::Decode(const std::uint8_t in[kSize]) noexcept {
  if (Get<std::uint32_t>(in) != kReleaseMagic || Get<std::uint16_t>(in + 4) != 2) return false;
  seq = Get<std::uint64_t>(in + 8);
  mavlink_sent = Get<std::uint64_t>(in + 16);
  done_ns = Get<std::int64_t>(in + 24);
  mavlink_sent_at_finish = Get<std::uint64_t>(in + 32);
  setpoints_tx = Get<std::uint64_t>(in + 40);
  const std::uint64_t bits = Get<std::uint64_t>(in + 48);
  std::memcpy(&t_trigger_s, &bits, sizeof(bits));
  mission_state = in[56];
  abort_reason = in[57];
  trigger = in[58];
  deck_detected = in[59];
  ran = in[60];
  companion_state = in[61];
  hold_reason = in[62];
  rx_errors = Get<std::uint64_t>(in + 64);
  return true;
}

FrameStreamClient::~FrameStreamClient() {
  if (fd_ >= 0) ::close(fd_);
}

Status FrameStreamClient::Connect(const std::string& address, int width, int height,
                                  double timeout_s) {
  auto err = [&](const std::string& m) {
    return Status::Error("frame stream '" + address + "': " + m);
  };
  if (address.rfind("tcp://", 0) != 0) return err("expected tcp://HOST:PORT");
  sockaddr_in addr{};
  std::string why;
  if (!ParseHostPort(address.substr(6), &addr, &why)) return err(why);
  if (width <= 0 || height <= 0) return err("bad frame size");
  const std::int64_t deadline = MonotonicNowNs() + static_cast<std::int64_t>(timeout_s * 1e9);
  for (;;) {
    fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
    if (fd_ < 0) return err(std::strerror(errno));
    if (::connect(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) == 0) break;
    const std::string e = std::strerror(errno);
    ::close(fd_);
    fd_ = -1;
    if (MonotonicNowNs() > deadline) return err("cannot connect: " + e);
    usleep(50'000);
  }
  const int one = 1;
  setsockopt(fd_, IPPROTO_TCP, TCP_NODELAY, &one, sizeof(one));
  SetNonBlocking(fd_);
  width_ = width;
  height_ = height;
  buf_.assign(FrameHeader::kSize + static_cast<std::size_t>(width) * height, 0);
  ready_.assign(static_cast<std::size_t>(width) * height, 0);
  have_ = 0;
  header_ok_ = false;
  return Status::Ok();
}

bool FrameStreamClient::Poll(StreamFrame* frame) noexcept {
  if (fd_ < 0) return false;
  bool got = false;
  for (;;) {
    const std::size_t want =
        header_ok_ ? FrameHeader::kSize + pending_.payload : FrameHeader::kSize;
    const ssize_t n = ::recv(fd_, buf_.data() + have_, want - have_, 0);
    if (n == 0 || (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR)) {
      error_ = n == 0 ? "the camera closed the stream" : std::strerror(errno);
      ::close(fd_);
      fd_ = -1;
      break;
    }
    if (n < 0) break;
    have_ += static_cast<std::size_t>(n);
    if (have_ < want) continue;
    if (!header_ok_) {
      if (!pending_.Decode(buf_.data()) || static_cast<int>(pending_.width) != width_ ||
          static_cast<int>(pending_.height) != height_ || pending_.stride != pending_.width) {
        ++rejected_;
        error_ = "bad frame header (wrong magic, version, size or format)";
        ::close(fd_);
        fd_ = -1;
        break;
      }
      header_ok_ = true;
      if (pending_.payload > 0) continue;  // a tick has no pixels: complete now
    }
    // A complete frame: keep only the newest.
    if (got) {
      ++dropped_;
      Release(ready_header_.seq, 0, 0);
    }
    std::memcpy(ready_.data(), buf_.data() + FrameHeader::kSize, pending_.payload);
    ready_header_ = pending_;
    got = true;
    ++frames_;
    have_ = 0;
    header_ok_ = false;
  }
  if (got && frame) {
    frame->header = ready_header_;
    frame->view = ImageView(ready_.data(), width_, height_, width_);
  }
  return got;
}

void FrameStreamClient::Release(std::uint64_t seq, std::uint64_t mavlink_sent,
                                std::int64_t done_ns) noexcept {
  FrameRelease r;
  r.seq = seq;
  r.mavlink_sent = mavlink_sent;
  r.done_ns = done_ns;
  Release(r);
}

void FrameStreamClient::Release(const FrameRelease& release) noexcept {
  if (fd_ < 0) return;
  std::uint8_t b[FrameRelease::kSize];
  release.Encode(b);
  (void)::send(fd_, b, sizeof(b), MSG_NOSIGNAL | MSG_DONTWAIT);
}

FrameStreamServer::~FrameStreamServer() {
  DropClient();
  if (listen_fd_ >= 0) ::close(listen_fd_);
}

Status FrameStreamServer::Listen(const std::string& address) {
  auto err = [&](const std::string& m) {
    return Status::Error("frame stream '" + address + "': " + m);
  };
  if (address.rfind("tcp://", 0) != 0) return err("expected tcp://HOST:PORT");
  sockaddr_in addr{};
  std::string why;
  if (!ParseHostPort(address.substr(6), &addr, &why)) return err(why);
  listen_fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
  if (listen_fd_ < 0) return err(std::strerror(errno));
  const int one = 1;
  setsockopt(listen_fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof(one));
  if (::bind(listen_fd_, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) != 0 ||
      ::listen(listen_fd_, 1) != 0)
    return err(std::string("cannot listen: ") + std::strerror(errno));
  socklen_t len = sizeof(addr);
  getsockname(listen_fd_, reinterpret_cast<sockaddr*>(&addr), &len);
  port_ = ntohs(addr.sin_port);
  SetNonBlocking(listen_fd_);
  return Status::Ok();
}

bool FrameStreamServer::Accept() noexcept {
  if (client_ >= 0) return true;
  if (listen_fd_ < 0) return false;
  client_ = ::accept(listen_fd_, nullptr, nullptr);
  if (client_ < 0) return false;
  const int one = 1;
  setsockopt(client_, IPPROTO_TCP, TCP_NODELAY, &one, sizeof(one));
  rhave_ = 0;
  return true;
}

void FrameStreamServer::DropClient() noexcept {
  if (client_ >= 0) ::close(client_);
  client_ = -1;
}

bool FrameStreamServer::Send(const FrameHeader& header, const std::uint8_t* pixels) noexcept {
  if (client_ < 0) return false;
  std::uint8_t h[FrameHeader::kSize];
  header.Encode(h);
  const std::uint8_t* parts[2] = {h, pixels};
  const std::size_t sizes[2] = {FrameHeader::kSize, header.payload};
  for (int i = 0; i < 2; ++i) {
    std::size_t done = 0;
    while (done < sizes[i]) {
      const ssize_t n = ::send(client_, parts[i] + done, sizes[i] - done, MSG_NOSIGNAL);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        DropClient();
        return false;
      }
      done += static_cast<std::size_t>(n);
    }
  }
  return true;
}

bool FrameStreamServer::ReadRelease(FrameRelease* release, int timeout_ms) noexcept {
  if (client_ < 0) return false;
  for (;;) {
    pollfd pfd{client_, POLLIN, 0};
    const int r = ::poll(&pfd, 1, timeout_ms);
    if (r <= 0) return false;
    const ssize_t n = ::recv(client_, rbuf_ + rhave_, sizeof(rbuf_) - rhave_, MSG_DONTWAIT);
    if (n == 0) {
      DropClient();
      return false;
    }
    if (n < 0) {
      if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR) continue;
      DropClient();
      return false;
    }
    rhave_ += static_cast<std::size_t>(n);
    if (rhave_ == sizeof(rbuf_)) {
      rhave_ = 0;
      if (release && release->Decode(rbuf_)) return true;
      if (!release) return true;
    }
  }
}

}  // namespace deck::flight
