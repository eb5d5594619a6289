#include "solver/world.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "solver/collide.hpp"
#include "solver/stability.hpp"

namespace ovaldem {

namespace {

// Relative velocity of body 2 with respect to body 1 at the contact point,
// resolved along the normal (as an approach rate) and the tangent t = perp(n).
struct ContactKinematics {
  double approach_rate, slip_rate;
};

inline ContactKinematics kinematics(const ContactGeometry& g, double v1x, double v1y,
                                    double w1, double v2x, double v2y, double w2) {
  // v + omega x r, with omega x r = omega * (-r_y, r_x) in 2D.
  const double rx = (v2x - w2 * g.by) - (v1x - w1 * g.ay);
  const double ry = (v2y + w2 * g.bx) - (v1y + w1 * g.ax);
  return {-(rx * g.nx + ry * g.ny), -rx * g.ny + ry * g.nx};
}

// Force on body 1 from the law's magnitudes: -Fn n + Ft t.
struct Force2 {
  double x, y;
};
inline Force2 force_on_first(const ContactGeometry& g, const ContactForce& f) {
  return {-f.normal * g.nx - f.tangential * g.ny, -f.normal * g.ny + f.tangential * g.nx};
}

[[noreturn]] void overlap_blowup(double overlap, double limit, std::int32_t a, std::int32_t b) {
  std::ostringstream msg;
  msg << "numerical blow-up: overlap " << overlap << " m between elements " << a << " and " << b
      << " exceeds the limit " << limit << " m (check dt, stiffness and loading rate)";
  throw NumericalBlowup(msg.str());
}

// Narrow phase for disk pairs: the exact closed form.
struct DiskPairs {
  static bool collide(const Particles& p, std::size_t i, std::size_t j, double dx, double dy,
                      PairRecord&, ContactGeometry& g) {
    return collide_disk_disk(dx, dy, p.semi_major[i], p.semi_major[j], g);
  }
};

// Narrow phase for assemblies with ovals: the paper's two steps (section 2).
// Auxiliary circles first; the exact ellipse test only for pairs whose
// auxiliary circles touch. Disk pairs keep the closed form.
struct EllipsePairs {
  static bool collide(const Particles& p, std::size_t i, std::size_t j, double dx, double dy,
                      PairRecord& r, ContactGeometry& g) {
    const double ai = p.semi_major[i], aj = p.semi_major[j];
    const bool disk_i = ai == p.semi_minor[i], disk_j = aj == p.semi_minor[j];
    if (disk_i && disk_j) return collide_disk_disk(dx, dy, ai, aj, g);
    const double reach = ai + aj;
    if (dx * dx + dy * dy >= reach * reach) return false;  // auxiliary circles apart
    const EllipsePose pi{p.m11[i], p.m12[i], p.m22[i], p.cos_t[i], p.sin_t[i]};
    const EllipsePose pj{p.m11[j], p.m12[j], p.m22[j], p.cos_t[j], p.sin_t[j]};
    return collide_ellipse_ellipse(dx, dy, pi, pj, r.warm, !r.touching, g);
  }
};

}  // namespace

World::World(const WorldParams& params, Particles particles)
    : params_(params),
      law_(params.contact),
      wall_law_(params.wall),
      p_(std::move(particles)),
      neighbors_(params.skin, params.width) {
  auto require = [](bool ok, const std::string& what) {
    if (!ok) throw std::invalid_argument(what);
  };
  require(std::isfinite(params.thickness) && params.thickness > 0.0, "thickness must be > 0 m");
  require(std::isfinite(params.density) && params.density > 0.0, "density must be > 0 kg/m^3");
  require(std::isfinite(params.dt) && params.dt > 0.0, "time step dt must be > 0 s");
  require(params.max_overlap_fraction > 0.0 && params.max_overlap_fraction <= 1.0,
          "max_overlap_fraction must lie in (0, 1]");
  require(p_.size() > 0, "the world has no particles");

  critical_dt_ = critical_time_step(p_, params.contact, params.wall);
  if (params.dt > critical_dt_) {
    std::ostringstream msg;
    msg << "time step dt = " << params.dt << " s exceeds the critical step " << critical_dt_
        << " s (stiffness " << std::max({params.contact.kn, params.contact.kt, params.wall.kn, params.wall.kt})
        << " N/m, smallest mass " << *std::min_element(p_.mass.begin(), p_.mass.end()) << " kg)";
    throw std::invalid_argument(msg.str());
  }
  disks_only_ = p_.all_disks();
  double b_min = p_.semi_minor[0];
  for (double b : p_.semi_minor) b_min = std::min(b_min, b);
  overlap_limit_ = params.max_overlap_fraction * b_min;
  for (Plate* plate : {&bottom_, &top_}) {
    plate->spring.assign(p_.size(), 0.0);
    plate->touching.assign(p_.size(), 0);
  }
}

void World::set_contact(const ContactParams& contact) {
  law_ = ContactLaw(contact);
  params_.contact = contact;
  critical_dt_ = critical_time_step(p_, params_.contact, params_.wall);
  if (params_.dt > critical_dt_) {
    std::ostringstream msg;
    msg << "time step dt = " << params_.dt << " s exceeds the critical step " << critical_dt_
        << " s of the new contact law";
    throw std::invalid_argument(msg.str());
  }
}

void World::step() {
  // Broad phase.
  if (neighbors_.stale(p_)) neighbors_.rebuild(p_);

  std::fill(p_.fx.begin(), p_.fx.end(), 0.0);
  std::fill(p_.fy.begin(), p_.fy.end(), 0.0);
  std::fill(p_.torque.begin(), p_.torque.end(), 0.0);

  // Narrow phase and contact forces.
  if (disks_only_) pair_forces<DiskPairs>();
  else pair_forces<EllipsePairs>();

  // Plates.
  if (bottom_.active) plate_forces(bottom_, -1);
  if (top_.active) plate_forces(top_, +1);
  if (stress_requested_) {
    const double volume = params_.width * stress_height() * params_.thickness;
    const auto& s = stress_sum_;
    stress_ = {-s[0] / volume, -s[1] / volume, -0.5 * (s[2] + s[3]) / volume};
    stress_requested_ = false;
  }

  integrate();
  if (bottom_.active) drive_plate(bottom_, -1);
  if (top_.active) drive_plate(top_, +1);
  time_ += params_.dt;
  ++steps_;
}

template <class Narrow>
void World::pair_forces() {
  const double dt = params_.dt;
  const bool stress = stress_requested_;
  double sxx = 0.0, syy = 0.0, sxy = 0.0, syx = 0.0;  // sum of F (x) branch
  for (PairRecord& r : neighbors_.pairs()) {
    const auto i = static_cast<std::size_t>(r.i);
    const auto j = static_cast<std::size_t>(r.j);
    const double dx = p_.x[j] + r.shift - p_.x[i];
    const double dy = p_.y[j] - p_.y[i];
    ContactGeometry g;
    if (!Narrow::collide(p_, i, j, dx, dy, r, g)) {
      r.touching = false;  // contact opened: its history is dropped
      r.spring = 0.0;
      continue;
    }
    if (g.overlap > overlap_limit_) overlap_blowup(g.overlap, overlap_limit_, p_.id[i], p_.id[j]);
    if (!r.touching) r.spring = 0.0;  // a new contact starts unloaded
    r.touching = true;
    const ContactKinematics k =
        kinematics(g, p_.vx[i], p_.vy[i], p_.omega[i], p_.vx[j], p_.vy[j], p_.omega[j]);
    const ContactForce f = contact_force(law_, g.overlap, k.approach_rate, k.slip_rate, dt, r.spring);
    const Force2 F = force_on_first(g, f);
    p_.fx[i] += F.x;
    p_.fy[i] += F.y;
    p_.fx[j] -= F.x;
    p_.fy[j] -= F.y;
    p_.torque[i] += g.ax * F.y - g.ay * F.x;
    p_.torque[j] -= g.bx * F.y - g.by * F.x;
    if (stress && (p_.layer[i] == kFree || p_.layer[j] == kFree)) {
      sxx += F.x * dx;
      syy += F.y * dy;
      sxy += F.x * dy;
      syx += F.y * dx;
    }
  }
  if (stress) stress_sum_ = {sxx, syy, sxy, syx};
}

void World::plate_forces(Plate& plate, int side) {
  const double dt = params_.dt;
  double fx = 0.0, fy = 0.0;
  int contacts = 0;
  for (std::size_t i = 0; i < p_.size(); ++i) {
    ContactGeometry g;
    if (!collide_ellipse_line(p_.m12[i], p_.m22[i], plate.y - p_.y[i], side, g)) {
      plate.touching[i] = 0;
      plate.spring[i] = 0.0;
      continue;
    }
    if (g.overlap > overlap_limit_) overlap_blowup(g.overlap, overlap_limit_, p_.id[i], -1);
    if (!plate.touching[i]) plate.spring[i] = 0.0;
    plate.touching[i] = 1;
    ++contacts;
    const ContactKinematics k =
        kinematics(g, p_.vx[i], p_.vy[i], p_.omega[i], plate.vx, plate.vy, 0.0);
    const ContactForce f =
        contact_force(wall_law_, g.overlap, k.approach_rate, k.slip_rate, dt, plate.spring[i]);
    const Force2 F = force_on_first(g, f);
    p_.fx[i] += F.x;
    p_.fy[i] += F.y;
    p_.torque[i] += g.ax * F.y - g.ay * F.x;
    fx -= F.x;
    fy -= F.y;
    if (stress_requested_ && p_.layer[i] == kFree) {  // F (x) (contact point - centre)
      stress_sum_[0] += F.x * g.ax;
      stress_sum_[1] += F.y * g.ay;
      stress_sum_[2] += F.x * g.ay;
      stress_sum_[3] += F.y * g.ax;
    }
  }
  plate.fx = fx;
  plate.fy = fy;
  plate.contacts = contacts;
}

void World::integrate() {
  // Leapfrog (central differences): v(t+dt/2) = v(t-dt/2) + a(t) dt,
  // x(t+dt) = x(t) + v(t+dt/2) dt.
  const double dt = params_.dt;
  const double gx = params_.gravity_x, gy = params_.gravity_y;
  double checksum = 0.0;
  bottom_.layer_fx = bottom_.layer_fy = top_.layer_fx = top_.layer_fy = 0.0;
  for (std::size_t i = 0; i < p_.size(); ++i) {
    if (p_.layer[i] != kFree) {  // glued: moves with its plate, never turns
      Plate& plate = p_.layer[i] == kTopLayer ? top_ : bottom_;
      plate.layer_fx += p_.fx[i];
      plate.layer_fy += p_.fy[i];
      p_.vx[i] = plate.vx;
      p_.vy[i] = plate.vy;
      p_.omega[i] = 0.0;
      p_.x[i] += plate.vx * dt;
      p_.y[i] += plate.vy * dt;
      continue;
    }
    if (p_.inv_mass[i] > 0.0) {
      p_.vx[i] += (p_.fx[i] * p_.inv_mass[i] + gx) * dt;
      p_.vy[i] += (p_.fy[i] * p_.inv_mass[i] + gy) * dt;
    }
    p_.x[i] += p_.vx[i] * dt;
    p_.y[i] += p_.vy[i] * dt;
    p_.omega[i] += p_.torque[i] * p_.inv_inertia[i] * dt;
    const double turn = p_.omega[i] * dt;
    p_.theta[i] += turn;
    if (!disks_only_ && p_.semi_major[i] != p_.semi_minor[i]) rotate_pose(i, turn);
    checksum += p_.x[i] + p_.y[i] + p_.omega[i];
  }
  if (!std::isfinite(checksum)) {
    std::ostringstream msg;
    msg << "numerical blow-up at step " << steps_ << ": a position or velocity is not finite";
    throw NumericalBlowup(msg.str());
  }
}

void World::rotate_pose(std::size_t i, double turn) {
  // Rotate (cos, sin) by the small angle `turn` (|turn| << 1e-2 rad at any
  // stable dt) by its Taylor series, so no trigonometry runs per step; the
  // truncation error is below turn^6 / 720.
  const double t2 = turn * turn;
  const double ct = 1.0 - t2 * (0.5 - t2 / 24.0);
  const double st = turn * (1.0 - t2 * (1.0 / 6.0 - t2 / 120.0));
  const double c = p_.cos_t[i] * ct - p_.sin_t[i] * st;
  const double s = p_.sin_t[i] * ct + p_.cos_t[i] * st;
  const double renorm = 1.5 - 0.5 * (c * c + s * s);  // one Newton step to |(c, s)| = 1
  p_.set_pose(i, c * renorm, s * renorm);
}

void World::drive_plate(Plate& plate, int side) {
  const double dt = params_.dt;
  if (plate.drive == PlateDrive::Fixed) {
    plate.vx = plate.vy = 0.0;
    return;
  }
  if (plate.drive == PlateDrive::Stress) {
    const double stress = side * plate.fy / (params_.width * params_.thickness);
    const double speed = std::clamp(plate.servo_gain * (plate.target_stress - stress),
                                    -plate.max_speed, plate.max_speed);
    plate.vy = -side * speed;  // towards the specimen while the stress is low
  }
  plate.x += plate.vx * dt;
  plate.y += plate.vy * dt;
}

int World::glue_layer(Layer layer, double reach) {
  Plate& plate = layer == kTopLayer ? top_ : bottom_;
  const int side = layer == kTopLayer ? +1 : -1;
  int glued = 0;
  for (std::size_t i = 0; i < p_.size(); ++i) {
    if (p_.layer[i] != kFree) continue;
    ContactGeometry g;
    if (!collide_ellipse_line(p_.m12[i], p_.m22[i], plate.y - p_.y[i] - side * reach, side, g))
      continue;
    p_.layer[i] = layer;
    ++glued;
  }
  return glued;
}

double World::stress_height() const {
  // Between the plates; once boundary layers are glued, between the mean
  // heights of their centres (contacts inside a layer are not counted).
  double y_bottom = bottom_.y, y_top = top_.y, sum[3] = {0, 0, 0};
  int count[3] = {0, 0, 0};
  for (std::size_t i = 0; i < p_.size(); ++i) {
    sum[p_.layer[i]] += p_.y[i];
    ++count[p_.layer[i]];
  }
  if (count[kBottomLayer] > 0) y_bottom = sum[kBottomLayer] / count[kBottomLayer];
  if (count[kTopLayer] > 0) y_top = sum[kTopLayer] / count[kTopLayer];
  return y_top - y_bottom;
}

int World::contact_count() const {
  int n = 0;
  for (const PairRecord& r : neighbors_.pairs()) n += r.touching ? 1 : 0;
  return n;
}

}  // namespace ovaldem
