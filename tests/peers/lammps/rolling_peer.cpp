// SPDX-License-Identifier: MIT
// The rolling resistance (solver/rolling_law.hpp) against LAMMPS' own:
// the same packing of disks stepped by ovaldem and by Debian's LAMMPS
// (pair_style granular, hooke + linear_history + rolling sds), and each
// element's torque and force and the packing's sums of force (x) branch
// (the Love-Weber stress times the volume) compared.
//
//   rolling_peer LMP WORKDIR
//
// The packing: a triangular lattice of 260 disks, 3 mm apart, radii up to
// 0.04% larger (overlaps to 1.2 um), periodic in x, turning at random
// rates in [-2, 2] rad/s without translating, no gravity. The disks are
// made 10^10 times denser than sand, so that over the comparison (2000
// steps, 4 ms) no disk moves or changes its rate measurably (the torques
// turn them by 1e-6 rad/s): the two codes step the contact laws'
// histories under the same motion, and what they integrate (LAMMPS'
// velocity Verlet with its first force before the first kick, ovaldem's
// leapfrog) cannot tell. The rolling springs load, and at most contacts
// slide at mu_r R* Fn within the run; the tangential springs slide.
//
// The mapping (ours -> LAMMPS):
//   kn, eta_n             -> hooke kn eta_n, damping velocity (absolute dashpot)
//   kt, eta_t, tan phi_mu -> tangential linear_history kt (eta_t / eta_n) tan(phi_mu)
//   k_roll, gamma_roll, mu_r -> rolling sds k_roll gamma_roll mu_r
//   R* = R_i R_j / (R_i + R_j) in both; the rolling velocity R* (w_j - w_i)
//   is LAMMPS' vrl (its relrot = w_i - w_j, with the opposite sign of the
//   spring), the torque R* F_r the same on both sides.
// What differs by construction, and is measured here rather than
// configured away:
//   - a slider that slips leaves its spring at the force it carries less
//     the dashpot's share in LAMMPS, at the whole force in ovaldem (the
//     tangential law's convention, Cundall and Strack): the two agree while
//     a contact sticks or slides, and differ by gamma v / k when it stops;
//   - LAMMPS' tangential slip takes the full radii, ovaldem's the arms to
//     the contact point (R - delta / 2): delta / 2R < 4e-4 here;
//   - LAMMPS' first step starts from forces computed without updating any
//     spring; both count 2000 increments of each spring.
// Each comparison passes within 0.5% of its largest magnitude, the rolling
// torques within 1e-6 (exit 0); the figures go to stdout.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "solver/contact_network.hpp"
#include "solver/random.hpp"
#include "solver/world.hpp"

