// SPDX-License-Identifier: MIT
#include "solver/shear_test.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "solver/measures.hpp"

namespace ovaldem::solver {

const char* loading_name(ShearParams::Loading loading) {
  switch (loading) {
    case ShearParams::Loading::kMonotonic:
      return "monotonic";
    case ShearParams::Loading::kCyclic:
      return "cyclic";
    case ShearParams::Loading::kCyclicStress:
      return "cyclic-stress";
  }
  return "?";
}

std::pair<double, double> gamma_extent(const ShearParams& p) {
  switch (p.loading) {
    case ShearParams::Loading::kMonotonic:
      return {0.0, p.final_strain};
    case ShearParams::Loading::kCyclic:
      return {-p.amplitude, p.amplitude};
    case ShearParams::Loading::kCyclicStress:
      break;
  }
  return {-0.5 * p.liquefaction_da_strain, 0.5 * p.liquefaction_da_strain};
}

double ShearTest::path_length(const ShearParams& p) {
  switch (p.loading) {
    case ShearParams::Loading::kMonotonic:
      return p.final_strain;
    case ShearParams::Loading::kCyclic:
      return 4.0 * p.amplitude * p.cycles;
    case ShearParams::Loading::kCyclicStress:
      break;
  }
  return 0.0;  // not a strain path: see done()
}

bool ShearTest::done() const {
  if (s_.params.loading != ShearParams::Loading::kCyclicStress) return s_.path >= total_path_;
  const bool liquefied = s_.liquefied_sigma_at >= 0.0 && s_.liquefied_strain_at >= 0.0;
  return liquefied || cycles_done() >= s_.params.cycles - 1e-9;
}

double ShearTest::progress() const {
  if (s_.params.loading != ShearParams::Loading::kCyclicStress) return s_.path / total_path_;
  return cycles_done() / s_.params.cycles;
}

double ShearTest::cycles_done() const { return std::max(0.0, cycle_time()) * s_.params.frequency; }

double ShearTest::tau_target(double t) const {
  if (t <= 0.0) return 0.0;
  const double phase = t * s_.params.frequency;  // in cycles
  const double amplitude = s_.params.csr * s_.params.sigma_v0;
  if (s_.params.waveform == ShearParams::Waveform::kSine) return amplitude * std::sin(2.0 * std::numbers::pi * phase);
  // Triangle: 0 -> +1 -> -1 -> 0 over a cycle, like the strain history of Fig. 7.
  const double u = phase - std::floor(phase);
  return amplitude * (u < 0.25 ? 4.0 * u : u < 0.75 ? 2.0 - 4.0 * u : 4.0 * u - 4.0);
}

// Liquefaction by the two usual laboratory criteria: the vertical stress,
// the analogue of the effective stress at constant volume, down to a small
// fraction of sigma_v0; and a double-amplitude shear strain within one
// cycle (7.5% is a common choice in laboratory practice).
void ShearTest::track_liquefaction(double sigma_v_top) {
  const double n = cycles_done();
  const int cycle = static_cast<int>(std::floor(n));
  const double g = gamma();
  if (cycle != s_.extremes_cycle) {
    s_.extremes_cycle = cycle;
    s_.gamma_hi = s_.gamma_lo = g;
  }
  s_.gamma_hi = std::max(s_.gamma_hi, g);
  s_.gamma_lo = std::min(s_.gamma_lo, g);
  if (cycle_time() <= 0.0) return;  // the take-up: no cycle yet
  if (s_.liquefied_strain_at < 0.0 && s_.gamma_hi - s_.gamma_lo >= s_.params.liquefaction_da_strain)
    s_.liquefied_strain_at = n;
  if (s_.liquefied_sigma_at < 0.0 && sigma_v_top <= s_.params.liquefaction_sigma_ratio * s_.params.sigma_v0)
    s_.liquefied_sigma_at = n;
}

ShearTest::ShearTest(World& world, ShearState state)
    : world_(world), s_(std::move(state)), total_path_(path_length(s_.params)) {
  if (s_.x0.size() != world.particles().size())
    throw std::invalid_argument("shear state does not match the world's elements");
}

ShearTest::ShearTest(World& world, const ShearParams& params) : world_(world), total_path_(path_length(params)) {
  s_.params = params;
  auto require = [](bool ok, const char* key, double v, const char* rule) {
    if (ok) return;
    std::ostringstream msg;
    msg << "shear parameter " << key << " = " << v << " is invalid: " << rule;
    throw std::invalid_argument(msg.str());
  };
  require(params.strain_rate > 0.0, "strain_rate", params.strain_rate, "must be > 0 1/s");
  require(params.final_strain > 0.0, "final_strain", params.final_strain, "must be > 0");
  require(params.amplitude > 0.0, "amplitude", params.amplitude, "must be > 0");
  require(params.cycles >= 1, "cycles", params.cycles, "must be >= 1");
  require(params.glue_reach >= 0.0, "glue_reach", params.glue_reach, "must be >= 0 m");
  if (params.loading == ShearParams::Loading::kCyclicStress) {
    require(params.csr > 0.0, "csr", params.csr, "must be > 0");
    require(params.sigma_v0 > 0.0, "sigma_v0", params.sigma_v0, "must be > 0 Pa");
    require(params.frequency > 0.0, "frequency", params.frequency, "must be > 0 Hz");
    require(params.servo_gain > 0.0, "servo_gain", params.servo_gain, "must be > 0 1/s");
    require(params.servo_integral_time > 0.0, "servo_integral_time", params.servo_integral_time, "must be > 0 s");
    require(params.servo_max_rate > 0.0, "servo_max_rate", params.servo_max_rate, "must be > 0 1/s");
    require(params.servo_filter_time >= 0.0, "servo_filter_time", params.servo_filter_time, "must be >= 0 s");
    require(params.liquefaction_sigma_ratio > 0.0 && params.liquefaction_sigma_ratio < 1.0, "liquefaction_sigma_ratio",
            params.liquefaction_sigma_ratio, "must lie in (0, 1)");
    require(params.liquefaction_da_strain > 0.0, "liquefaction_da_strain", params.liquefaction_da_strain,
            "must be > 0");
  }
  require(params.max_energy_error > 0.0, "max_energy_error", params.max_energy_error, "must be > 0");
  if (!world.top().active || !world.bottom().active)
    throw std::invalid_argument("simple shear needs a specimen between two plates (prepare one first)");

  if (!params.gravity) world.set_gravity(0.0, 0.0);
  world.glue_layer(kBottomLayer, params.glue_reach);
  world.glue_layer(kTopLayer, params.glue_reach);
  for (Plate* plate : {&world.bottom(), &world.top()}) {
    plate->drive = PlateDrive::kVelocity;  // held at its height: constant volume
    plate->vx = plate->vy = 0.0;
    plate->x = 0.0;
  }
  s_.height = world.top().y - world.bottom().y;
  s_.start_step = world.step_count();
  const Particles& p = world.particles();
  double d_sum = 0.0;
  for (std::size_t id = 0; id < p.size(); ++id) {
    const std::size_t i = world.slot_of(static_cast<std::int32_t>(id));
    s_.x0.push_back(p.x[i] + p.image[i] * world.params().width);
    s_.y0.push_back(p.y[i]);
    s_.theta0.push_back(p.theta[i]);
    d_sum += 2.0 * std::sqrt(p.semi_major[i] * p.semi_minor[i]);
  }
  s_.d_mean = d_sum / static_cast<double>(p.size());
  // The filter starts from the stress the preparation left on the plate.
  s_.servo_tau = -world.top().boundary_fx() / (world.params().width * world.params().thickness);
}

double ShearTest::direction() const {
  if (s_.params.loading == ShearParams::Loading::kMonotonic) return 1.0;
  // Triangular history 0 -> +A -> -A -> 0 per cycle (paper Fig. 7).
  const double a = s_.params.amplitude;
  const double phase = std::fmod(s_.path + 1e-12 * a, 4.0 * a);
  return (phase < a || phase >= 3.0 * a) ? 1.0 : -1.0;
}

double ShearTest::gamma() const { return world_.top().x / s_.height; }

long ShearTest::total_steps() const {
  if (s_.params.loading == ShearParams::Loading::kCyclicStress)
    return std::lround((s_.params.cycles / s_.params.frequency + kTakeUpTime) / world_.params().dt);
  return std::lround(total_path_ / (s_.params.strain_rate * world_.params().dt));
}

void ShearTest::step(bool measure) {
  const double dt = world_.params().dt;
  const double area = world_.params().width * world_.params().thickness;
  const bool stress_control = s_.params.loading == ShearParams::Loading::kCyclicStress;
  double rate = s_.params.strain_rate;
  if (stress_control) {
    // The strain rate from the error of the last step's boundary stress,
    // filtered, against this step's target (as a ratio of sigma_v0),
    // proportional and integral, capped at servo_max_rate; the integral
    // stops growing while the cap holds (no wind-up).
    const ShearParams& p = s_.params;
    const double tau = -world_.top().boundary_fx() / area;
    const double blend = p.servo_filter_time > 0.0 ? std::min(1.0, dt / p.servo_filter_time) : 1.0;
    s_.servo_tau += blend * (tau - s_.servo_tau);
    const double e = (tau_target(cycle_time() + dt) - s_.servo_tau) / p.sigma_v0;
    const double wanted = p.servo_gain * e + s_.servo_integral;
    const double gamma_rate = std::clamp(wanted, -p.servo_max_rate, p.servo_max_rate);
    if (gamma_rate == wanted || (wanted > 0.0) != (e > 0.0))
      s_.servo_integral += p.servo_gain * e * dt / p.servo_integral_time;
    world_.top().vx = gamma_rate * s_.height;
    rate = std::abs(gamma_rate);
  } else {
    world_.top().vx = direction() * rate * s_.height;
  }
  world_.step({.stress = measure, .energy = measure});
  s_.path += rate * dt;
  if (stress_control) track_liquefaction(world_.top().boundary_fy() / area);
  if (!measure) return;

  const Plate& top = world_.top();
  const Plate& bottom = world_.bottom();
  ShearSample s;
  s.time = world_.time();
  s.step = world_.step_count();
  s.gamma = gamma();
  switch (s_.params.loading) {
    case ShearParams::Loading::kMonotonic:
      s.cycle = 0;
      break;
    case ShearParams::Loading::kCyclic:
      s.cycle = static_cast<int>(
          std::min<double>(s_.params.cycles - 1, std::floor((s_.path - 1e-12) / (4.0 * s_.params.amplitude))));
      break;
    case ShearParams::Loading::kCyclicStress:
      s.cycle = static_cast<int>(std::clamp(std::floor(cycles_done() - 1e-12), 0.0, s_.params.cycles - 1.0));
      break;
  }
  s.tau = -top.boundary_fx() / area;
  s.sigma_v_top = top.boundary_fy() / area;
  s.sigma_v_bottom = -bottom.boundary_fy() / area;
  s.sxx = world_.stress().xx;
  s.syy = world_.stress().yy;
  s.sxy = world_.stress().xy;
  s.friction_deg = std::atan2(s.tau, s.sigma_v_top) * 180.0 / std::numbers::pi;
  s.coordination = coordination_number(world_);
  const double rho = world_.params().density;
  constexpr double inf = std::numeric_limits<double>::infinity();
  s.inertial_number = s.sigma_v_top > 0.0 ? rate * s_.d_mean / std::sqrt(s.sigma_v_top / rho) : inf;
  s.kappa = s.sigma_v_top > 0.0 ? world_.params().contact.kn / (world_.params().thickness * s.sigma_v_top) : inf;
  s.mean_overlap_d = world_.mean_overlap() / s_.d_mean;
  s.contact_depth_ratio = world_.contact_depth_ratio();
  account_energy(s);
  last_ = s;
}

void ShearTest::account_energy(ShearSample& s) {
  const EnergyState& now = world_.energy();
  if (!s_.energy_reference) {  // the balance counts from here
    s_.energy0 = now;
    s_.energy_reference = true;
    world_.reset_ledger();
  }
  const EnergyState& e0 = s_.energy0;
  const EnergyLedger& ledger = world_.ledger();
  s.kinetic_energy = now.kinetic;
  s.elastic_energy = now.elastic;
  s.plate_work = ledger.plate_work;
  s.gravity_work = e0.potential - now.potential;
  s.dissipated_normal = ledger.dissipated.normal;
  s.dissipated_tangential = ledger.dissipated.tangential;
  s.dissipated_sliding = ledger.dissipated.sliding;
  s.rolling_energy = now.rolling;
  s.dissipated_rolling = ledger.dissipated.rolling;
  const double work_in = s.plate_work + s.gravity_work;
  const double taken = (now.elastic - e0.elastic) + (now.kinetic - e0.kinetic) + ledger.dissipated.total();
  s.energy_balance_error = work_in != 0.0 ? (work_in - taken) / work_in : 0.0;
  // The guard: energy from nowhere beyond a fraction of all that was in play.
  const double created = taken - work_in;
  const double in_play = e0.elastic + std::abs(e0.kinetic) + std::abs(s.plate_work) + std::abs(s.gravity_work);
  if (created > s_.params.max_energy_error * in_play) {
    std::ostringstream msg;
    msg.precision(4);
    msg << "energy from nowhere: the specimen holds and has dissipated " << created
        << " J more than it held at the start of shear and was given since, " << created / in_play << " of the "
        << in_play << " J in play (limit " << s_.params.max_energy_error << ", guard.max_energy_error); kinetic energy "
        << now.kinetic << " J";
    throw NumericalBlowup(msg.str());
  }
}

namespace {

// What every loading reports: peak sigma_v, the regime and the energy balance.
void summarize_regime(const std::vector<ShearSample>& samples, ShearSummary& out) {
  if (samples.empty()) return;
  out.kappa_min = out.kappa_max = samples.front().kappa;
  const std::size_t settled = samples.size() / 10;
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const ShearSample& s = samples[k];
    out.peak_sigma_v = std::max(out.peak_sigma_v, s.sigma_v_top);
    out.kappa_min = std::min(out.kappa_min, s.kappa);
    out.kappa_max = std::max(out.kappa_max, s.kappa);
    if (out.gamma_kappa_below_1000 < 0.0 && s.kappa < 1000.0) out.gamma_kappa_below_1000 = s.gamma;
    out.max_mean_overlap_d = std::max(out.max_mean_overlap_d, s.mean_overlap_d);
    out.max_contact_depth_ratio = std::max(out.max_contact_depth_ratio, s.contact_depth_ratio);
    if (k >= settled)
      out.max_energy_balance_error = std::max(out.max_energy_balance_error, std::abs(s.energy_balance_error));
  }
  out.energy_balance_error = samples.back().energy_balance_error;
}

}  // namespace

