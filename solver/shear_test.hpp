#pragma once
// Constant-volume simple shear (paper section 4): the elements touching each
// plate are glued to it (rough boundaries, no slip), the top plate's height
// is held (constant volume: the paper's stand-in for undrained loading, after
// Dyvik et al. 1987) and it is moved horizontally, monotonically or along a
// triangular strain history (paper Fig. 7). Gravity stays on.

#include <utility>
#include <vector>

#include "solver/world.hpp"

namespace ovaldem {

struct ShearParams {
  enum class Loading { Monotonic, Cyclic };
  Loading loading = Loading::Monotonic;
  double strain_rate = 0.2;    // |d gamma / dt| [1/s]
  double final_strain = 0.30;  // monotonic: stop at this gamma
  double amplitude = 0.06;     // cyclic: strain amplitude (paper Fig. 7)
  int cycles = 5;              // cyclic: number of full cycles
  double glue_reach = 1e-3;    // elements within this of a plate are glued [m]
};

// The range of gamma a strain history covers: [0, final_strain] or
// [-amplitude, amplitude].
std::pair<double, double> gamma_extent(const ShearParams& p);

// One row of the time series. Stresses in Pa, compressive positive.
struct ShearSample {
  double time, gamma;
  long step;
  int cycle;              // cyclic loading: 0-based cycle; monotonic: 0
  double tau;             // shear stress on the top boundary
  double sigma_v_top;     // vertical stress on the top boundary
  double sigma_v_bottom;  // vertical stress on the bottom boundary
  double sxx, syy, sxy;   // Love-Weber mean stress between the plates
  double friction_deg;    // mobilised friction angle atan(tau / sigma_v_top)
  double coordination;    // particle-particle contacts per element, 2C/N
  double kinetic_energy;  // of the free elements [J]
  double inertial_number; // gamma_dot d_mean / sqrt(sigma_v_top / rho)
};

// Where a shear test stands: enough to resume it from a state file.
struct ShearState {
  ShearParams params;
  double path = 0.0;             // strain path travelled
  double height = 0.0;           // between the plates [m]
  double d_mean = 0.0;           // mean equivalent diameter [m]
  long start_step = 0;           // the world's step count when the shear began
  std::vector<double> x0, y0, theta0;  // reference: start of shear (x unwrapped), by element id
};

class ShearTest {
 public:
  // Glues the boundary layers and records the reference state (positions
  // and angles at the start of shear, from which displacements count).
  ShearTest(World& world, const ShearParams& params);
  // Resumes a test saved with its world.
  ShearTest(World& world, ShearState state);

  bool done() const { return s_.path >= total_path_; }
  // One time step; with `measure` the step also yields a sample.
  void step(bool measure = false);
  ShearSample sample() const { return last_; }

  double gamma() const;         // top displacement / specimen height
  long total_steps() const;     // the whole strain history at this dt
  double progress() const { return s_.path / total_path_; }
  const ShearParams& params() const { return s_.params; }
  const ShearState& state() const { return s_; }
  // Steps of shear taken (what output cadences count, so that a resumed
  // run samples where the uninterrupted one did).
  long steps_done() const { return world_.step_count() - s_.start_step; }

 private:
  double direction() const;  // +1 or -1: where the strain history goes next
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
  // Cyclic, per cycle: peak tau at +amplitude, trough at -amplitude, and
  // sigma_v on the top at the end of the cycle (the pore-pressure analogue).
  struct Cycle {
    double peak_tau, min_tau, sigma_v_end;
  };
  std::vector<Cycle> cycles;
};

// The monotonic peak counts only samples whose vertical stress is at least
// `sigma_floor` (the initial sigma_v0): where a contracting specimen has
// lost most of its vertical stress, tau / sigma_v is a ratio of small,
// noisy numbers, not a strength.
ShearSummary summarize(const std::vector<ShearSample>& samples, const ShearParams& params,
                       double sigma_floor);

}  // namespace ovaldem
