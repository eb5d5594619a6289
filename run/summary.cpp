// SPDX-License-Identifier: MIT
#include "run/summary.hpp"

#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "analysis/band_voids.hpp"
#include "analysis/shear_zone.hpp"
#include "run/json_file.hpp"
#include "run/state_windows.hpp"
#include "solver/snapshot.hpp"
#include "solver/state_io.hpp"

namespace ovaldem::run {

namespace fs = std::filesystem;

FinalBand final_band(const solver::World& world, const solver::ShearTest& test,
                     const std::optional<analysis::ActiveBand>& active) {
  const solver::Snapshot s = solver::make_snapshot(world, &test.state(), "");
  const double d = analysis::mean_diameter(s);
  FinalBand out;
  try {
    const analysis::BandWidth b = analysis::measure_band(analysis::displacement_profile(s, d));
    out = {true, b.fwhm / d, b.w10_90 / d, b.erf / d, 1e3 * (b.centre - world.bottom().y)};
  } catch (const std::invalid_argument&) {  // no band (a flat profile): left out of the summary
  }
  if (!active || active->centre.n == 0 || active->fwhm.n == 0) return out;
  try {
    const analysis::BandVoids v =
        analysis::band_void_ratios(s, world.bottom().y + active->centre.mean * d, active->fwhm.mean * d);
    out.voids = true;
    out.band_void_ratio = v.inside;
    out.outside_void_ratio = v.outside;
  } catch (const std::invalid_argument&) {  // a band as wide as the specimen: no outside
  }
  return out;
}

std::optional<analysis::ActiveBand> run_active_band(const fs::path& dir, const Case& c) {
  if (c.shear.loading != solver::ShearParams::Loading::kMonotonic || !(c.output.state_every_strain > 0.0) ||
      !fs::is_directory(dir / "states"))
    return std::nullopt;
  const analysis::ActiveBandRange range{c.output.window, c.shear.final_strain * 2.0 / 3.0, c.shear.final_strain};
  return active_band_of_states(solver::state_files((dir / "states").string()), range);
}

// What each key of summary.json holds: the manual's table (`ovaldem
// reference summary-keys`). The unit is in the key's name (_Pa, _deg, _d:
// mean diameters, _mm, _m, _s); a test writes the summary of every kind of
// run and fails on a key missing here, or listed here and never written.
const std::vector<SummaryKey>& summary_keys() {
  static const std::vector<SummaryKey> keys = {
      {"case", "the case's name"},
      {"elements", "elements in the specimen"},
      {"flatness", "short over long axis of the elements (1: disks)"},
      {"sigma_v0_Pa", "the vertical stress the specimen was compressed to"},
      {"packing_fraction", "element area over the cell's area between the plates, after compression"},
      {"void_ratio", "(1 - packing fraction) / packing fraction"},
      {"height_m", "the specimen's height between the plates after compression"},
      {"e_min", "with a density target: the void ratio of the frictionless deposition"},
      {"e_max", "with a density target: the void ratio of the deposition at preparation.loosest_friction_deg"},
      {"relative_density", "with a density target: (e_max - e) / (e_max - e_min) reached"},
      {"e_target", "with a density target: the void ratio searched for"},
      {"density_method", "with a density target: how e_min, e_max and the trials were made"},
      {"density_trials",
       "with a density target: every preparation of the search, its deposition friction and void ratio"},
      {"loading", "\"monotonic\", \"cyclic\" or \"cyclic-stress\""},
      {"csr", "cyclic-stress: the cyclic stress ratio tau_cyc / sigma_v0"},
      {"waveform", "cyclic-stress: \"sine\" or \"triangle\""},
      {"frequency_Hz", "cyclic-stress: the loading's frequency"},
      {"max_cycles", "cyclic-stress: the most cycles the run was allowed"},
      {"n_liquefaction_sigma", "cyclic-stress: cycles until sigma_v fell to the criterion; null: not reached"},
      {"n_liquefaction_strain", "cyclic-stress: cycles until the double-amplitude strain criterion; null: not reached"},
      {"liquefaction_definition", "cyclic-stress: the two criteria, with their values"},
      {"strain_rate_per_s", "strain-controlled: |d gamma / dt|"},
      {"final_gamma", "the shear strain of the last sample"},
      {"max_inertial_number", "the largest inertial number where sigma_v >= sigma_v0 (quasi-static below 1e-3)"},
      {"max_inertial_number_definition", "what max_inertial_number is taken over"},
      {"peak_friction_deg", "monotonic: the largest mobilised friction angle where sigma_v >= sigma_v0"},
      {"peak_friction_definition", "how peak_friction_deg is taken"},
      {"large_strain_friction_deg", "monotonic: the mean mobilised friction angle over the last third of the shear"},
      {"initial_coordination", "monotonic: the coordination 2C/N at the first sample of the shear"},
      {"large_strain_coordination", "monotonic: the mean coordination 2C/N over the last third of the shear"},
      {"peak_friction_gamma", "monotonic: the shear strain at the peak friction angle"},
      {"peak_tau_Pa", "monotonic: the largest shear stress"},
      {"cycles", "cyclic: per cycle, its peak and least shear stress and sigma_v at its end"},
      {"peak_sigma_v_Pa", "the largest vertical stress on the top plate"},
      {"kappa_min", "the least stiffness number kn / (t sigma_v_top) over the samples"},
      {"kappa_max", "the largest stiffness number; null where sigma_v reached 0"},
      {"gamma_kappa_below_1000", "the first shear strain at which kappa fell below 1000; null: never"},
      {"kappa_definition", "how kappa is taken"},
      {"max_mean_overlap_d", "the largest mean overlap of the contacts, in mean diameters"},
      {"max_contact_depth_ratio", "the deepest contact's overlap over its depth limit, at its largest"},
      {"contact_depth_ratio_definition", "how the contact depth ratio is taken"},
      {"energy_balance_error", "the energy balance error at the last sample (series.csv)"},
      {"max_energy_balance_error", "the largest magnitude of the balance error after the first tenth of the samples"},
      {"energy_balance_definition", "how the energy balance error is taken"},
      {"band_fwhm_d", "the final state's shear band: full width at half maximum of the displacement's gradient"},
      {"band_10_90_d", "the final state's shear band: the width over which u_x rises from 10% to 90%"},
      {"band_erf_d", "the final state's shear band: the width of an error-function fit to u_x"},
      {"band_centre_mm", "the final state's shear band: its centre above the bottom plate"},
      {"band_definition", "how the final band is measured"},
      {"active_band_fwhm_d", "monotonic with states: the active band's FWHM, mean over the windows of the last third"},
      {"active_band_fwhm_sd_d", "the sample standard deviation of active_band_fwhm_d over the windows"},
      {"active_band_10_90_d", "the active band's 10-90% width, mean over the windows"},
      {"active_band_10_90_sd_d", "its standard deviation over the windows"},
      {"active_band_erf_d", "the active band's error-function width, mean over the windows"},
      {"active_band_erf_sd_d", "its standard deviation over the windows"},
      {"active_band_rotation_d", "the active band's rotation width, mean over the windows"},
      {"active_band_rotation_sd_d", "its standard deviation over the windows"},
      {"active_band_centre_d", "the active band's centre above the bottom plate, mean over the windows"},
      {"active_band_centre_sd_d", "its standard deviation over the windows"},
      {"active_band_windows", "the windows the active band was measured over"},
      {"active_band_definition", "how the active band is measured"},
      {"band_void_ratio",
       "with the active band: the final state's void ratio inside it (its mean centre and FWHM), elements by "
       "centre"},
      {"outside_void_ratio", "with the active band: the final state's void ratio between the layers outside it"},
      {"rolling_dissipation_share",
       "where the material resists rolling: what its rolling resistance dissipated over what it and the sliders "
       "dissipated, over the shear"},
      {"prepare_wall_s", "wall time of the preparation of the specimen"},
      {"prepare_steps_by_stage",
       "the preparation's stages (fall, landing, settling, compression): each one's steps, simulated time_s, "
       "what ended it, its neighbour-list rebuilds and free_flight_share (of its element-steps, those in which the "
       "element touched nothing, sampled every 1000 steps); with a density target, of the trial kept"},
      {"prepare_wall_s_by_stage", "the wall seconds of each stage of the preparation"},
      {"shear_wall_s", "wall time of the shear"},
      {"run_segments", "invocations the run took (each --resume adds one)"},
      {"solver_threads", "threads that stepped the shear's solver"},
      {"solver_threads_source", "what chose solver_threads"},
      {"shear_steps", "time steps of the shear"},
      {"ovaldem_version", "the version of the build that wrote the file"},
      {"ovaldem_commit", "the git commit it was built from (12 hex digits)"},
      {"ovaldem_dirty", "whether the build's tree differed from that commit"},
  };
  return keys;
}

namespace {

// A count or a strain, or null where it is none (< 0: never reached).
Json reached(double v) { return v < 0.0 ? Json(nullptr) : rounded(v); }

void add_specimen(Json& j, const Case& c, const CaseResult& r) {
  j["case"] = c.name;
  j["elements"] = c.preparation.assembly.count;
  j["flatness"] = rounded(c.preparation.assembly.flatness);
  j["sigma_v0_Pa"] = rounded(c.preparation.sigma_v0);
  j["packing_fraction"] = rounded(r.packing_fraction);
  j["void_ratio"] = rounded(r.void_ratio);
  j["height_m"] = rounded(r.height);
  if (!r.density) return;
  const solver::DensitySearch& d = *r.density;
  j["e_min"] = rounded(d.e_min);
  j["e_max"] = rounded(d.e_max);
  j["relative_density"] = rounded((d.e_max - r.void_ratio) / (d.e_max - d.e_min));
  j["e_target"] = rounded(d.e_target);
  char method[200];
  std::snprintf(method, sizeof method,
                "e_min: frictionless deposition; e_max: deposition at %.8g deg; then bisection on the deposition "
                "friction; each settled and compressed to sigma_v0",
                c.preparation.density.loosest_friction_deg);
  j["density_method"] = method;
  Json trials = Json::array();
  for (const solver::DensitySearch::Trial& t : d.trials)
    trials.push_back({{"deposition_friction_deg", rounded(t.friction_deg)}, {"void_ratio", rounded(t.void_ratio)}});
  j["density_trials"] = trials;
}

void add_loading(Json& j, const Case& c, const solver::ShearSummary& s,
                 const std::vector<solver::ShearSample>& samples) {
  const solver::ShearParams& sp = c.shear;
  j["loading"] = solver::loading_name(sp.loading);
  if (sp.loading == solver::ShearParams::Loading::kCyclicStress) {
    j["csr"] = rounded(sp.csr);
    j["waveform"] = sp.waveform == solver::ShearParams::Waveform::kSine ? "sine" : "triangle";
    j["frequency_Hz"] = rounded(sp.frequency);
    j["max_cycles"] = sp.cycles;
    // Cycles (fractional, from the start of shear) to each criterion; null: not reached.
    j["n_liquefaction_sigma"] = reached(s.n_liquefaction_sigma);
    j["n_liquefaction_strain"] = reached(s.n_liquefaction_strain);
    char definition[160];
    std::snprintf(definition, sizeof definition,
                  "sigma_v <= %.8g sigma_v0; double-amplitude shear strain in a cycle >= %.8g",
                  sp.liquefaction_sigma_ratio, sp.liquefaction_da_strain);
    j["liquefaction_definition"] = definition;
  } else {
    j["strain_rate_per_s"] = rounded(sp.strain_rate);
  }
  j["final_gamma"] = rounded(samples.empty() ? 0.0 : samples.back().gamma);
  // Quasi-static check, where the specimen carries at least sigma_v0 (I
  // diverges where a liquefied specimen carries nothing).
  double inertial = 0.0;
  for (const solver::ShearSample& x : samples)
    if (x.sigma_v_top >= c.preparation.sigma_v0) inertial = std::max(inertial, x.inertial_number);
  j["max_inertial_number"] = rounded(inertial);
  j["max_inertial_number_definition"] = "over samples with sigma_v >= sigma_v0";
}

void add_results(Json& j, const Case& c, const solver::ShearSummary& s) {
  if (c.shear.loading == solver::ShearParams::Loading::kMonotonic) {
    j["peak_friction_deg"] = rounded(s.peak_friction_deg);
    j["peak_friction_definition"] = "max atan(tau/sigma_v) where sigma_v >= sigma_v0";
    j["large_strain_friction_deg"] = rounded(s.large_strain_friction_deg);
    j["initial_coordination"] = rounded(s.initial_coordination);
    j["large_strain_coordination"] = rounded(s.large_strain_coordination);
    j["peak_friction_gamma"] = rounded(s.peak_friction_gamma);
    j["peak_tau_Pa"] = rounded(s.peak_tau);
    return;
  }
  Json cycles = Json::array();
  for (std::size_t k = 0; k < s.cycles.size(); ++k)
    cycles.push_back({{"cycle", k + 1},
                      {"peak_tau_Pa", rounded(s.cycles[k].peak_tau)},
                      {"min_tau_Pa", rounded(s.cycles[k].min_tau)},
                      {"sigma_v_end_Pa", rounded(s.cycles[k].sigma_v_end)}});
  j["cycles"] = cycles;
}

// The regime (Roux and Combe; GDR MiDi) and the energy balance (series.csv).
void add_regime(Json& j, const solver::ShearSummary& s) {
  j["peak_sigma_v_Pa"] = rounded(s.peak_sigma_v);
  j["kappa_min"] = reached(s.kappa_min);
  j["kappa_max"] = reached(s.kappa_max);
  j["gamma_kappa_below_1000"] = reached(s.gamma_kappa_below_1000);
  j["kappa_definition"] =
      "kn / (t sigma_v_top) over the shear's samples; rigid grains: kappa >= 1e4; kappa_max null where sigma_v "
      "reached 0";
  j["max_mean_overlap_d"] = rounded(s.max_mean_overlap_d);
  j["max_contact_depth_ratio"] = rounded(s.max_contact_depth_ratio);
  j["contact_depth_ratio_definition"] =
      "the deepest contact's overlap over the depth at which its geometry fails; the run stops beyond "
      "guard.max_overlap_ratio";
  j["energy_balance_error"] = rounded(s.energy_balance_error);
  j["max_energy_balance_error"] = rounded(s.max_energy_balance_error);
  j["energy_balance_definition"] =
      "(work in by plates and gravity - change of elastic and kinetic energy - dissipated) / work in, since the "
      "first sample; max: largest magnitude after the first tenth of the samples";
}

// How the contacts' friction is spent (Estrada et al. 2011 compare the two):
// rolling against sliding, where the material resists rolling.
void add_rolling(Json& j, const Case& c, const std::vector<solver::ShearSample>& samples) {
  if (!(c.world.contact.rolling.friction > 0.0 || c.world.wall.rolling.friction > 0.0)) return;
  const double rolling = samples.empty() ? 0.0 : samples.back().dissipated_rolling;
  const double both = rolling + (samples.empty() ? 0.0 : samples.back().dissipated_sliding);
  j["rolling_dissipation_share"] = both > 0.0 ? rounded(rolling / both) : Json(nullptr);
}

void add_bands(Json& j, const FinalBand& band, const std::optional<analysis::ActiveBand>& active) {
  if (band.measured) {
    j["band_fwhm_d"] = rounded(band.fwhm_d);
    j["band_10_90_d"] = rounded(band.w10_90_d);
    j["band_erf_d"] = rounded(band.erf_d);
    j["band_centre_mm"] = rounded(band.centre_mm);
    j["band_definition"] = "final state, particles, bins of one mean diameter; centre above the bottom plate";
  }
  if (band.voids) {
    j["band_void_ratio"] = rounded(band.band_void_ratio);
    j["outside_void_ratio"] = rounded(band.outside_void_ratio);
  }
  if (!active) return;
  auto spread = [&](const std::string& key, const analysis::Spread& v) {
    j["active_band_" + key + "_d"] = v.n ? reached(v.mean) : Json(nullptr);
    j["active_band_" + key + "_sd_d"] = v.n ? reached(v.sd) : Json(nullptr);
  };
  spread("fwhm", active->fwhm);
  spread("10_90", active->w10_90);
  spread("erf", active->erf);
  spread("rotation", active->rotation);
  spread("centre", active->centre);
  j["active_band_windows"] = active->windows;
  char definition[600];
  std::snprintf(definition, sizeof definition,
                "the displacement (rotation) over each window of %.8g strain between two states lying in gamma "
                "%.8g-%.8g, band tracked from window to window, particles, bins of one mean diameter; mean and "
                "sample standard deviation (_sd) over the windows; rotation: the standard deviation of a Gaussian "
                "of |d theta| over its background; centre above the bottom plate",
                active->range.window, active->range.from_gamma, active->range.to_gamma);
  j["active_band_definition"] = definition;
}

// Where the preparation's steps went; the wall seconds apart, so that the
// first key is the same on every machine.
void add_preparation_stages(Json& j, const std::vector<solver::PreparationStage>& stages) {
  if (stages.empty()) return;  // prepared before ovaldem recorded them
  Json steps = Json::object(), wall = Json::object();
  for (const solver::PreparationStage& s : stages) {
    steps[s.name] = {{"steps", s.steps}, {"time_s", rounded(s.time)}, {"ended_by", s.ended_by}};
    if (s.rebuilds >= 0) steps[s.name]["rebuilds"] = s.rebuilds;  // -1: prepared before they were counted
    if (s.free_flight >= 0.0) steps[s.name]["free_flight_share"] = rounded(s.free_flight, 4);
    wall[s.name] = rounded(s.wall, 4);
  }
  j["prepare_steps_by_stage"] = steps;
  j["prepare_wall_s_by_stage"] = wall;
}

}  // namespace

void write_summary(const fs::path& dir, const Case& c, const CaseResult& r, const solver::ShearSummary& s,
                   const std::vector<solver::ShearSample>& samples, const FinalBand& band,
                   const std::optional<analysis::ActiveBand>& active) {
  Json j = Json::object();
  add_specimen(j, c, r);
  add_loading(j, c, s, samples);
  add_results(j, c, s);
  add_regime(j, s);
  add_rolling(j, c, samples);
  add_bands(j, band, active);
  j["prepare_wall_s"] = rounded(r.prepare_seconds);
  add_preparation_stages(j, r.stages);
  j["shear_wall_s"] = rounded(r.shear_seconds);
  j["run_segments"] = r.segments;
  j["solver_threads"] = r.threads.threads;
  j["solver_threads_source"] = r.threads.source;
  j["shear_steps"] = r.shear_steps;
  add_provenance(j);
  write_json_file((dir / "summary.json").string(), j);
}

void print_summary(const Case& c, const solver::ShearSummary& s, bool quiet) {
  if (quiet) return;
  if (c.shear.loading == solver::ShearParams::Loading::kMonotonic) {
    std::printf(
        "  peak mobilised friction angle %.2f deg at gamma %.4f (where sigma_v >= sigma_v0); "
        "mean over the last third %.2f deg; peak tau %.4g Pa\n",
        s.peak_friction_deg, s.peak_friction_gamma, s.large_strain_friction_deg, s.peak_tau);
    return;
  }
  std::printf("  cycle  peak tau [Pa]  min tau [Pa]  sigma_v at end [Pa]\n");
  for (std::size_t k = 0; k < s.cycles.size(); ++k)
    std::printf("  %5zu  %13.5g  %12.5g  %19.5g\n", k + 1, s.cycles[k].peak_tau, s.cycles[k].min_tau,
                s.cycles[k].sigma_v_end);
  if (c.shear.loading != solver::ShearParams::Loading::kCyclicStress) return;
  auto cycles = [](double n) {
    return n < 0.0 ? std::string("not reached") : std::to_string(n).substr(0, 6) + " cycles";
  };
  std::printf("  liquefaction: sigma_v <= %g sigma_v0 after %s; double-amplitude strain %g after %s (csr %g)\n",
              c.shear.liquefaction_sigma_ratio, cycles(s.n_liquefaction_sigma).c_str(), c.shear.liquefaction_da_strain,
              cycles(s.n_liquefaction_strain).c_str(), c.shear.csr);
}

}  // namespace ovaldem::run
