// Whole-file reads and crash-safe whole-file writes: the one place mvcs replaces a file.
//
// write_file_atomic() writes to a temporary file beside the target (NAME.mvcs-tmp-N, in
// the same directory, so the rename cannot cross file systems), fsyncs it and renames it
// over the target: a reader or a crash sees the old file or the new one, never half. The
// temporary file is removed on every failure. Missing parent directories are created.
//
// Errors: Error(ErrorCode::Io) naming the file and the system's reason. Thread-safe.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace mvcs::vcs {

// The file's bytes. Error(Io) when it cannot be opened or read whole.
std::string read_file(const std::filesystem::path& file);

// Replaces `file` with `bytes`; mode 0777 (executable) or 0666, less the umask.
void write_file_atomic(const std::filesystem::path& file, std::string_view bytes, bool executable = false);

}  // namespace mvcs::vcs
