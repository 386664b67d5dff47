// `hdisim geometry CONFIG`'s body: the ABS depth map on the config's grid, to check a
// geometry by eye before solving.
#include <algorithm>
#include <cstdio>

#include "hdisim/assembly/case_checks.hpp"
#include "hdisim/results/case_results.hpp"
#include "hdisim/results/result_dir.hpp"
#include "hdisim/core/slider.hpp"
#include "hdisim/geometry/grid_builder.hpp"
#include "hdisim/geometry/load.hpp"
#include "hdisim/io/field_csv.hpp"
#include "hdisim/io/plot.hpp"
#include "hdisim/io/output_spec.hpp"

namespace hdisim {

int geometry_results(const RunConfig& config, const PluginRegistry&, ResultDir& results, std::ostream& out) {
  check_case_inputs(config);
  const SliderSpec slider = SliderSpec::from(config.section("slider"));
  const OutputSpec output = OutputSpec::from(config.section("output"));
  const auto geometry = make_geometry(slider, config.path.parent_path());
  const Grid grid = build_grid(*geometry, GridSpec::from(config.section("grid")));

  std::vector<double> depth(grid.size());
  for (std::size_t j = 0; j < grid.ny(); ++j)
    for (std::size_t i = 0; i < grid.nx(); ++i) depth[grid.index(i, j)] = geometry->depth_m(grid.x_m[i], grid.y_m[j]);

  // Edge ramps and lapped chamfers are tens of um deep and would flatten the colour
  // scale of sub-um rails: the plot shows the depth clipped at its 97th percentile
  // (kept as a separate column, depth_m stays exact).
  std::vector<double> sorted = depth;
  std::sort(sorted.begin(), sorted.end());
  const double clip = sorted[std::size_t(0.97 * double(sorted.size() - 1))];
  const bool clipped = sorted.back() > 1.5 * clip && clip > 0;
  std::vector<double> shown;
  if (clipped)
    for (double d : depth) shown.push_back(std::min(d, clip));

  const std::filesystem::path dir = results.staging();
  const auto csv = dir / "geometry.csv";
  std::vector<io::Column> columns{{"depth_m", depth}};
  if (clipped) columns.push_back({"depth_clipped_m", shown});
  io::write_field_csv(csv, grid, columns);
  bool plotted = false;
  if (output.plots) {
    const std::string name =
        slider.abs.empty() ? std::string("flat slider") : std::filesystem::path(slider.abs).filename().string();
    char label[128];
    std::snprintf(label, sizeof label, "depth (um), clipped at %.3g um", clip * 1e6);
    plotted = io::plot_field(csv, clipped ? "depth_clipped_m" : "depth_m", dir / "geometry.png",
                             "ABS recess depth: " + name, clipped ? label : "depth (um)", 1e6);
  }

  const auto [lo, hi] = std::minmax_element(depth.begin(), depth.end());
  char line[512];
  std::snprintf(line, sizeof line,
                "geometry: %s, %.4f x %.4f mm, %zu x %zu grid (%zu x and %zu y feature lines)\n"
                "  depth from %.4g um to %.4g um\n",
                slider.abs.empty() ? "flat slider" : slider.abs.c_str(), geometry->length_m() * 1e3,
                geometry->width_m() * 1e3, grid.nx(), grid.ny(), geometry->feature_x_m().size(),
                geometry->feature_y_m().size(), *lo * 1e6, *hi * 1e6);
  out << line << "  wrote " << results.final_path("geometry.csv").string() << (plotted ? ", geometry.png" : "") << "\n";
  return 0;
}

}  // namespace hdisim
