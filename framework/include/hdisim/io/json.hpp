// JSON result files (pressure.json, steady.json, ...) on nlohmann-json: keys keep the
// order the solver reports them in (ordered_json), so a person reads them top-down,
// and results can be read back (checkpoints, resumes, studies).
//
// Non-finite numbers: JSON has no NaN or infinity, and a result must never carry one
// silently. Writing (dump, write) refuses a non-finite number with an error naming
// its key path; a value that is legitimately undefined is written as null on
// purpose, Json(nullptr). Reading refuses nothing valid: null stays null.
#pragma once

#include <filesystem>
#include <initializer_list>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "hdisim/params.hpp"

namespace hdisim::io {

class Json {
 public:
  Json() : value_(nlohmann::ordered_json::object()) {}
  Json(double v) : value_(v) {}
  Json(int v) : value_(v) {}
  Json(long v) : value_(v) {}
  Json(std::size_t v) : value_(v) {}
  Json(bool v) : value_(v) {}
  Json(std::nullptr_t) : value_(nullptr) {}  // explicitly "not available"
  Json(const char* v) : value_(std::string(v)) {}
  Json(std::string v) : value_(std::move(v)) {}
  Json(std::vector<double> v) : value_(std::move(v)) {}
  Json(std::vector<std::string> v) : value_(std::move(v)) {}
  Json(std::initializer_list<double> v) : Json(std::vector<double>(v)) {}
  explicit Json(nlohmann::ordered_json v) : value_(std::move(v)) {}

  static Json array(std::vector<Json> items);
  // Sets `key` in an object (keeps first-insertion order; replaces an existing key).
  Json& set(const std::string& key, Json value);

  // Indented text; arrays of numbers stay on one line. Throws std::runtime_error
  // naming the key path (e.g. /loads/fz_N) of a non-finite number.
  std::string dump(int indent = 2) const;
  // dump() into `file`, replacing it atomically (io/atomic_file.hpp).
  void write(const std::filesystem::path& file) const;

  const nlohmann::ordered_json& value() const { return value_; }

 private:
  nlohmann::ordered_json value_;
};

// A parameter's value as JSON (a number, a boolean, a string or an array of numbers):
// settings written back from a ParamTable (summary.json).
Json param_json(const ParamValue& v);

// Parses a JSON file. Throws std::runtime_error "FILE:LINE:COLUMN: error: malformed
// JSON: ..." for bad text, "FILE: error: cannot read ..." when it cannot be opened.
nlohmann::ordered_json read_json(const std::filesystem::path& file);
// The same for a text; `source_name` stands for the file in messages.
nlohmann::ordered_json parse_json(const std::string& text, const std::string& source_name);

}  // namespace hdisim::io
