#pragma once
// A whole input file's bytes, or nothing when it cannot be opened or read (callers say why, with their
// hint). Only regular files are read, and none larger than kMaxInputFileBytes: a FIFO, a device
// (/dev/zero, /dev/urandom) or a folder given as a file is an InputError at once, never a hang.

#include <cstdint>
#include <optional>
#include <string>

namespace wearplace::io {

inline constexpr std::uintmax_t kMaxInputFileBytes = std::uintmax_t(1) << 30;  // 1 GiB

// InputError when `path` exists but is not a regular file, or is larger than the limit; nothing when it
// is fine or does not exist (the caller says so in its own words).
void check_input_file(const std::string& path);

std::optional<std::string> read_file(const std::string& path);

}  // namespace wearplace::io
