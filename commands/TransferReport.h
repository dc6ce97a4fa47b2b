// What the transfer commands print on stderr, as git does: the ref updates of a fetch
// (`fetch`, `pull`) or a push, and the byte counts on the wire (`clone` too).
#pragma once

#include <cstdint>
#include <string>

#include "vcs/remote/Fetch.h"
#include "vcs/remote/Push.h"

namespace mvcs::commands {

// "1.23 MiB" for a byte count.
std::string human_bytes(uint64_t n);

// "Received N objects, SIZE on the wire." for what arrived.
void print_received(const vcs::FetchResult& r);

// "From URL", a line per updated ref, then print_received(). Nothing when no ref moved.
void print_fetch(const vcs::FetchResult& r);

// "To URL", a line per ref that moved, then "Sent N objects, ..."; or "Everything
// up-to-date".
void print_push(const vcs::PushResult& r);

}  // namespace mvcs::commands
