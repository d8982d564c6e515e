#include "device/sick/cola_client.hpp"

#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "core/error.hpp"

namespace helix::sick {

namespace {

using Clock = std::chrono::steady_clock;

int remaining_ms(Clock::time_point deadline) {
  const auto left =
      std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
  return left > 0 ? static_cast<int>(left) : 0;
}

bool starts_with(std::span<const std::uint8_t> p, std::string_view s) {
  return p.size() >= s.size() && std::memcmp(p.data(), s.data(), s.size()) == 0;
}

}  // namespace

std::vector<std::uint8_t> Command::payload() const {
  std::vector<std::uint8_t> p(method.begin(), method.end());
  p.push_back(' ');
  p.insert(p.end(), name.begin(), name.end());
  if (!arguments.empty()) {
    p.push_back(' ');
    p.insert(p.end(), arguments.begin(), arguments.end());
  }
  return p;
}

std::string Command::answer_method() const {
  if (method == "sRN") return "sRA";
  if (method == "sWN") return "sWA";
  if (method == "sMN") return "sAN";
  if (method == "sEN") return "sEA";
  return method;
}

std::string describe_payload(std::span<const std::uint8_t> p, std::size_t max_bytes) {
  static constexpr char kHex[] = "0123456789abcdef";
  std::string s;
  for (std::size_t i = 0; i < p.size() && i < max_bytes; ++i) {
    const std::uint8_t c = p[i];
    if (c >= 0x20 && c < 0x7f) {
      s += static_cast<char>(c);
    } else {
      s += "\\x";
      s += kHex[c >> 4];
      s += kHex[c & 15];
    }
  }
  if (p.size() > max_bytes) s += "...";
  return s;
}

ColaClient::~ColaClient() {
  close();
}

void ColaClient::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

void ColaClient::connect(const std::string& host, int port, std::chrono::milliseconds timeout) {
  close();
  const std::string where = host + ":" + std::to_string(port);
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* found = nullptr;
  if (const int rc = ::getaddrinfo(host.c_str(), std::to_string(port).c_str(), &hints, &found);
      rc != 0)
    throw Error::device(where, std::string("cannot resolve the host: ") + ::gai_strerror(rc));
  std::string why = "no address";
  const auto deadline = Clock::now() + timeout;
  for (addrinfo* a = found; a != nullptr && fd_ < 0; a = a->ai_next) {
    const int fd = ::socket(a->ai_family, a->ai_socktype | SOCK_CLOEXEC, a->ai_protocol);
    if (fd < 0) {
      why = std::strerror(errno);
      continue;
    }
    // Non-blocking connect so the timeout holds; the socket stays non-blocking (poll decides).
    ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) | O_NONBLOCK);
    int rc = ::connect(fd, a->ai_addr, a->ai_addrlen);
    if (rc != 0 && errno == EINPROGRESS) {
      pollfd pfd{fd, POLLOUT, 0};
      rc = ::poll(&pfd, 1, remaining_ms(deadline));
      int err = 0;
      socklen_t len = sizeof err;
      if (rc == 1 && ::getsockopt(fd, SOL_SOCKET, SO_ERROR, &err, &len) == 0 && err == 0) {
        rc = 0;
      } else {
        why = rc == 0 ? "no answer within " + std::to_string(timeout.count()) + " ms"
                      : std::string(std::strerror(err != 0 ? err : errno));
        rc = -1;
      }
    } else if (rc != 0) {
      why = std::strerror(errno);
    }
    if (rc == 0) {
      const int one = 1;
      ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
      fd_ = fd;
    } else {
      ::close(fd);
    }
  }
  ::freeaddrinfo(found);
  if (fd_ < 0) throw Error::device(where, "cannot connect to the scanner: " + why);
  decoder_ = FrameDecoder();
}

bool ColaClient::send(const Command& command) {
  if (fd_ < 0) return false;
  const std::vector<std::uint8_t> frame = encode_frame(command.payload());
  std::size_t sent = 0;
  while (sent < frame.size()) {
    const ssize_t n = ::send(fd_, frame.data() + sent, frame.size() - sent, MSG_NOSIGNAL);
    if (n > 0) {
      sent += static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && (errno == EAGAIN || errno == EINTR)) {
      pollfd pfd{fd_, POLLOUT, 0};
      if (::poll(&pfd, 1, 1000) > 0) continue;
    }
    last_error_ = n < 0 ? std::strerror(errno) : "send failed";
    return false;
  }
  return true;
}

ReadResult ColaClient::read_frame(std::chrono::milliseconds timeout) {
  const auto deadline = Clock::now() + timeout;
  while (true) {
    switch (decoder_.next()) {
      case FrameResult::frame: return ReadResult::frame;
      case FrameResult::bad_checksum: return ReadResult::bad_checksum;
      case FrameResult::bad_start: return ReadResult::bad_start;
      case FrameResult::too_long: return ReadResult::too_long;
      case FrameResult::need_more: break;
    }
    if (fd_ < 0) return ReadResult::closed;
    pollfd pfd{fd_, POLLIN, 0};
    const int rc = ::poll(&pfd, 1, remaining_ms(deadline));
    if (rc == 0) return ReadResult::timeout;
    if (rc < 0) {
      if (errno == EINTR) continue;
      last_error_ = std::strerror(errno);
      return ReadResult::failed;
    }
    const ssize_t n = ::recv(fd_, read_buffer_.data(), read_buffer_.size(), 0);
    if (n == 0) return ReadResult::closed;
    if (n < 0) {
      if (errno == EAGAIN || errno == EINTR) continue;
      last_error_ = std::strerror(errno);
      return errno == ECONNRESET ? ReadResult::closed : ReadResult::failed;
    }
    decoder_.feed(std::span<const std::uint8_t>(read_buffer_.data(), static_cast<std::size_t>(n)));
  }
}

Answer ColaClient::request(const Command& command, std::chrono::milliseconds timeout) {
  Answer a;
  if (!send(command)) {
    a.kind = Answer::Kind::closed;
    return a;
  }
  const std::string expected = command.answer_method() + " " + command.name;
  const auto deadline = Clock::now() + timeout;
  while (true) {
    const ReadResult r = read_frame(std::chrono::milliseconds(remaining_ms(deadline)));
    if (r == ReadResult::timeout) {
      a.kind = Answer::Kind::timeout;
      return a;
    }
    if (r == ReadResult::closed || r == ReadResult::failed || r == ReadResult::too_long) {
      a.kind = Answer::Kind::closed;
      return a;
    }
    if (r != ReadResult::frame) continue;  // a damaged frame: its answer may still come
    const auto p = payload();
    if (starts_with(p, "sSN ")) continue;  // an event telegram, not an answer
    if (starts_with(p, expected) && (p.size() == expected.size() || p[expected.size()] == ' ')) {
      a.kind = Answer::Kind::ok;
      const std::size_t from = std::min(p.size(), expected.size() + 1);
      a.arguments.assign(p.begin() + static_cast<std::ptrdiff_t>(from), p.end());
      return a;
    }
    a.received = describe_payload(p);
    if (starts_with(p, "sFA")) {
      // sFA, an optional space, then the error number (u16).
      std::size_t at = p.size() > 3 && p[3] == ' ' ? 4 : 3;
      if (p.size() >= at + 2) a.error_code = static_cast<std::uint16_t>((p[at] << 8) | p[at + 1]);
      a.kind = Answer::Kind::refused;
      return a;
    }
    a.kind = Answer::Kind::unexpected;
    return a;
  }
}

}  // namespace helix::sick
