#include "device/sick_emulator.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "io/sensors/sick_cola_frame.hpp"

namespace helix::sick::testing {

namespace {

std::vector<std::uint8_t> from_hex(const std::string& colon_hex) {
  std::vector<std::uint8_t> out;
  for (std::size_t i = 0; i + 1 < colon_hex.size(); i += 3)
    out.push_back(static_cast<std::uint8_t>(std::stoi(colon_hex.substr(i, 2), nullptr, 16)));
  return out;
}

std::string text_of(const std::vector<std::uint8_t>& p, std::size_t n) {
  return std::string(p.begin(), p.begin() + static_cast<std::ptrdiff_t>(std::min(n, p.size())));
}

/// "sRN FirmwareVersion ..." → {"sRN", "FirmwareVersion"}.
std::pair<std::string, std::string> method_and_name(const std::vector<std::uint8_t>& p) {
  const std::string head = text_of(p, 64);
  const std::string method = head.substr(0, 3);
  std::string name;
  for (std::size_t i = 4; i < head.size() && head[i] != ' ' && head[i] >= 0x21 && head[i] < 0x7f;
       ++i)
    name += head[i];
  return {method, name};
}

std::string answer_method(const std::string& request_method) {
  if (request_method == "sRN") return "sRA";
  if (request_method == "sWN") return "sWA";
  if (request_method == "sMN") return "sAN";
  if (request_method == "sEN") return "sEA";
  return "";
}

bool send_all(int fd, const std::vector<std::uint8_t>& bytes, std::size_t n) {
  std::size_t sent = 0;
  while (sent < n) {
    const ssize_t k = ::send(fd, bytes.data() + sent, n - sent, MSG_NOSIGNAL);
    if (k <= 0) return false;
    sent += static_cast<std::size_t>(k);
  }
  return true;
}

}  // namespace

RecordedConversation load_conversation(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  const nlohmann::json segments = nlohmann::json::parse(in);
  RecordedConversation c;
  FrameDecoder decoder;
  for (const auto& s : segments) {
    decoder.feed(from_hex(s.at("_source").at("layers").at("tcp").at("tcp.payload")));
    for (FrameResult r = decoder.next(); r != FrameResult::need_more; r = decoder.next()) {
      if (r != FrameResult::frame) throw std::runtime_error(path + ": a damaged frame");
      const std::vector<std::uint8_t> p(decoder.payload().begin(), decoder.payload().end());
      const auto [method, name] = method_and_name(p);
      if (method == "sSN") {
        if (name == "LMDscandata") c.telegrams.push_back(p);
      } else if (!answer_method(method).empty()) {
        c.requests.push_back(p);
      } else {
        c.answers.emplace(method + " " + name, p);
      }
    }
  }
  return c;
}

SickEmulator::SickEmulator(RecordedConversation conversation, EmulatorScript script)
    : conversation_(std::move(conversation)), script_(std::move(script)) {
  listen_fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  addr.sin_port = 0;  // ephemeral
  socklen_t len = sizeof addr;
  if (listen_fd_ < 0 || ::bind(listen_fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0 ||
      ::listen(listen_fd_, 4) != 0 ||
      ::getsockname(listen_fd_, reinterpret_cast<sockaddr*>(&addr), &len) != 0)
    throw std::runtime_error("sick emulator: cannot listen on 127.0.0.1");
  port_ = ntohs(addr.sin_port);
  thread_ = std::thread([this] { serve(); });
}

SickEmulator::~SickEmulator() {
  quit_ = true;
  if (thread_.joinable()) thread_.join();
  ::close(listen_fd_);
}

std::string SickEmulator::spec(const std::string& options) const {
  return "sick:127.0.0.1:" + std::to_string(port_) + (options.empty() ? "" : "?" + options);
}

std::vector<std::string> SickEmulator::requests() const {
  std::lock_guard lock(mutex_);
  return requests_;
}

void SickEmulator::serve() {
  while (!quit_) {
    pollfd pfd{listen_fd_, POLLIN, 0};
    if (::poll(&pfd, 1, 50) <= 0) continue;
    const int fd = ::accept4(listen_fd_, nullptr, nullptr, SOCK_CLOEXEC);
    if (fd < 0) continue;
    converse(fd);
    ::close(fd);
  }
}

void SickEmulator::converse(int fd) {
  FrameDecoder decoder;
  std::vector<std::uint8_t> buffer(1 << 16);
  bool streaming = false, silent = false;
  std::size_t next = 0;  // next telegram to stream
  while (!quit_) {
    // While streaming, poll without waiting so telegrams flow; otherwise wait for requests.
    pollfd pfd{fd, POLLIN, 0};
    const int ready = ::poll(&pfd, 1, streaming && !silent ? 0 : 20);
    if (ready > 0) {
      const ssize_t n = ::recv(fd, buffer.data(), buffer.size(), 0);
      if (n <= 0) return;  // the client left
      decoder.feed(std::span<const std::uint8_t>(buffer.data(), static_cast<std::size_t>(n)));
      for (FrameResult r = decoder.next(); r != FrameResult::need_more; r = decoder.next()) {
        if (r != FrameResult::frame) continue;
        const std::vector<std::uint8_t> p(decoder.payload().begin(), decoder.payload().end());
        const auto [method, name] = method_and_name(p);
        {
          std::lock_guard lock(mutex_);
          requests_.push_back(method + " " + name);
        }
        std::vector<std::uint8_t> answer;
        const std::string key = answer_method(method) + " " + name;
        if (auto it = script_.replace_answer.find(name); it != script_.replace_answer.end()) {
          answer = it->second;
        } else if (script_.refuse.count(name) > 0 || !conversation_.answers.count(key)) {
          // sFA and an error number: 2 = unknown method or variable index.
          answer = {'s', 'F', 'A', ' ', 0x00, 0x02};
        } else if (method == "sEN" && name == "LMDscandata") {
          const bool on = p.size() > 16 && p.back() == 1;
          answer = std::vector<std::uint8_t>(key.begin(), key.end());
          answer.push_back(' ');
          answer.push_back(on ? 1 : 0);
          streaming = on;
        } else {
          answer = conversation_.answers.at(key);
        }
        if (!send_all(fd, encode_frame(answer), encode_frame(answer).size())) return;
      }
    }
    if (!streaming || silent || next >= conversation_.telegrams.size()) continue;
    const int index = static_cast<int>(next);
    if (index == script_.stall_after) {
      silent = true;
      continue;
    }
    if (index == script_.close_after) return;
    std::vector<std::uint8_t> frame = encode_frame(conversation_.telegrams[next++]);
    if (index == script_.leave_out_at) continue;
    if (index == script_.corrupt_checksum_at) frame.back() ^= 0x5a;
    if (index == script_.truncate_at) {
      send_all(fd, frame, frame.size() / 2);
      ++sent_;
      return;
    }
    if (!send_all(fd, frame, frame.size())) return;
    ++sent_;
  }
}

}  // namespace helix::sick::testing