namespace {

using ovaldem::solver::World;

constexpr int kColumns = 26, kRows = 10;
constexpr double kSpacing = 3.0e-3, kHeavy = 2650.0e10;
constexpr long kSteps = 2000;
// The 0.5% for what both laws give (forces, torques, sums), and
// 1e-6 for the rolling torques alone, which nothing but rounding sets
// apart (they agree to 2e-9; 10% less damping in LAMMPS moves them 2e-3).
constexpr double kTolerance = 5e-3, kRollingTolerance = 1e-6;

struct Peer {
  World world;
  double y_low, y_high;  // the rows' bounds [m]
};

Peer lattice(const ovaldem::solver::RollingParams& rolling) {
  ovaldem::solver::WorldParams w;
  w.width = kColumns * kSpacing;
  w.gravity_y = 0.0;
  w.density = kHeavy;
  w.contact.rolling = rolling;
  ovaldem::solver::Particles p;
  ovaldem::solver::Random random(51);
  const double row_height = kSpacing * std::sqrt(3.0) / 2.0;
  for (int row = 0; row < kRows; ++row)
    for (int column = 0; column < kColumns; ++column) {
      const double x = (column + 0.5 * (row % 2) + 0.25) * kSpacing;
      const double r = 0.5 * kSpacing * (1.0 + random.uniform(0.0, 4e-4));
      const std::size_t k = p.add(x, (row + 1) * row_height, 0.0, r, r, w.density, w.thickness);
      p.omega[k] = random.uniform(-2.0, 2.0);
    }
  return {World(w, std::move(p)), 0.0, (kRows + 1) * row_height};
}

void write_lammps_input(const Peer& peer, const std::filesystem::path& dir) {
  const World& world = peer.world;
  const ovaldem::solver::Particles& p = world.particles();
  const ovaldem::solver::WorldParams& w = world.params();
  std::ofstream data(dir / "lattice.data");
  data.precision(17);
  data << "ovaldem rolling_peer lattice\n\n" << p.size() << " atoms\n1 atom types\n\n";
  data << "0 " << w.width << " xlo xhi\n" << peer.y_low - kSpacing << ' ' << peer.y_high + kSpacing << " ylo yhi\n";
  data << "-0.5 0.5 zlo zhi\n\nAtoms # sphere\n\n";
  for (std::size_t s = 0; s < p.size(); ++s)
    data << p.id[s] + 1 << " 1 " << 2.0 * p.semi_major[s] << ' ' << w.density << ' ' << p.x[s] << ' ' << p.y[s]
         << " 0\n";
  data << "\nVelocities\n\n";
  for (std::size_t s = 0; s < p.size(); ++s) data << p.id[s] + 1 << " 0 0 0 0 0 " << p.omega[s] << '\n';

  const ovaldem::solver::ContactParams& c = w.contact;
  std::ofstream in(dir / "in.rolling");
  in.precision(17);
  in << "units si\ndimension 2\natom_style sphere\nboundary p f p\nnewton off\ncomm_modify vel yes\n"
     << "read_data lattice.data\nset group all density/disc " << w.density << "\n"
     << "pair_style granular\n"
     << "pair_coeff * * hooke " << c.kn << ' ' << c.eta_n << " tangential linear_history " << c.kt << ' '
     << c.eta_t / c.eta_n << ' ' << std::tan(c.friction_deg * M_PI / 180.0);
  if (c.rolling.friction > 0.0)
    in << " rolling sds " << c.rolling.stiffness << ' ' << c.rolling.damping << ' ' << c.rolling.friction;
  in << " damping velocity\n"
     << "neighbor " << w.skin << " bin\nneigh_modify delay 0 every 1 check yes\n"
     << "timestep " << w.dt << "\nfix integrate all nve/sphere disc\nfix plane all enforce2d\n"
     << "compute virial all stress/atom NULL pair\ncompute sums all reduce sum c_virial[1] c_virial[2] c_virial[4]\n"
     << "thermo_style custom step c_sums[1] c_sums[2] c_sums[3]\nthermo " << kSteps << "\nrun " << kSteps << "\n"
     << "write_dump all custom forces.txt id fx fy tqz modify sort id format float %.17g\n"
     << "print \"SUMS $(c_sums[1]:%.17g) $(c_sums[2]:%.17g) $(c_sums[3]:%.17g)\" file sums.txt\n";
}

struct Loads {
  std::vector<double> fx, fy, torque;   // by id
  double xx = 0.0, yy = 0.0, xy = 0.0;  // sums over the contacts of F (x) branch [N m]: Fx dx, Fy dy, Fy dx
};

Loads read_lammps(const std::filesystem::path& dir, std::size_t n) {
  Loads l{std::vector<double>(n), std::vector<double>(n), std::vector<double>(n)};
  std::ifstream dump(dir / "forces.txt");
  std::string line;
  std::size_t read = 0;
  while (std::getline(dump, line)) {
    std::istringstream row(line);
    long id;
    double fx, fy, tz;
    if (!(row >> id >> fx >> fy >> tz) || id < 1 || static_cast<std::size_t>(id) > n) continue;
    const auto k = static_cast<std::size_t>(id - 1);
    l.fx[k] = fx;
    l.fy[k] = fy;
    l.torque[k] = tz;
    ++read;
  }
  std::ifstream sums(dir / "sums.txt");
  std::string tag;
  if (read != n || !(sums >> tag >> l.xx >> l.yy >> l.xy) || tag != "SUMS") {
    std::fprintf(stderr, "rolling_peer: LAMMPS left no forces.txt of %zu atoms or no sums.txt in %s\n", n, dir.c_str());
    std::exit(1);
  }
  return l;
}

Loads step_ovaldem(Peer& peer) {
  World& world = peer.world;
  for (long k = 0; k < kSteps; ++k) world.step({.net_forces = k + 1 == kSteps});
  const std::size_t n = world.particles().size();
  Loads l{std::vector<double>(n), std::vector<double>(n), std::vector<double>(n)};
  for (std::size_t id = 0; id < n; ++id) {
    const std::size_t s = world.slot_of(static_cast<std::int32_t>(id));
    l.fx[id] = world.net_forces().fx[s];
    l.fy[id] = world.net_forces().fy[s];
    l.torque[id] = world.net_forces().torque[s];
  }
  // The sums of F (x) branch over the pairs (World::stress before its
  // volume), from the last step's forces; LAMMPS' per-atom stress of pairs
  // sums to minus its virial, the same sums, its xy being sum dx Fy.
  const ovaldem::solver::ContactPairs& pairs = world.neighbors().pairs();
  const ovaldem::solver::PairForces& f = world.pair_forces();
  const ovaldem::solver::Particles& p = world.particles();
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const auto i = static_cast<std::size_t>(pairs.i[k]), j = static_cast<std::size_t>(pairs.j[k]);
    const double dx = p.x[j] + pairs.wrap[k] * world.params().width - p.x[i], dy = p.y[j] - p.y[i];
    l.xx += f.fx[k] * dx;
    l.yy += f.fy[k] * dy;
    l.xy += f.fy[k] * dx;
  }
  return l;
}

