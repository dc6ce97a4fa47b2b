#include "vcs/remote/Channel.h"

#include <errno.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstring>

#include "vcs/base/Error.h"

namespace mvcs::vcs {

FdChannel::~FdChannel() {
  if (in_ >= 0) ::close(in_);
  if (out_ >= 0 && out_ != in_) ::close(out_);
}

size_t FdChannel::read_some(char* buf, size_t n) {
  for (;;) {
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
