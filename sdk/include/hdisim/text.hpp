// Text and CSV reading shared by the framework and plugins (header-only, so it adds
// nothing to the SDK library's ABI): trimming, splitting at commas, strict numbers,
// and a reader of CSV files with a units header.
//
// A units-header CSV (a measured track, a contact surface, a run's history) is one
// header row naming the columns, each name ending in its SI unit (`s_m`, `gap_m`),
// then rows of numbers. Blank lines and, unless told otherwise, lines starting with
// '#' are skipped; every cell is trimmed. What a file must contain (which columns,
// how many rows) and the messages about it stay with the reader of that file.
#pragma once

#include <charconv>
#include <cstddef>
#include <istream>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

namespace hdisim::text {

// Blanks trimmed by default: spaces, tabs and the '\r' of a CRLF file.
inline constexpr std::string_view kBlanks = " \t\r";

inline std::string trim(std::string_view s, std::string_view blanks = kBlanks) {
  const auto b = s.find_first_not_of(blanks);
  if (b == std::string_view::npos) return {};
  return std::string(s.substr(b, s.find_last_not_of(blanks) - b + 1));
}

// The cells of `line` between separators, each trimmed ("a, b," gives a, b and "").
inline std::vector<std::string> split(std::string_view line, char separator = ',') {
  std::vector<std::string> cells;
  std::size_t start = 0;
  for (;;) {
    const auto at = line.find(separator, start);
    cells.push_back(trim(line.substr(start, at == std::string_view::npos ? std::string_view::npos : at - start)));
    if (at == std::string_view::npos) return cells;
    start = at + 1;
  }
}

// `s` as a TOML basic string: in double quotes, quotes and backslashes escaped (so a
// path such as `123` or `true` stays a string).
inline std::string toml_quoted(std::string_view s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

// `s` as one word a POSIX shell reads back unchanged: as is when it holds only safe
// characters, else in single quotes.
inline std::string shell_word(std::string_view s) {
  const bool safe = !s.empty() && s.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz"
                                                      "0123456789_./=+,:@%-") == std::string_view::npos;
  if (safe) return std::string(s);
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// True when the whole of `s` is one number (a leading '+' allowed, which
// std::from_chars refuses); `v` is then its value. "inf" and "nan" parse.
inline bool parse_number(std::string_view s, double& v) {
  const char* begin = s.data() + (!s.empty() && s[0] == '+' ? 1 : 0);
  const char* end = s.data() + s.size();
  const auto r = std::from_chars(begin, end, v);
  return !s.empty() && r.ec == std::errc() && r.ptr == end;
}

// The unit a column name ends in: "gap_m" gives "m", "fz_N" gives "N"; empty without '_'.
inline std::string_view unit_of(std::string_view column) {
  const auto at = column.rfind('_');
  return at == std::string_view::npos ? std::string_view() : column.substr(at + 1);
}

// Index of the column named `name` in a header, or -1.
inline int column_index(const std::vector<std::string>& header, std::string_view name) {
  for (std::size_t c = 0; c < header.size(); ++c)
    if (header[c] == name) return int(c);
  return -1;
}

// The rows of a units-header CSV, one at a time, header first:
//   CsvRows rows(in);
//   while (rows.next()) { rows.line(); rows.text(); rows.cells(); }
class CsvRows {
 public:
  explicit CsvRows(std::istream& in, bool skip_comments = true) : in_(in), skip_comments_(skip_comments) {}

  // Moves to the next row that is neither blank nor (with skip_comments) a comment;
  // false at the end of the input.
  bool next() {
    std::string raw;
    while (std::getline(in_, raw)) {
      ++line_;
      text_ = trim(raw);
      if (text_.empty() || (skip_comments_ && text_[0] == '#')) continue;
      cells_ = split(text_);
      return true;
    }
    return false;
  }
  std::size_t line() const { return line_; }  // 1-based line number of the current row
  const std::string& text() const { return text_; }  // the row, trimmed
  const std::vector<std::string>& cells() const { return cells_; }

 private:
  std::istream& in_;
  bool skip_comments_;
  std::size_t line_ = 0;
  std::string text_;
  std::vector<std::string> cells_;
};

}  // namespace hdisim::text