// The largest difference over the largest magnitude.
double worst(const std::vector<double>& ours, const std::vector<double>& theirs) {
  double diff = 0.0, scale = 0.0;
  for (std::size_t k = 0; k < ours.size(); ++k) {
    diff = std::max(diff, std::abs(ours[k] - theirs[k]));
    scale = std::max(scale, std::abs(theirs[k]));
  }
  return diff / scale;
}

// Both codes on the lattice with these rolling parameters, in dir.
struct Stepped {
  Loads ours, theirs;
  int contacts = 0, at_limit = 0;  // the contacts, and those rolling at mu_r R* Fn
};

Stepped step_both(const ovaldem::solver::RollingParams& rolling, const std::string& lmp,
                  const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  Peer peer = lattice(rolling);
  write_lammps_input(peer, dir);
  const std::string command =
      "cd '" + dir.string() + "' && '" + lmp + "' -in in.rolling -log log.lammps -screen none -echo none";
  if (std::system(command.c_str()) != 0) {
    std::fprintf(stderr, "rolling_peer: LAMMPS failed (%s; see %s/log.lammps)\n", command.c_str(), dir.c_str());
    std::exit(1);
  }
  Stepped out{step_ovaldem(peer), read_lammps(dir, peer.world.particles().size())};
  // (The next step's contacts, by evaluation: one more increment of each spring.)
  const World& world = peer.world;
  for (const ovaldem::solver::Contact& c : ovaldem::solver::contact_network(world).contacts) {
    const double r_i = world.particles().semi_major[world.slot_of(c.i)];
    const double r_j = world.particles().semi_major[world.slot_of(c.j)];
    ++out.contacts;
    out.at_limit += rolling.friction > 0.0 &&
                    std::abs(c.rolling_torque) >= 0.999 * rolling.friction * (r_i * r_j / (r_i + r_j)) * c.fn;
  }
  return out;
}

std::vector<double> minus(const std::vector<double>& a, const std::vector<double>& b) {
  std::vector<double> d(a.size());
  for (std::size_t k = 0; k < a.size(); ++k) d[k] = a[k] - b[k];
  return d;
}

// The comparisons of one run: each element's torque, force and rolling
// torque (its torque less that of the run without rolling resistance, in
// each code: no element moves, so the difference is the rolling
// resistance's alone), and the sums of F (x) branch.
bool compare(const char* name, const ovaldem::solver::RollingParams& rolling, const Stepped& none,
             const std::string& lmp, const std::filesystem::path& root) {
  const Stepped run = step_both(rolling, lmp, root / name);
  const Loads &ours = run.ours, &theirs = run.theirs;
  const double torque = worst(ours.torque, theirs.torque), fx = worst(ours.fx, theirs.fx),
               fy = worst(ours.fy, theirs.fy);
  const double rolling_torque = worst(minus(ours.torque, none.ours.torque), minus(theirs.torque, none.theirs.torque));
  const double stress_scale = std::max({std::abs(theirs.xx), std::abs(theirs.yy), std::abs(theirs.xy)});
  const double stress =
      std::max({std::abs(ours.xx - theirs.xx), std::abs(ours.yy - theirs.yy), std::abs(ours.xy - theirs.xy)}) /
      stress_scale;
  std::printf(
      "%s (k_roll %.4g N/m, gamma_roll %.3g N s/m, mu_r %.3g), %ld steps, %d contacts, %d rolling at the limit: "
      "largest difference over the largest value: rolling torque %.2e, torque %.2e, fx %.2e, fy %.2e, the sums of F "
      "(x) branch %.2e (xx %.6e / %.6e N m, yy %.6e / %.6e, xy %.4e / %.4e; ovaldem / LAMMPS)\n",
      name, rolling.stiffness, rolling.damping, rolling.friction, kSteps, run.contacts, run.at_limit, rolling_torque,
      torque, fx, fy, stress, ours.xx, theirs.xx, ours.yy, theirs.yy, ours.xy, theirs.xy);
  return rolling_torque < kRollingTolerance && torque < kTolerance && fx < kTolerance && fy < kTolerance &&
         stress < kTolerance;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: rolling_peer LMP WORKDIR\n");
    return 2;
  }
  const double kn = ovaldem::solver::ContactParams{}.kn, mu_r = 0.2;
  const ovaldem::solver::RollingParams stiff{mu_r, 2.25 * kn * mu_r * mu_r, 0.0};
  // A rolling dashpot that carries up to about a fifth of the slider's
  // limit (gamma R* |dw| ~ 1.5 N against mu_r Fn ~ 8 N).
  const ovaldem::solver::RollingParams damped{mu_r, stiff.stiffness, 1000.0};
  const Stepped none = step_both({}, argv[1], std::filesystem::path(argv[2]) / "none");
  const bool ok =
      compare("undamped", stiff, none, argv[1], argv[2]) & compare("damped", damped, none, argv[1], argv[2]);
  std::printf(ok ? "rolling_peer: ovaldem and LAMMPS agree within 0.5%%\n"
                 : "rolling_peer: FAIL: a difference beyond 0.5%%\n");
  return ok ? 0 : 1;
}
