// Every file of a folder as one byte string and back: how an MPI worker
// sends a run's output folder to rank 0 (calibrate/mpi_executor.hpp), the
// machines sharing no file system.
#pragma once
#include <filesystem>
#include <string>

namespace grist {

/// The regular files under `dir` (recursively; links and the rest left
/// out), by path relative to `dir` in sorted order, with their contents.
std::string packFolder(const std::filesystem::path& dir);

/// Writes the files of a packFolder() text under `dir` (each with
/// writeFileAtomic, folders created). Throws grist::Error naming `what` for
/// a truncated bundle or a path that leaves `dir` (absolute, or with "..").
void unpackFolder(const std::string& bundle, const std::filesystem::path& dir, const std::string& what);

}  // namespace grist
