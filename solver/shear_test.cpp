#include "solver/shear_test.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "solver/measures.hpp"

namespace ovaldem {

std::pair<double, double> gamma_extent(const ShearParams& p) {
  return p.loading == ShearParams::Loading::Cyclic ? std::pair{-p.amplitude, p.amplitude}
                                                   : std::pair{0.0, p.final_strain};
}

double ShearTest::path_length(const ShearParams& p) {
  return p.loading == ShearParams::Loading::Monotonic ? p.final_strain
                                                      : 4.0 * p.amplitude * p.cycles;
}

ShearTest::ShearTest(World& world, ShearState state)
    : world_(world), s_(std::move(state)), total_path_(path_length(s_.params)) {
  if (s_.x0.size() != world.particles().size())
    throw std::invalid_argument("shear state does not match the world's elements");
}

ShearTest::ShearTest(World& world, const ShearParams& params)
    : world_(world), total_path_(path_length(params)) {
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
  if (!world.top().active || !world.bottom().active)
    throw std::invalid_argument("simple shear needs a specimen between two plates (prepare one first)");

  world.glue_layer(kBottomLayer, params.glue_reach);
  world.glue_layer(kTopLayer, params.glue_reach);
  for (Plate* plate : {&world.bottom(), &world.top()}) {
    plate->drive = PlateDrive::Velocity;  // held at its height: constant volume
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
}

double ShearTest::direction() const {
  if (s_.params.loading == ShearParams::Loading::Monotonic) return 1.0;
  // Triangular history 0 -> +A -> -A -> 0 per cycle (paper Fig. 7).
  const double a = s_.params.amplitude;
  const double phase = std::fmod(s_.path + 1e-12 * a, 4.0 * a);
  return (phase < a || phase >= 3.0 * a) ? 1.0 : -1.0;
}

double ShearTest::gamma() const { return world_.top().x / s_.height; }

long ShearTest::total_steps() const {
  return std::lround(total_path_ / (s_.params.strain_rate * world_.params().dt));
}

void ShearTest::step(bool measure) {
  const double dt = world_.params().dt;
  const double rate = s_.params.strain_rate;
  world_.top().vx = direction() * rate * s_.height;
  if (measure) world_.request_stress();
  world_.step();
  s_.path += rate * dt;
  if (!measure) return;

  const double area = world_.params().width * world_.params().thickness;
  const Plate& top = world_.top();
  const Plate& bottom = world_.bottom();
  ShearSample s;
  s.time = world_.time();
  s.step = world_.step_count();
  s.gamma = gamma();
  s.cycle = s_.params.loading == ShearParams::Loading::Cyclic
                ? static_cast<int>(std::min<double>(s_.params.cycles - 1,
                                                    std::floor((s_.path - 1e-12) / (4.0 * s_.params.amplitude))))
                : 0;
  s.tau = -top.boundary_fx() / area;
  s.sigma_v_top = top.boundary_fy() / area;
  s.sigma_v_bottom = -bottom.boundary_fy() / area;
  s.sxx = world_.stress().xx;
  s.syy = world_.stress().yy;
  s.sxy = world_.stress().xy;
  s.friction_deg = std::atan2(s.tau, s.sigma_v_top) * 180.0 / std::numbers::pi;
  s.coordination = coordination_number(world_);
  const Particles& p = world_.particles();
  double ke = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.layer[i] == kFree)
      ke += 0.5 * (p.mass[i] * (p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i]) +
                   p.inertia[i] * p.omega[i] * p.omega[i]);
  s.kinetic_energy = ke;
  const double rho = world_.params().density;
  s.inertial_number = s.sigma_v_top > 0.0
                          ? rate * s_.d_mean / std::sqrt(s.sigma_v_top / rho)
                          : std::numeric_limits<double>::infinity();
  last_ = s;
}

ShearSummary summarize(const std::vector<ShearSample>& samples, const ShearParams& params,
                       double sigma_floor) {
  ShearSummary out;
  if (params.loading == ShearParams::Loading::Monotonic) {
    double late_sum = 0.0;
    int late_count = 0;
    for (const ShearSample& s : samples) {
      out.peak_tau = std::max(out.peak_tau, s.tau);
      if (s.gamma >= params.final_strain * 2.0 / 3.0) {
        late_sum += s.friction_deg;
        ++late_count;
      }
      if (s.sigma_v_top < sigma_floor) continue;
      if (s.friction_deg > out.peak_friction_deg) {
        out.peak_friction_deg = s.friction_deg;
        out.peak_friction_gamma = s.gamma;
      }
    }
    out.large_strain_friction_deg = late_count ? late_sum / late_count : 0.0;
    return out;
  }
  for (const ShearSample& s : samples) {
    if (s.cycle >= static_cast<int>(out.cycles.size()))
      out.cycles.push_back({s.tau, s.tau, s.sigma_v_top});
    ShearSummary::Cycle& c = out.cycles[static_cast<std::size_t>(s.cycle)];
    c.peak_tau = std::max(c.peak_tau, s.tau);
    c.min_tau = std::min(c.min_tau, s.tau);
    c.sigma_v_end = s.sigma_v_top;
  }
  return out;
}

}  // namespace ovaldem
