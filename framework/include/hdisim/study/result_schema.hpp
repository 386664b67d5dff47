// What each command's result file holds (steady.json, pressure.json, summary.json), as
// paths: names joined by '.', `<signal>` for each history signal, `[n]` for list
// entries. A study checks its metric paths against it before running anything; a
// test walks the files the commands write and finds every value here, so the two
// cannot drift apart.
#pragma once

#include <string>
#include <vector>

namespace hdisim::study {

const std::vector<std::string>& result_schema(const std::string& command);

// "" when `path` (a metric path, metric_path_problem) names a value the command's
// result file can hold, else what is wrong, in the words of the collecting script:
// "summary.json has no 'signals.of_track_m.rms' ('signals' has no key 'of_track_m';
// did you mean 'off_track_m'? keys: ...)".
std::string metric_schema_problem(const std::string& command, const std::string& path);

}  // namespace hdisim::study
