// A server played by a test, and the pack format written independently of
// vcs/remote/ObjectPack: for feeding a client what no honest server sends.
#pragma once

#include <gtest/gtest.h>
#include <sys/socket.h>
#include <zstd.h>

#include <memory>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

#include "objects/ObjectId.h"
#include "objects/ObjectType.h"
#include "vcs/remote/Channel.h"
#include "vcs/remote/Protocol.h"

namespace mvcs::vcs {

// A server played by the test: it advertises `refs` and answers a fetch with `pack`.
class FakeServer {
 public:
  // `compressed`: `raw_pack` is already the zstd stream to send.
  FakeServer(Advertisement adv, std::string raw_pack, bool compressed = false) {
    int sv[2];
    EXPECT_EQ(::socketpair(AF_UNIX, SOCK_STREAM, 0, sv), 0);
    client_ = std::make_unique<FdChannel>(sv[0], sv[0]);
    thread_ = std::thread([adv, raw_pack, compressed, fd = sv[1]] {
      FdChannel ch(fd, fd);
      try {
        write_advertisement(ch, adv);
        while (read_text(ch)) {
        }
        std::string z = raw_pack;
        if (!compressed) {
          z.assign(ZSTD_compressBound(raw_pack.size()), '\0');
          z.resize(ZSTD_compress(z.data(), z.size(), raw_pack.data(), raw_pack.size(), 3));
        }
        for (size_t at = 0; at < z.size(); at += kMaxPackFrame) write_pack_piece(ch, z.substr(at, kMaxPackFrame));
        write_flush(ch);
        read_text(ch);
      } catch (...) {
      }
    });
  }
  ~FakeServer() {
    client_.reset();
    thread_.join();
  }
  Channel& channel() { return *client_; }

 private:
  std::unique_ptr<FdChannel> client_;
  std::thread thread_;
};

inline std::string varint(uint64_t v) {
  std::string s;
  while (v >= 0x80) s.push_back(char(uint8_t(v) | 0x80)), v >>= 7;
  s.push_back(char(v));
  return s;
}

// The pack format of ObjectPack.h, written independently of it.
inline std::string raw_pack(const std::vector<std::tuple<objects::ObjectType, objects::ObjectId, std::string>>& objs) {
  std::string s = "MVCSPACK";
  s.push_back(1);
  s += varint(objs.size());
  for (const auto& [type, id, bytes] : objs) {
    s.push_back(char(type));
    s.append(id.raw());
    s += varint(bytes.size());
    s += bytes;
  }
  return s + "MVCSEND!";
}

}  // namespace mvcs::vcs
