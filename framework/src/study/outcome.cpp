// What `hdisim study` reports about its cases before and after running them.
#include "hdisim/plugin/suggest.hpp"
#include "hdisim/study/runner.hpp"

namespace hdisim::study {

void dry_run(const Study& s, const RunOptions& options, const std::string& file, std::ostream& out) {
  write_manifest(s, options);
  out << file << ": " << s.cases.size() << " " << s.command << " cases, all checked (nothing run):\n";
  for (const auto& c : s.cases) {
    std::vector<std::string> values;
    for (std::size_t a = 0; a < s.axes.size(); ++a) values.push_back(s.axes[a].column() + "=" + s.axes[a].shown[c.value[a]]);
    out << "  " << c.id << ": " << join(values, " ") << "\n";
  }
  out << "command lines in " << (s.output_dir / "cases.json").string() << "\n";
}

std::string outcome_error(const Study& s, const Outcome& r) {
  if (r.failed || r.not_run) {
    const std::string n = std::to_string(s.cases.size());
    std::string what = r.failed ? std::to_string(r.failed) + " of " + n + " cases failed" : "";
    if (r.not_run)
      what += (r.failed ? " and " + std::to_string(r.not_run) : std::to_string(r.not_run) + " of " + n + " cases") +
              " did not run";
    return what + (r.done ? "; the others are in results.csv" : "") + ". Rerun the same command to redo them.";
  }
  if (!r.collected) return "results.csv is incomplete: some metrics were not found (see above)";
  return "";
}

}  // namespace hdisim::study
