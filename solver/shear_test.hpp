// SPDX-License-Identifier: MIT
#pragma once
// Constant-volume simple shear (paper section 4): the elements touching each
// plate are glued to it (rough boundaries, no slip), the top plate's height
// is held (constant volume: the paper's stand-in for undrained loading, after
// Dyvik et al. 1987) and it is moved horizontally, monotonically or along a
// triangular strain history (paper Fig. 7), or so that the shear stress on
// it follows a cyclic target (stress control, as a cyclic simple shear
// test in the laboratory). Gravity stays on unless `gravity` is false.

#include <utility>
#include <vector>

#include "solver/world.hpp"

namespace ovaldem::solver {

struct ShearParams {
  enum class Loading { kMonotonic, kCyclic, kCyclicStress };
  Loading loading = Loading::kMonotonic;
  double strain_rate = 0.2;    // |d gamma / dt| [1/s]
  double final_strain = 0.30;  // monotonic: stop at this gamma
  double amplitude = 0.06;     // cyclic: strain amplitude (paper Fig. 7)
  int cycles = 5;              // cyclic: number of full cycles; cyclic-stress: the most
  double glue_reach = 1e-3;    // elements within this of a plate are glued [m]
  // Gravity during shear (the preparation always has it): off, the specimen
  // has no self-weight gradient of stress (at sigma_v0 = 5.9 kPa it adds
  // about 2.4 kPa from top to bottom).
  bool gravity = true;

  // Cyclic-stress: tau on the top boundary follows csr sigma_v0 w(f t),
  // w a sine or a triangle of unit amplitude starting upwards, through a
  // proportional-integral servo of the top plate's horizontal speed (its
  // height is held), until the specimen has liquefied by both criteria or
  // `cycles` have passed. The first kTakeUpTime the servo holds tau at 0
  // (taking up the shear stress that the preparation left on the plate);
  // t and the cycles count from its end.
  enum class Waveform { kSine, kTriangle };
  Waveform waveform = Waveform::kSine;
  double csr = 0.1;           // cyclic stress ratio tau_cyc / sigma_v0
  double sigma_v0 = 98066.5;  // the reference vertical stress [Pa]
  double frequency = 1.0;     // [Hz]
  // d gamma/dt = servo_gain (e + integral of e / servo_integral_time), e the
  // error of tau over sigma_v0: the crossover of the loop is about
  // servo_gain G / sigma_v0, G the specimen's shear modulus.
  double servo_gain = 20.0;           // [1/s]
  double servo_integral_time = 0.05;  // [s]
  // The tau the servo reads is the boundary's, low-pass filtered over this
  // time. Unfiltered, the plate's speed of one step sets the Voigt
  // dashpots' share of the next step's tau at once (about servo_gain
  // H sum(eta) / (W sigma_v0), above 1 for the Table 1 material at the
  // default gain), and the loop rings at the step's own frequency: the
  // filter keeps that share below 1 at any gain. 0: unfiltered (the servo
  // before state files of version 8).
  double servo_filter_time = 1e-4;         // [s]
  double servo_max_rate = 1.0;             // cap on |d gamma / dt| [1/s]
  double liquefaction_sigma_ratio = 0.05;  // liquefied: sigma_v <= this x sigma_v0
  double liquefaction_da_strain = 0.075;   // liquefied: double-amplitude strain in a cycle
  // Energy guard: the run stops when the specimen holds and has dissipated
  // more energy than it held at the start and was given since, by more than
  // this fraction of the energy in play (energy.hpp): energy from nowhere,
  // what a numerical blow-up makes. A sound run stays within a percent.
  double max_energy_error = 0.1;
};

// "monotonic", "cyclic" or "cyclic-stress": the case files' names.
const char* loading_name(ShearParams::Loading loading);

// The range of gamma a strain history covers: [0, final_strain] or
// [-amplitude, amplitude]; for stress control, the double amplitude of the
// liquefaction criterion about 0.
std::pair<double, double> gamma_extent(const ShearParams& p);

// One row of the time series. Stresses in Pa, compressive positive.
struct ShearSample {
  double time, gamma;
  long step;
  int cycle;               // cyclic loading: 0-based cycle; monotonic: 0
  double tau;              // shear stress on the top boundary
  double sigma_v_top;      // vertical stress on the top boundary
  double sigma_v_bottom;   // vertical stress on the bottom boundary
  double sxx, syy, sxy;    // Love-Weber mean stress between the plates
  double friction_deg;     // mobilised friction angle atan(tau / sigma_v_top)
  double coordination;     // particle-particle contacts per element, 2C/N
  double kinetic_energy;   // of the free elements [J] (EnergyState::kinetic)
  double inertial_number;  // gamma_dot d_mean / sqrt(sigma_v_top / rho)
  // The energy balance since the first sample of the shear (energy.hpp) [J]:
  // work in by the plates and by gravity, stored (elastic; the kinetic is
  // above), dissipated (normal and tangential dashpots, sliding), and the
  // balance error: (work in - the change of what is stored - what was
  // dissipated) / work in (0 while no work has been done).
  double plate_work, gravity_work, elastic_energy;
  double dissipated_normal, dissipated_tangential, dissipated_sliding;
  double energy_balance_error;
  // Where the law resists rolling (rolling_law.hpp): what the rolling
  // springs hold (part of elastic_energy) and what the rolling resistance
  // dissipated since the first sample [J]; 0 without.
  double rolling_energy, dissipated_rolling;
  // The regime (Roux and Combe; GDR MiDi): the stiffness number
  // kappa = kn / (t sigma_v_top) (2D: forces per thickness t; infinite where
  // sigma_v_top <= 0) and the mean overlap of the pairs in contact over the
  // mean diameter. Rigid grains: kappa >= 1e4.
  double kappa;
  double mean_overlap_d;
  // How near the geometry guard the deepest contact is: its overlap over
  // its depth limit (World::contact_depth_ratio; the run stops beyond
  // WorldParams::max_overlap_ratio).
  double contact_depth_ratio;
};

// Where a shear test stands: enough to resume it from a state file.
struct ShearState {
  ShearParams params;
  double path = 0.0;    // strain path travelled
  double height = 0.0;  // between the plates [m]
  double d_mean = 0.0;  // mean equivalent diameter [m]
  long start_step = 0;  // the world's step count when the shear began
  // Cyclic-stress: gamma's extremes in the current cycle, and when (in
  // cycles since the start) each liquefaction criterion was first met
  // (-1: not yet).
  int extremes_cycle = 0;
  double gamma_hi = 0.0, gamma_lo = 0.0;
  double liquefied_sigma_at = -1.0, liquefied_strain_at = -1.0;
  double servo_integral = 0.0;         // the servo's integral term [1/s]
  double servo_tau = 0.0;              // the filtered tau the servo reads [Pa]
  std::vector<double> x0, y0, theta0;  // reference: start of shear (x unwrapped), by element id
  // What the specimen held at the first sample of the shear, from which the
  // energy balance counts (the world's ledger was reset there); false until
  // that sample (or for a state written before the balance existed: it then
  // counts from the next sample).
  bool energy_reference = false;
  EnergyState energy0;
};

class ShearTest {
 public:
  static constexpr double kTakeUpTime = 0.02;  // [s] stress control: tau held at 0 first

