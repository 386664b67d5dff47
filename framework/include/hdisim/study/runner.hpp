// Running a study's cases on a workflow engine (Snakemake, tools/study/Snakefile:
// one job per case, locally on N cores or as Slurm jobs), then collecting their
// results. Everything a study writes goes under its output folder DIR:
//   DIR/cases.json             the expanded cases: axis values and each case's command line
//   DIR/cases/ID/              each case's own output (ID.json, CSVs, hdisim.log, status)
//   DIR/snakemake.log          the engine's log
//   DIR/results.csv            one row per case: axis values, status, metrics
//   DIR/*.png                  overlay figures (metrics against the first axis; histories
//                              and spectra of `run` cases)
// A rerun does only the cases that are missing or failed (Snakemake's bookkeeping in
// DIR/.snakemake), so an interrupted study resumes where it stopped.
#pragma once

#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "hdisim/study/study.hpp"

namespace hdisim::study {

struct RunOptions {
  std::filesystem::path hdisim;            // the binary each case runs
  std::vector<std::string> plugin_paths;   // passed to each case as --plugin-path
  long cores = 0;                          // local run: cores to use (0: all)
  bool slurm = false;                      // submit each case as a Slurm job (Snakemake --slurm)
  long jobs = 0;                           // Slurm: most case jobs at once (0: every case)
  std::string profile;                     // a Snakemake profile (folder or name), for site settings
};

struct Outcome {
  std::size_t done = 0, failed = 0, not_run = 0;
  bool interrupted = false;
  bool collected = false;  // results.csv written with every metric of every finished case
};

// Writes DIR/cases.json and the case folders' command lines (without running anything).
void write_manifest(const Study& study, const RunOptions& options);

// `hdisim study --dry-run`: writes the manifest and lists the cases (each with its
// axis values) on `out`, running nothing. `file`: the study file, as the user named it.
void dry_run(const Study& study, const RunOptions& options, const std::string& file, std::ostream& out);

// Runs the cases that are not done yet, printing progress ("2 of 3 cases done, 1
// running, 0 failed") to `out`, reports each failed case with its log's last lines,
// then collects results.csv and the figures. Throws std::runtime_error when the
// engine cannot run at all (Snakemake missing, a locked folder).
Outcome run_study(const Study& study, const RunOptions& options, std::ostream& out);

// What a study that did not finish says (failed or not-run cases, an incomplete
// results.csv), "" when it did.
std::string outcome_error(const Study& study, const Outcome& outcome);

// `hdisim compare`: results.csv and the overlay figures of runs made by hand (folders
// holding summary.json, steady.json or pressure.json, all of one kind). Empty
// `metrics` and `signals` take the study defaults of that kind; `labels` (one per
// folder, or none: the folder names) name the runs in the table and legends.
// Returns the collecting script's exit code (0: every metric found).
int compare_runs(const std::vector<std::filesystem::path>& runs, const std::vector<std::string>& labels,
                 std::vector<std::string> metrics, std::vector<std::string> signals,
                 const std::filesystem::path& out_dir, std::ostream& out);

// The command whose result file `run_dir` holds (summary.json: run, steady.json:
// steady, pressure.json: pressure); throws naming the folder when it holds none.
std::string run_kind(const std::filesystem::path& run_dir);

}  // namespace hdisim::study
