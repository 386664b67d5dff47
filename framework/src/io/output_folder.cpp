#include "hdisim/io/output_folder.hpp"

#include <system_error>

namespace hdisim::io {

namespace fs = std::filesystem;

namespace {

std::string describe_type(fs::file_type t) {
  switch (t) {
    case fs::file_type::regular: return "a regular file";
    case fs::file_type::character: return "a character device";
    case fs::file_type::block: return "a block device";
    case fs::file_type::fifo: return "a named pipe";
    case fs::file_type::socket: return "a socket";
    default: return "not a folder";
  }
}

}  // namespace

std::string not_a_folder_problem(const fs::path& dir) {
  std::error_code ec;
  const fs::file_status st = fs::status(dir, ec);
  if (fs::exists(st) && !fs::is_directory(st))
    return "'" + dir.string() + "' is " + describe_type(st.type()) +
           "; expected a folder for the results (it is created when missing)";
  // A parent that is a file makes creation fail with ENOTDIR: name that file instead.
  for (fs::path p = dir.parent_path(); !p.empty() && p != p.root_path(); p = p.parent_path()) {
    const fs::file_status ps = fs::status(p, ec);
    if (fs::exists(ps) && !fs::is_directory(ps))
      return "'" + dir.string() + "': its parent '" + p.string() + "' is " + describe_type(ps.type()) +
             "; expected a folder for the results (it is created when missing)";
    if (fs::exists(ps)) break;
  }
  return "";
}

std::string create_output_folder(const fs::path& dir) {
  if (std::string problem = not_a_folder_problem(dir); !problem.empty()) return problem;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) return "cannot create the output folder '" + dir.string() + "': " + ec.message();
  return "";
}

}  // namespace hdisim::io