ShearSummary summarize(const std::vector<ShearSample>& samples, const ShearParams& params, double sigma_floor) {
  ShearSummary out;
  summarize_regime(samples, out);
  if (params.loading == ShearParams::Loading::kMonotonic) {
    double late_sum = 0.0, late_coordination = 0.0;
    int late_count = 0;
    out.initial_coordination = samples.empty() ? 0.0 : samples.front().coordination;
    for (const ShearSample& s : samples) {
      out.peak_tau = std::max(out.peak_tau, s.tau);
      if (s.gamma >= params.final_strain * 2.0 / 3.0) {
        late_sum += s.friction_deg;
        late_coordination += s.coordination;
        ++late_count;
      }
      if (s.sigma_v_top < sigma_floor) continue;
      if (s.friction_deg > out.peak_friction_deg) {
        out.peak_friction_deg = s.friction_deg;
        out.peak_friction_gamma = s.gamma;
      }
    }
    out.large_strain_friction_deg = late_count ? late_sum / late_count : 0.0;
    out.large_strain_coordination = late_count ? late_coordination / late_count : 0.0;
    return out;
  }
  for (const ShearSample& s : samples) {
    if (s.cycle < 0) continue;
    while (s.cycle >= static_cast<int>(out.cycles.size())) out.cycles.push_back({s.tau, s.tau, s.sigma_v_top});
    ShearSummary::Cycle& c = out.cycles[static_cast<std::size_t>(s.cycle)];
    c.peak_tau = std::max(c.peak_tau, s.tau);
    c.min_tau = std::min(c.min_tau, s.tau);
    c.sigma_v_end = s.sigma_v_top;
  }
  return out;
}

}  // namespace ovaldem::solver
