// A bidirectional byte stream between the two ends of a transfer, and the frames the
// protocol is made of (docs/protocol.md, "Frames").
//
// A frame is a 4-byte big-endian length N, then N payload bytes whose first byte is the
// frame's kind: 'T' a text line, 'P' a piece of the compressed pack stream, 'E' an error
// the other side reports (its text is the message). N == 0 is a flush (end of a section).
// Reading a frame larger than the limit, or a stream that ends mid-frame, raises
// Error(Refused) ("the remote end hung up unexpectedly"); reading an 'E' frame raises
// Error(Refused) with "remote: MESSAGE".
#pragma once

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace mvcs::vcs {

class Channel {
 public:
  virtual ~Channel() = default;
  // Reads up to n bytes; returns 0 at end of stream. Raises Error(Io) on failure.
  virtual size_t read_some(char* buf, size_t n) = 0;
  // Writes all bytes. Raises Error(Io) on failure (a closed peer included).
  virtual void write_all(std::string_view bytes) = 0;
  // Tells the peer nothing more will be written (half-close), where the stream can.
  virtual void close_write() {}

  // Deadlines (a server's defence against a peer that trickles bytes in or out, which an
  // idle timeout never catches): a read or write still waiting at the earlier of the two
  // raises Error(Io). The connection's holds for everything from now on; a request's
  // (nullopt: none) for what is read until it is cleared. Past the connection's, a write
  // the peer can take at once (a short error frame) still goes out. Channels that cannot
  // wait with a limit ignore them.
  using Clock = std::chrono::steady_clock;
  void set_connection_deadline(Clock::time_point t) { connection_deadline_ = t; }
  void set_request_deadline(std::optional<Clock::time_point> t) { request_deadline_ = t; }

  uint64_t bytes_read() const { return read_; }
  uint64_t bytes_written() const { return written_; }

 protected:
  // The deadline a read (`reading`) or a write must meet, if any, and whether it is the
  // request's. The request's binds reads only: a reply, or the error frame that says the
  // request was too slow, is still written.
  std::optional<Clock::time_point> deadline(bool reading, bool* is_request = nullptr) const;
  uint64_t read_ = 0, written_ = 0;

 private:
  std::optional<Clock::time_point> connection_deadline_, request_deadline_;
};

// A Channel over file descriptors (a socket, or a pair of pipes). Owns and closes them.
// Writes never raise SIGPIPE on sockets; on pipes the caller ignores SIGPIPE.
class FdChannel : public Channel {
 public:
  FdChannel(int read_fd, int write_fd) : in_(read_fd), out_(write_fd) {}
  ~FdChannel() override;
  FdChannel(const FdChannel&) = delete;
  FdChannel& operator=(const FdChannel&) = delete;
  size_t read_some(char* buf, size_t n) override;
  void write_all(std::string_view bytes) override;
  void close_write() override;

 private:
  // Waits until `fd` is ready for `events` or a deadline passes (then raises).
  void wait_ready(int fd, short events);
  int in_, out_;
};

inline constexpr size_t kMaxControlFrame = 64 * 1024;
inline constexpr size_t kMaxPackFrame = 1024 * 1024;

struct Frame {
  char kind = 0;        // 'T', 'P' or 0 for a flush ('E' frames raise instead)
  std::string payload;  // without the kind byte
  bool flush() const { return kind == 0; }
};

void write_text(Channel& c, std::string_view line);
void write_pack_piece(Channel& c, std::string_view bytes);
void write_error(Channel& c, std::string_view message);
void write_flush(Channel& c);
// Raises as described above; `limit` caps the payload.
Frame read_frame(Channel& c, size_t limit = kMaxPackFrame);
// A text frame, or nullopt at a flush. Anything else raises Error(Refused).
std::optional<std::string> read_text(Channel& c);

}  // namespace mvcs::vcs
