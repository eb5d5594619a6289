// SPDX-License-Identifier: MIT
#include "run/sweep_table.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "run/case_file.hpp"
#include "run/interval.hpp"
#include "run/json_file.hpp"
#include "run/point_status.hpp"
#include "run/series_csv.hpp"
#include "solver/output_file.hpp"

namespace ovaldem::run {

namespace fs = std::filesystem;

namespace {

// A cyclic run's per-cycle values (summary.json "cycles").
constexpr const char* kCycleKeys[] = {"peak_tau_Pa", "min_tau_Pa", "sigma_v_end_Pa"};

std::string number_text(double v) {
  char buf[32];
  return std::string(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
}

}  // namespace

const std::vector<SweepColumn>& sweep_columns() {
  static const std::vector<SweepColumn> columns = {
      {"packing_fraction", "packing fraction", true},
      {"void_ratio", "void ratio", true},
      {"e_min", "void ratio, densest (frictionless deposition)", true},
      {"e_max", "void ratio, loosest", true},
      {"relative_density", "relative density", true},
      {"peak_friction_deg", "mobilised friction angle, peak [\xc2\xb0]", true},
      {"peak_friction_gamma", "shear strain at the peak friction", true},
      {"large_strain_friction_deg", "mobilised friction angle, mean over the last third of the strain [\xc2\xb0]",
       true},
      {"initial_coordination", "coordination 2C/N, at the start of the shear", true},
      {"large_strain_coordination", "coordination 2C/N, mean over the last third of the strain", true},
      {"peak_tau_Pa", "peak shear stress [Pa]", false},
      {"peak_sigma_v_Pa", "peak vertical stress [Pa]", true},
      {"kappa_min", "stiffness number kappa = kn / (t sigma_v), least", true},
      {"gamma_kappa_below_1000", "shear strain where kappa first fell below 1000", false},
      {"max_mean_overlap_d", "mean overlap / d, largest", false},
      {"max_contact_depth_ratio", "deepest contact's overlap / its depth limit, largest", false},
      {"energy_balance_error", "energy balance error at the end", true},
      {"band_fwhm_d", "shear-zone width, FWHM [d]", true},
      {"band_10_90_d", "shear-zone width, 10-90% [d]", true},
      {"band_erf_d", "shear-zone width, erf [d]", true},
      {"band_centre_mm", "shear-zone centre above the bottom plate [mm]", true},
      // The active band over the last third of the shear (run/run_case.cpp),
      // and its standard deviation over the windows.
      {"active_band_fwhm_d", "active band, FWHM [d]", true},
      {"active_band_fwhm_sd_d", "active band, FWHM, sd over windows [d]", false},
      {"active_band_10_90_d", "active band, 10-90% [d]", true},
      {"active_band_10_90_sd_d", "active band, 10-90%, sd over windows [d]", false},
      {"active_band_erf_d", "active band, erf [d]", true},
      {"active_band_erf_sd_d", "active band, erf, sd over windows [d]", false},
      {"active_band_rotation_d", "active band, rotation s.d. [d]", true},
      {"active_band_rotation_sd_d", "active band, rotation, sd over windows [d]", false},
      {"active_band_centre_d", "active band centre above the bottom plate [d]", true},
      {"active_band_centre_sd_d", "active band centre, sd over windows [d]", false},
      {"band_void_ratio", "void ratio inside the active band, at the end", true},
      {"outside_void_ratio", "void ratio outside the active band, at the end", true},
      {"rolling_dissipation_share", "rolling resistance's share of the frictional dissipation", true},
      {"n_liquefaction_sigma", "cycles to liquefaction N_L, sigma_v down to 5% [cycles]", true},
      {"n_liquefaction_strain", "cycles to liquefaction N_L, 7.5% double amplitude [cycles]", true},
      {"max_cycles", "the most cycles of the run", false},
      {"cycles", "", false},
      {"prepare_wall_s", "wall time of the preparation [s]", false},
      {"prepare_fall_steps", "steps of the preparation's free fall", false},
      {"prepare_landing_steps", "steps of the preparation's landing", false},
      {"prepare_settling_steps", "steps of the preparation's settling", false},
      {"prepare_compression_steps", "steps of the preparation's compression", false},
      {"prepare_steps_per_rebuild", "the preparation's steps per neighbour-list rebuild", false},
      {"prepare_free_flight_share", "share of the preparation's element-steps in free flight", false},
      {"shear_wall_s", "wall time of the shear [s]", false},
      {"wall_s", "wall time [s]", true},
      {"run_segments", "runs of the process", false},
  };
  return columns;
}

namespace {

// The summary's values of a point, by sweep.csv column.
std::map<std::string, double> summary_values(const Json& j) {
  std::map<std::string, double> v;
  auto number = [](const Json& object, const std::string& key) -> std::optional<double> {
    const auto x = object.find(key);
    if (x == object.end() || !x->is_number()) return std::nullopt;
    return x->get<double>();
  };
  if (!j.is_object()) return v;
  for (const SweepColumn& c : sweep_columns())
    if (const auto x = number(j, c.key)) v[c.key] = *x;
  if (v.count("prepare_wall_s") && v.count("shear_wall_s")) v["wall_s"] = v["prepare_wall_s"] + v["shear_wall_s"];
  if (const auto stages = j.find("prepare_steps_by_stage"); stages != j.end() && stages->is_object()) {
    // The whole preparation's cost figures, where every stage has them.
    double steps = 0.0, rebuilds = 0.0, free_steps = 0.0;
    bool counted = true;
    for (const auto& [stage, record] : stages->items()) {
      const auto x = record.is_object() ? number(record, "steps") : std::nullopt;
      if (!x) continue;
      v["prepare_" + stage + "_steps"] = *x;
      const auto r = number(record, "rebuilds"), f = number(record, "free_flight_share");
      counted = counted && r && f;
      steps += *x;
      rebuilds += r.value_or(0.0);
      free_steps += *x * f.value_or(0.0);
    }
    if (counted && rebuilds > 0.0) v["prepare_steps_per_rebuild"] = rounded(steps / rebuilds, 4).get<double>();
    if (counted && steps > 0.0) v["prepare_free_flight_share"] = rounded(free_steps / steps, 4).get<double>();
  }
  if (const auto cycles = j.find("cycles"); cycles != j.end() && cycles->is_array())
    for (std::size_t k = 0; k < cycles->size(); ++k)
      for (const char* key : kCycleKeys)
        if (const auto x = (*cycles)[k].is_object() ? number((*cycles)[k], key) : std::nullopt)
          v["cycle" + std::to_string(k + 1) + "_" + key] = *x;
  return v;
}

// sweep.csv's value columns: the registry's, the cycle columns as many as
// the longest run has, each only if some point has it.
std::vector<std::string> value_columns(const std::vector<std::map<std::string, double>>& rows) {
  int cycles = 0;
  for (const auto& r : rows)
    while (r.count("cycle" + std::to_string(cycles + 1) + "_peak_tau_Pa")) ++cycles;
  std::vector<std::string> order;
  for (const SweepColumn& c : sweep_columns()) {
    if (std::string(c.key) != "cycles") {
      order.push_back(c.key);
      continue;
    }
    for (int k = 1; k <= cycles; ++k)
      for (const char* key : kCycleKeys) order.push_back("cycle" + std::to_string(k) + "_" + key);
  }
  std::vector<std::string> present;
  for (const std::string& c : order)
    if (std::any_of(rows.begin(), rows.end(), [&](const auto& r) { return r.count(c) > 0; })) present.push_back(c);
  return present;
}

bool in_markdown(const std::string& column) {
  for (const SweepColumn& c : sweep_columns())
    if (column == c.key) return c.in_markdown;
  return false;
}

std::string short_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

// Each point's state and, where it is done, its summary's values and the
// commit of the build that wrote it ("+dirty": from a changed tree).
void read_points(const Study& study, const fs::path& out, std::vector<PointStatus>& status,
                 std::vector<std::map<std::string, double>>& values, std::set<std::string>* commits = nullptr) {
  for (const StudyPoint& p : study.points) {
    status.push_back(point_status(out / p.name));
    std::map<std::string, double> v;
    if (status.back().state == PointStatus::State::kDone) {
      const Json j = read_json_file((out / p.name / "summary.json").string());
      v = summary_values(j);
      if (commits && j.contains("ovaldem_commit") && j["ovaldem_commit"].is_string())
        commits->insert(j["ovaldem_commit"].get<std::string>() +
                        (j.value("ovaldem_dirty", false) ? "+dirty" : std::string()));
    }
    values.push_back(std::move(v));
  }
}

// Two values of an axis are the same when they are as written, or equal
// numbers ("1.0" and "1").
bool same_value(const std::string& a, const std::string& b) {
  if (a == b) return true;
  char* end_a = nullptr;
  char* end_b = nullptr;
  const double x = std::strtod(a.c_str(), &end_a), y = std::strtod(b.c_str(), &end_b);
  return end_a != a.c_str() && *end_a == '\0' && end_b != b.c_str() && *end_b == '\0' && x == y;
}

}  // namespace

void compare_sweep(const Study& study, const fs::path& out, const std::string& spec) {
  const std::size_t eq = spec.find('=');
  const std::size_t comma = spec.find(',', eq == std::string::npos ? 0 : eq);
  if (eq == std::string::npos || comma == std::string::npos || comma == eq + 1 || comma + 1 == spec.size())
    throw std::runtime_error("--compare " + spec + ": give KEY=A,B (e.g. elements.flatness=1.0,0.5)");
  const std::string key = spec.substr(0, eq);
  const std::string a = spec.substr(eq + 1, comma - eq - 1), b = spec.substr(comma + 1);
  const auto axis = std::find(study.axes.begin(), study.axes.end(), key);
  if (axis == study.axes.end()) {
    std::string axes;
    for (const std::string& x : study.axes) axes += (axes.empty() ? "" : ", ") + x;
    throw std::runtime_error(study.path + ": --compare " + key + ": not an axis of the study (its axes: " + axes + ")");
  }
  const std::size_t at = static_cast<std::size_t>(axis - study.axes.begin());
  for (const std::string& v : {a, b})
    if (std::none_of(study.points.begin(), study.points.end(),
                     [&](const StudyPoint& p) { return same_value(p.parameters[at].second, v); }))
      throw std::runtime_error(study.path + ": --compare " + key + ": " + v + " is none of its values");
  std::vector<PointStatus> status;
  std::vector<std::map<std::string, double>> values;
  read_points(study, out, status, values);
  // The points by the other axes' values (the seed aside), then by side.
  std::vector<std::string> order;
  std::map<std::string, std::vector<std::size_t>> side_a, side_b;
  for (std::size_t k = 0; k < study.points.size(); ++k) {
    if (status[k].state != PointStatus::State::kDone) continue;
    const auto& params = study.points[k].parameters;
    std::string group;
    for (std::size_t x = 0; x < params.size(); ++x)
      if (x != at && params[x].first != "seed")
        group += (group.empty() ? "" : ", ") + params[x].first + " = " + params[x].second;
    const bool is_a = same_value(params[at].second, a), is_b = same_value(params[at].second, b);
    if (!is_a && !is_b) continue;
    if (!side_a.count(group) && !side_b.count(group)) order.push_back(group);
    (is_a ? side_a : side_b)[group].push_back(k);
    side_a[group];
    side_b[group];
  }
  const std::vector<std::string> columns = value_columns(values);
  bool any = false;
  std::printf(
      "compare %s = %s against %s: the difference of the means over the seeds, %s - %s, with its 95%% "
      "confidence interval (Welch)\n",
      key.c_str(), a.c_str(), b.c_str(), a.c_str(), b.c_str());
  for (const std::string& group : order) {
    if (side_a[group].empty() || side_b[group].empty()) continue;
    any = true;
    if (!group.empty()) std::printf("\nat %s:\n", group.c_str());
    std::printf("  %-28s %18s %18s   %s\n", "column", (a + " (n)").c_str(), (b + " (n)").c_str(),
                (a + " - " + b + " [95% interval]").c_str());
    for (const std::string& c : columns) {
      if (!in_markdown(c)) continue;
      std::vector<double> xa, xb;
      for (std::size_t k : side_a[group])
        if (auto it = values[k].find(c); it != values[k].end()) xa.push_back(it->second);
      for (std::size_t k : side_b[group])
        if (auto it = values[k].find(c); it != values[k].end()) xb.push_back(it->second);
      if (xa.empty() || xb.empty()) continue;
      const MeanDifference d = mean_difference(xa, xb);
      const std::string side_text_a = short_number(sample_mean(xa).mean) + " (" + std::to_string(xa.size()) + ")";
      const std::string side_text_b = short_number(sample_mean(xb).mean) + " (" + std::to_string(xb.size()) + ")";
      std::string diff = short_number(d.difference);
      diff += std::isnan(d.half_width) ? " [one seed: no interval]"
                                       : " [" + short_number(d.difference - d.half_width) + ", " +
                                             short_number(d.difference + d.half_width) + "]";
      std::printf("  %-28s %18s %18s   %s\n", c.c_str(), side_text_a.c_str(), side_text_b.c_str(), diff.c_str());
    }
  }
  if (!any)
    throw std::runtime_error(study.path + ": --compare " + spec +
                             ": no combination of the other axes has done points at both values");
}

namespace {

// What sweep.csv and sweep.md are made from.
struct SweepTable {
  const Study& study;
  std::vector<PointStatus> status;
  std::vector<std::map<std::string, double>> values;
  std::vector<std::string> columns;  // the value columns
  int done = 0;
  std::set<std::string> commits;  // of the builds that made the done points
};

std::string sweep_csv(const SweepTable& t) {
  const Study& study = t.study;
  std::ostringstream csv;
  csv << "point";
  for (const std::string& a : study.axes) csv << ',' << solver::csv_field(a);
  csv << ",state";
  for (const std::string& c : t.columns) csv << ',' << c;
  csv << ",error\n";
  for (std::size_t k = 0; k < study.points.size(); ++k) {
    const StudyPoint& p = study.points[k];
    csv << solver::csv_field(p.name);
    for (const auto& [key, value] : p.parameters) csv << ',' << solver::csv_field(value);
    csv << ',' << state_name(t.status[k].state);
    for (const std::string& c : t.columns) {
      csv << ',';
      if (auto it = t.values[k].find(c); it != t.values[k].end()) csv << number_text(it->second);
    }
    csv << ',' << solver::csv_field(t.status[k].error) << '\n';
  }
  return csv.str();
}

// A markdown table's header: `first` columns, then the shown values.
void markdown_header(std::ostringstream& md, const std::vector<std::string>& first,
                     const std::vector<std::string>& shown) {
  md << "|";
  for (const std::string& f : first) md << " " << f << " |";
  for (const std::string& c : shown) md << " " << c << " |";
  md << "\n|";
  for (std::size_t k = 0; k < first.size() + shown.size(); ++k) md << (k < first.size() ? "---|" : "---:|");
  md << "\n";
}

// Where the study has seeds: the mean, standard deviation and 95%
// confidence interval of the mean over them for each other combination.
void write_seed_means(std::ostringstream& md, const SweepTable& t, const std::vector<std::string>& shown) {
  const Study& study = t.study;
  const auto seed_axis = std::find(study.axes.begin(), study.axes.end(), "seed");
  if (seed_axis == study.axes.end() || t.done == 0) return;
  const std::size_t seed_index = static_cast<std::size_t>(seed_axis - study.axes.begin());
  std::vector<std::string> group_keys;
  for (std::size_t a = 0; a < study.axes.size(); ++a)
    if (a != seed_index) group_keys.push_back(study.axes[a]);
  // Groups in the order they first appear.
  std::vector<std::string> group_order;
  std::map<std::string, std::vector<std::size_t>> groups;
  for (std::size_t k = 0; k < study.points.size(); ++k) {
    if (t.status[k].state != PointStatus::State::kDone) continue;
    std::string g;
    for (std::size_t a = 0; a < study.axes.size(); ++a)
      if (a != seed_index) g += study.points[k].parameters[a].second + "\t";
    if (!groups.count(g)) group_order.push_back(g);
    groups[g].push_back(k);
  }
  md << "\nMean +- standard deviation over the seeds, and the 95% confidence interval of the mean in brackets "
        "(Student's t with n - 1 degrees of freedom; n: how many are done):\n\n";
  std::vector<std::string> f = group_keys;
  f.push_back("n");
  markdown_header(md, f, shown);
  for (const std::string& g : group_order) {
    const std::vector<std::size_t>& members = groups[g];
    md << "|";
    std::istringstream parts(g);
    for (std::string v; std::getline(parts, v, '\t');) md << " " << v << " |";
    md << " " << members.size() << " |";
    for (const std::string& c : shown) {
      std::vector<double> xs;
      for (std::size_t k : members)
        if (auto it = t.values[k].find(c); it != t.values[k].end()) xs.push_back(it->second);
      if (xs.empty()) {
        md << " |";
        continue;
      }
      const SampleMean m = sample_mean(xs);
      md << " " << short_number(m.mean) << " ± " << short_number(m.sd);
      if (m.n > 1)
        md << " [" << short_number(m.mean - m.half_width) << ", " << short_number(m.mean + m.half_width) << "]";
      md << " |";
    }
    md << "\n";
  }
}

// sweep.md: the rows of sweep.csv rounded, the means over seeds, the failures.
void write_sweep_md(const SweepTable& t, const fs::path& out) {
  const Study& study = t.study;
  std::ostringstream md;
  md << "# Study " << study.name << "\n\n";
  if (!study.description.empty()) md << study.description << "\n\n";
  md << "Base case `" << study.base << "`, " << study.points.size() << " points (" << t.done << " done). "
     << "Written by `ovaldem sweep " << study.path << " --collect`; the values with full precision are in sweep.csv.";
  if (!t.commits.empty()) {
    md << " The runs were made by ovaldem at commit" << (t.commits.size() > 1 ? "s" : "");
    const char* sep = " ";
    for (const std::string& c : t.commits) {
      md << sep << c;
      sep = ", ";
    }
    md << ".";
  }
  md << "\n\n";
  std::vector<std::string> shown;
  for (const std::string& c : t.columns)
    if (in_markdown(c)) shown.push_back(c);
  std::vector<std::string> first = {"point"};
  first.insert(first.end(), study.axes.begin(), study.axes.end());
  first.push_back("state");
  markdown_header(md, first, shown);
  for (std::size_t k = 0; k < study.points.size(); ++k) {
    md << "| " << study.points[k].name << " |";
    for (const auto& [key, value] : study.points[k].parameters) md << " " << value << " |";
    md << " " << state_name(t.status[k].state) << " |";
    for (const std::string& c : shown) {
      auto it = t.values[k].find(c);
      md << " " << (it == t.values[k].end() ? "" : short_number(it->second)) << " |";
    }
    md << "\n";
  }
  write_seed_means(md, t, shown);
  bool any_failed = false;
  for (std::size_t k = 0; k < study.points.size(); ++k)
    if (t.status[k].state == PointStatus::State::kFailed) {
      if (!any_failed) md << "\nFailed points:\n\n";
      any_failed = true;
      md << "- " << study.points[k].name << ": " << t.status[k].error << "\n";
    }
  solver::write_text_file(out / "sweep.md", md.str());
}

}  // namespace

namespace {

SweepTable read_sweep_table(const Study& study, const fs::path& out) {
  SweepTable t{study, {}, {}, {}, 0, {}};
  read_points(study, out, t.status, t.values, &t.commits);
  t.columns = value_columns(t.values);
  for (const PointStatus& s : t.status) t.done += s.state == PointStatus::State::kDone;
  return t;
}

}  // namespace

std::string sweep_csv_text(const Study& study, const fs::path& out) { return sweep_csv(read_sweep_table(study, out)); }

int collect_sweep(const Study& study, const fs::path& out) {
  const SweepTable t = read_sweep_table(study, out);
  solver::write_text_file(out / "sweep.csv", sweep_csv(t));
  write_sweep_md(t, out);
  return t.done;
}

}  // namespace ovaldem::run
