// Crash-safe file output. A simulation killed mid-write (Ctrl-C, OOM, node
// failure) must never leave a truncated results file that looks valid, so
// every output goes through write-to-temp + fsync + rename: readers see either
// the old complete file or the new complete file, nothing in between.
#pragma once
#include <filesystem>
#include <string_view>

namespace grist {

/// Atomically replaces `path` with `content`.
/// Writes `.<filename>.tmp.<pid>` in the same directory (same filesystem, so
/// rename(2) is atomic), fsyncs it, renames it over `path`, then fsyncs the
/// directory so the rename itself survives a power loss. On failure the temp
/// file is removed, `path` is left as it was, and grist::Error is thrown
/// naming the path and the OS reason. Not safe for two threads of one process
/// writing the same path at once (they would share the temp name).
void writeFileAtomic(const std::filesystem::path& path, std::string_view content);

/// Tests only: when true, writeFileAtomic stops after writing and syncing the
/// temporary file and before the rename, as a process killed there would.
inline bool& atomicWriteCrashHook() {
  static bool crash = false;
  return crash;
}

/// Creates `dir` and any missing parents. Throws grist::Error if it (or a
/// parent) exists but is not a directory, or creation fails.
void ensureDirectory(const std::filesystem::path& dir);

}  // namespace grist
