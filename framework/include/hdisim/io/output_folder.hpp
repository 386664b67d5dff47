// The folder a command writes its results into: whatever the command (a result
// folder, a study's, a design's), the same check and the same words when it cannot be.
#pragma once

#include <filesystem>
#include <string>

namespace hdisim::io {

// Empty when `dir` is a folder or does not exist yet; otherwise why it cannot hold
// results: "'out' is a regular file; expected a folder for the results (it is created
// when missing)".
std::string not_a_folder_problem(const std::filesystem::path& dir);

// Creates `dir` (and its parents) when missing. Empty on success; otherwise the
// problem above, or "cannot create the output folder 'out/x': Permission denied".
std::string create_output_folder(const std::filesystem::path& dir);

}  // namespace hdisim::io
