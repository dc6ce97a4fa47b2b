#include "vcs/remote/Channel.h"

#include <errno.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

#include <cstring>

#include "vcs/base/Error.h"

namespace mvcs::vcs {

std::optional<Channel::Clock::time_point> Channel::deadline(bool reading, bool* is_request) const {
  std::optional<Clock::time_point> d = connection_deadline_;
  if (is_request) *is_request = false;
  if (reading && request_deadline_ && (!d || *request_deadline_ < *d)) {
    d = request_deadline_;
    if (is_request) *is_request = true;
  }
  return d;
}

void FdChannel::wait_ready(int fd, short events) {
  bool request = false;
  auto d = deadline(events == POLLIN, &request);
  if (!d) return;
  // The socket's own idle timeout (SO_RCVTIMEO/SO_SNDTIMEO), which poll() would outwait.
  timeval tv{};
  socklen_t len = sizeof tv;
  long long idle_ms = -1;
  if (::getsockopt(fd, SOL_SOCKET, events == POLLIN ? SO_RCVTIMEO : SO_SNDTIMEO, &tv, &len) == 0 &&
      (tv.tv_sec || tv.tv_usec))
    idle_ms = (long long)tv.tv_sec * 1000 + tv.tv_usec / 1000;
  auto idle_until = Clock::now() + std::chrono::milliseconds(idle_ms < 0 ? 0 : idle_ms);
  for (;;) {
    auto now = Clock::now();
    auto left = std::chrono::duration_cast<std::chrono::milliseconds>(*d - now).count();
    bool idle_first = idle_ms >= 0 && idle_until < *d;
    if (idle_first) left = std::chrono::duration_cast<std::chrono::milliseconds>(idle_until - now).count();
    pollfd p{fd, events, 0};
    // Past the deadline a write still polls once without waiting: it goes out if it fits.
    int r = left > 0 ? ::poll(&p, 1, int(std::min<long long>(left, 1 << 30))) : events == POLLOUT ? ::poll(&p, 1, 0) : 0;
    if (r > 0) return;
    if (r < 0 && errno == EINTR) continue;
    if (r < 0) throw Error(ErrorCode::Io, std::string("waiting for the remote: ") + std::strerror(errno));
    if (idle_first) throw Error(ErrorCode::Io, "the remote end timed out");
    throw Error(ErrorCode::Io, request ? "the request took longer than the server allows"
                                       : "the connection lasted longer than the server allows");
  }
}

FdChannel::~FdChannel() {
  if (in_ >= 0) ::close(in_);
  if (out_ >= 0 && out_ != in_) ::close(out_);
}

size_t FdChannel::read_some(char* buf, size_t n) {
  for (;;) {
    wait_ready(in_, POLLIN);
    ssize_t r = ::read(in_, buf, n);
    if (r >= 0) {
      read_ += uint64_t(r);
      return size_t(r);
    }
    if (errno == EINTR) continue;
    if (errno == EAGAIN || errno == EWOULDBLOCK) throw Error(ErrorCode::Io, "the remote end timed out");
    throw Error(ErrorCode::Io, std::string("reading from the remote: ") + std::strerror(errno));
  }
}

void FdChannel::write_all(std::string_view bytes) {
  if (out_ < 0) throw Error(ErrorCode::Io, "writing to the remote: stream closed");
  while (!bytes.empty()) {
    wait_ready(out_, POLLOUT);
    ssize_t w = ::send(out_, bytes.data(), bytes.size(), MSG_NOSIGNAL);
    if (w < 0 && errno == ENOTSOCK) w = ::write(out_, bytes.data(), bytes.size());
    if (w < 0) {
      if (errno == EINTR) continue;
      throw Error(ErrorCode::Io, std::string("writing to the remote: ") + std::strerror(errno));
    }
    written_ += uint64_t(w);
    bytes.remove_prefix(size_t(w));
  }
}

void FdChannel::close_write() {
  if (out_ < 0) return;
  if (out_ == in_) {
    ::shutdown(out_, SHUT_WR);
  } else {
    ::close(out_);
  }
  out_ = -1;
}

namespace {

void write_frame(Channel& c, char kind, std::string_view payload) {
  size_t n = payload.size() + 1;
  std::string f;
  f.reserve(4 + n);
  f.push_back(char(n >> 24));
  f.push_back(char(n >> 16));
  f.push_back(char(n >> 8));
  f.push_back(char(n));
  f.push_back(kind);
  f.append(payload);
  c.write_all(f);
}

void read_exact(Channel& c, char* buf, size_t n) {
  while (n) {
    size_t r = c.read_some(buf, n);
    if (r == 0) throw Error(ErrorCode::Refused, "the remote end hung up unexpectedly");
    buf += r;
    n -= r;
  }
}

}  // namespace

void write_text(Channel& c, std::string_view line) { write_frame(c, 'T', line); }
void write_pack_piece(Channel& c, std::string_view bytes) { write_frame(c, 'P', bytes); }
void write_error(Channel& c, std::string_view message) {
  write_frame(c, 'E', message.substr(0, kMaxControlFrame - 16));
}
void write_flush(Channel& c) { c.write_all(std::string_view("\0\0\0\0", 4)); }

Frame read_frame(Channel& c, size_t limit) {
  unsigned char h[4];
  read_exact(c, reinterpret_cast<char*>(h), 4);
  size_t n = (size_t(h[0]) << 24) | (size_t(h[1]) << 16) | (size_t(h[2]) << 8) | size_t(h[3]);
  Frame f;
  if (n == 0) return f;
  if (n - 1 > std::max(limit, kMaxControlFrame))
    throw Error(ErrorCode::Refused, "protocol error: a frame of " + std::to_string(n) + " bytes is over the limit");
  std::string body(n, '\0');
  read_exact(c, body.data(), n);
  f.kind = body[0];
  f.payload = body.substr(1);
  if (f.kind == 'E') throw Error(ErrorCode::Refused, "remote: " + f.payload);
  if (f.kind != 'T' && f.kind != 'P')
    throw Error(ErrorCode::Refused, "protocol error: unknown frame kind");
  return f;
}

std::optional<std::string> read_text(Channel& c) {
  Frame f = read_frame(c, kMaxControlFrame);
  if (f.flush()) return std::nullopt;
  if (f.kind != 'T') throw Error(ErrorCode::Refused, "protocol error: expected a text frame");
  return std::move(f.payload);
}

}  // namespace mvcs::vcs
