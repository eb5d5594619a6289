#include "run/summary.hpp"

#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "run/json_file.hpp"
#include "solver/shear_zone.hpp"
#include "solver/snapshot.hpp"
#include "solver/state_io.hpp"

namespace ovaldem::app {

namespace fs = std::filesystem;

FinalBand final_band(const World& world, const ShearTest& test) {
  const Snapshot s = make_snapshot(world, &test.state(), "");
  const double d = mean_diameter(s);
  try {
    const BandWidth b = measure_band(displacement_profile(s, d));
    return {true, b.fwhm / d, b.w10_90 / d, b.erf / d, 1e3 * (b.centre - world.bottom().y)};
  } catch (const std::invalid_argument&) {  // no band (a flat profile): left out of the summary
    return {};
  }
}

std::optional<ActiveBand> run_active_band(const fs::path& dir, const Case& c) {
  if (c.shear.loading != ShearParams::Loading::Monotonic || !(c.output.state_every_strain > 0.0) ||
      !fs::is_directory(dir / "states"))
    return std::nullopt;
  const ActiveBandRange range{c.output.window, c.shear.final_strain * 2.0 / 3.0, c.shear.final_strain};
  return active_band_of_states(state_files((dir / "states").string()), range);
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
  const DensitySearch& d = *r.density;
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
  for (const DensitySearch::Trial& t : d.trials)
    trials.push_back({{"deposition_friction_deg", rounded(t.friction_deg)}, {"void_ratio", rounded(t.void_ratio)}});
  j["density_trials"] = trials;
}

void add_loading(Json& j, const Case& c, const ShearSummary& s, const std::vector<ShearSample>& samples) {
  const ShearParams& sp = c.shear;
  j["loading"] = loading_name(sp.loading);
  if (sp.loading == ShearParams::Loading::CyclicStress) {
    j["csr"] = rounded(sp.csr);
    j["waveform"] = sp.waveform == ShearParams::Waveform::Sine ? "sine" : "triangle";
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
  for (const ShearSample& x : samples)
    if (x.sigma_v_top >= c.preparation.sigma_v0) inertial = std::max(inertial, x.inertial_number);
  j["max_inertial_number"] = rounded(inertial);
  j["max_inertial_number_definition"] = "over samples with sigma_v >= sigma_v0";
}

void add_results(Json& j, const Case& c, const ShearSummary& s) {
  if (c.shear.loading == ShearParams::Loading::Monotonic) {
    j["peak_friction_deg"] = rounded(s.peak_friction_deg);
    j["peak_friction_definition"] = "max atan(tau/sigma_v) where sigma_v >= sigma_v0";
    j["large_strain_friction_deg"] = rounded(s.large_strain_friction_deg);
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
void add_regime(Json& j, const ShearSummary& s) {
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

void add_bands(Json& j, const FinalBand& band, const std::optional<ActiveBand>& active) {
  if (band.measured) {
    j["band_fwhm_d"] = rounded(band.fwhm_d);
    j["band_10_90_d"] = rounded(band.w10_90_d);
    j["band_erf_d"] = rounded(band.erf_d);
    j["band_centre_mm"] = rounded(band.centre_mm);
    j["band_definition"] = "final state, particles, bins of one mean diameter; centre above the bottom plate";
  }
  if (!active) return;
  auto spread = [&](const std::string& key, const Spread& v) {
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

}  // namespace

void write_summary(const fs::path& dir, const Case& c, const CaseResult& r, const ShearSummary& s,
                   const std::vector<ShearSample>& samples, const FinalBand& band,
                   const std::optional<ActiveBand>& active) {
  Json j = Json::object();
  add_specimen(j, c, r);
  add_loading(j, c, s, samples);
  add_results(j, c, s);
  add_regime(j, s);
  add_bands(j, band, active);
  j["prepare_wall_s"] = rounded(r.prepare_seconds);
  j["shear_wall_s"] = rounded(r.shear_seconds);
  j["run_segments"] = r.segments;
  j["solver_threads"] = r.threads.threads;
  j["solver_threads_source"] = r.threads.source;
  j["shear_steps"] = r.shear_steps;
  add_provenance(j);
  write_json_file((dir / "summary.json").string(), j);
}

void print_summary(const Case& c, const ShearSummary& s, bool quiet) {
  if (quiet) return;
  if (c.shear.loading == ShearParams::Loading::Monotonic) {
    std::printf("  peak mobilised friction angle %.2f deg at gamma %.4f (where sigma_v >= sigma_v0); "
                "mean over the last third %.2f deg; peak tau %.4g Pa\n",
                s.peak_friction_deg, s.peak_friction_gamma, s.large_strain_friction_deg, s.peak_tau);
    return;
  }
  std::printf("  cycle  peak tau [Pa]  min tau [Pa]  sigma_v at end [Pa]\n");
  for (std::size_t k = 0; k < s.cycles.size(); ++k)
    std::printf("  %5zu  %13.5g  %12.5g  %19.5g\n", k + 1, s.cycles[k].peak_tau, s.cycles[k].min_tau,
                s.cycles[k].sigma_v_end);
  if (c.shear.loading != ShearParams::Loading::CyclicStress) return;
  auto cycles = [](double n) { return n < 0.0 ? std::string("not reached") : std::to_string(n).substr(0, 6) + " cycles"; };
  std::printf("  liquefaction: sigma_v <= %g sigma_v0 after %s; double-amplitude strain %g after %s (csr %g)\n",
              c.shear.liquefaction_sigma_ratio, cycles(s.n_liquefaction_sigma).c_str(), c.shear.liquefaction_da_strain,
              cycles(s.n_liquefaction_strain).c_str(), c.shear.csr);
}

}  // namespace ovaldem::app
