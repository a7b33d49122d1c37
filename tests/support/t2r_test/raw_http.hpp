// Raw HTTP/1.1 over a loopback socket, for tests that must send what no well-behaved client sends (malformed JSON,
// no Content-Length, an oversize body, a stalled request) and read exactly what comes back.
//
//   t2r_test::RawConnection c(port);                         // 127.0.0.1 only
//   c.send("GET /health HTTP/1.1\r\nHost: x\r\n\r\n");
//   t2r_test::RawResponse r = c.read_response();              // status 0 when nothing (complete) arrived
//   CHECK(r.status == 200);
//   CHECK(c.closed_by_peer());                                // after a Connection: close answer
//
// Every read waits at most `timeout`, so a broken server fails the test instead of hanging it.
#pragma once

#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <map>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

namespace t2r_test {

struct RawResponse {
  int status = 0;
  std::map<std::string, std::string> headers;  // names lower-cased
  std::string body;

  nlohmann::json json() const { return nlohmann::json::parse(body, nullptr, false); }
  std::string header(const std::string& lower_name) const {
    auto it = headers.find(lower_name);
    return it == headers.end() ? "" : it->second;
  }
};

class RawConnection {
 public:
  explicit RawConnection(int port, std::chrono::milliseconds timeout = std::chrono::seconds(20)) : m_timeout(timeout) {
    m_fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    addr.sin_port = htons(static_cast<std::uint16_t>(port));
    if (m_fd < 0 || ::connect(m_fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0)
      throw std::runtime_error("cannot connect to 127.0.0.1:" + std::to_string(port));
  }
  ~RawConnection() {
    if (m_fd >= 0) ::close(m_fd);
  }
  RawConnection(const RawConnection&) = delete;
  RawConnection& operator=(const RawConnection&) = delete;

  // False when the peer no longer takes data.
  bool send(const std::string& bytes) {
    std::size_t done = 0;
    while (done < bytes.size()) {
      ssize_t n = ::send(m_fd, bytes.data() + done, bytes.size() - done, MSG_NOSIGNAL);
      if (n <= 0) return false;
      done += static_cast<std::size_t>(n);
    }
    return true;
  }

  // One response with a Content-Length body; status 0 if the connection closed or the time ran out first.
  RawResponse read_response() {
    RawResponse r;
    std::size_t end;
    while ((end = m_buf.find("\r\n\r\n")) == std::string::npos)
      if (!fill()) return r;
    std::string head = m_buf.substr(0, end);
    std::size_t eol = head.find("\r\n");
    std::string status_line = head.substr(0, eol);
    if (status_line.rfind("HTTP/1.1 ", 0) != 0) return r;
    for (std::size_t b = eol; b != std::string::npos && b < head.size();) {
      std::size_t e = head.find("\r\n", b + 2);
      std::string line = head.substr(b + 2, e == std::string::npos ? std::string::npos : e - b - 2);
      b = e;
      std::size_t colon = line.find(':');
      if (colon == std::string::npos) continue;
      std::string name = line.substr(0, colon);
      std::transform(name.begin(), name.end(), name.begin(), [](unsigned char c) { return std::tolower(c); });
      std::string value = line.substr(colon + 1);
      value.erase(0, value.find_first_not_of(' '));
      r.headers[name] = value;
    }
    std::size_t length = r.headers.count("content-length") ? std::stoul(r.headers["content-length"]) : 0;
    while (m_buf.size() < end + 4 + length)
      if (!fill()) return RawResponse{};
    r.body = m_buf.substr(end + 4, length);
    m_buf.erase(0, end + 4 + length);
    r.status = std::stoi(status_line.substr(9, 3));
    return r;
  }

  // True when the peer has closed the connection (end of stream within the timeout, nothing more to read).
  bool closed_by_peer() {
    while (m_buf.empty())
      if (!fill()) return m_eof;
    return false;
  }

 private:
  bool fill() {
    pollfd p{m_fd, POLLIN, 0};
    if (::poll(&p, 1, static_cast<int>(m_timeout.count())) <= 0) return false;
    char tmp[16384];
    ssize_t n = ::recv(m_fd, tmp, sizeof tmp, 0);
    if (n <= 0) {
      m_eof = true;
      return false;
    }
    m_buf.append(tmp, static_cast<std::size_t>(n));
    return true;
  }

  int m_fd = -1;
  std::chrono::milliseconds m_timeout;
  std::string m_buf;
  bool m_eof = false;
};

// A POST with a JSON body and its Content-Length.
inline std::string post(const std::string& path, const std::string& body, const std::string& extra_headers = "") {
  return "POST " + path + " HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/json\r\nContent-Length: " +
         std::to_string(body.size()) + "\r\n" + extra_headers + "\r\n" + body;
}

}  // namespace t2r_test