  // Glues the boundary layers and records the reference state (positions
  // and angles at the start of shear, from which displacements count).
  ShearTest(World& world, const ShearParams& params);
  // Resumes a test saved with its world.
  ShearTest(World& world, ShearState state);

  bool done() const;
  // One time step; with `measure` the step also yields a sample.
  void step(bool measure = false);
  ShearSample sample() const { return last_; }

  double gamma() const;      // top displacement / specimen height
  long total_steps() const;  // the whole strain history at this dt (stress control: the most)
  double progress() const;
  // Cyclic-stress: the target tau at a time of the cycles [Pa] (0 before
  // they start), and the cycles done.
  double tau_target(double t) const;
  double cycles_done() const;
  double cycle_time() const { return shear_time() - kTakeUpTime; }
  const ShearParams& params() const { return s_.params; }
  const ShearState& state() const { return s_; }
  // Steps of shear taken (what output cadences count, so that a resumed
  // run samples where the uninterrupted one did).
  long steps_done() const { return world_.step_count() - s_.start_step; }

 private:
  double direction() const;  // +1 or -1: where the strain history goes next
  double shear_time() const { return static_cast<double>(steps_done()) * world_.params().dt; }
  void track_liquefaction(double sigma_v_top);
  // The energy columns of a sample, and the energy guard.
  void account_energy(ShearSample& s);
  static double path_length(const ShearParams& p);

  World& world_;
  ShearState s_;
  double total_path_;
  ShearSample last_{};
};

// The run's headline numbers (paper section 4).
struct ShearSummary {
  // Monotonic: the peak mobilised friction angle and where it occurs, and
  // its mean over the last third of the strain path (the large-strain value).
  double peak_friction_deg = 0.0, peak_friction_gamma = 0.0, peak_tau = 0.0;
  double large_strain_friction_deg = 0.0;
  // The coordination 2C/N at the start of the shear and its mean over the
  // last third (a dense specimen loses contacts as it dilates).
  double initial_coordination = 0.0, large_strain_coordination = 0.0;
  // Cyclic, per cycle: peak tau at +amplitude, trough at -amplitude, and
  // sigma_v on the top at the end of the cycle (the pore-pressure analogue).
  struct Cycle {
    double peak_tau, min_tau, sigma_v_end;
  };
  std::vector<Cycle> cycles;
  // Cyclic-stress: the cycles to liquefaction by each criterion (-1: not reached).
  double n_liquefaction_sigma = -1.0, n_liquefaction_strain = -1.0;
  // Every loading: the largest vertical stress on the top, and the regime
  // over the shear (ShearSample::kappa): kappa's extremes (kappa_max
  // infinite where sigma_v reached 0), the gamma at which it first fell
  // below 1000 (-1: never), the largest mean overlap over d and the
  // largest contact depth ratio.
  double peak_sigma_v = 0.0;
  double kappa_min = 0.0, kappa_max = 0.0, gamma_kappa_below_1000 = -1.0;
  double max_mean_overlap_d = 0.0, max_contact_depth_ratio = 0.0;
  // The energy balance error at the end and its largest magnitude over the
  // samples after the first tenth of the shear (earlier the work in is small
  // and the error a ratio of small numbers).
  double energy_balance_error = 0.0, max_energy_balance_error = 0.0;
};

// The monotonic peak counts only samples whose vertical stress is at least
// `sigma_floor` (the initial sigma_v0): where a contracting specimen has
// lost most of its vertical stress, tau / sigma_v is a ratio of small,
// noisy numbers, not a strength.
ShearSummary summarize(const std::vector<ShearSample>& samples, const ShearParams& params, double sigma_floor);

}  // namespace ovaldem::solver
