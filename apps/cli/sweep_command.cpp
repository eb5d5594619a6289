// SPDX-License-Identifier: MIT
// `ovaldem sweep`: a study's points run by the local executor (N child
// processes at a time) or submitted as a Slurm job array; both run each
// point through `ovaldem point DIR` (run_point), so a point is resumed the
// same way wherever it was killed.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <thread>

#include <sys/wait.h>
#include <unistd.h>

#include "apps/cli/command.hpp"
#include "apps/cli/commands.hpp"
#include "apps/options/common_options.hpp"
#include "run/case_file.hpp"
#include "run/child_process.hpp"
#include "run/interrupt.hpp"
#include "run/point_status.hpp"
#include "run/shared_specimen.hpp"
#include "run/study_file.hpp"
#include "run/sweep_table.hpp"

namespace ovaldem::cli {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using State = run::PointStatus::State;

std::string clock_text(double seconds) {
  const long s = std::lround(std::max(0.0, seconds));
  char buf[32];
  std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", s / 3600, s / 60 % 60, s % 60);
  return buf;
}

// The points to run now: not done, not running elsewhere, failed ones only
// when asked to retry them, and of those only the ones --points names (all
// when it names none). A name that is no point of the study is refused.
std::vector<const run::StudyPoint*> points_to_run(const run::Study& study, const fs::path& out, const SweepOptions& o,
                                                  int& done, int& failed) {
  for (const std::string& name : o.points)
    if (std::none_of(study.points.begin(), study.points.end(),
                     [&](const run::StudyPoint& p) { return p.name == name; }))
      throw std::runtime_error("--points: " + name + " is no point of study " + study.name +
                               " (`ovaldem sweep STUDY --status` lists them)");
  const auto chosen = [&](const run::StudyPoint& p) {
    return o.points.empty() || std::find(o.points.begin(), o.points.end(), p.name) != o.points.end();
  };
  std::vector<const run::StudyPoint*> queue;
  done = failed = 0;
  for (const run::StudyPoint& p : study.points) {
    const run::PointStatus s = run::point_status(out / p.name);
    if (s.state == State::kDone)
      ++done;
    else if (s.state == State::kRunning)
      std::printf("  %s: running elsewhere (%s): left to it\n", p.name.c_str(), s.where.c_str());
    else if (s.state == State::kFailed && !o.retry_failed) {
      ++failed;
      std::printf("  %s: failed before (%s): --retry-failed runs it again\n", p.name.c_str(), s.error.c_str());
    } else if (chosen(p))
      queue.push_back(&p);
  }
  return queue;
}

pid_t spawn_point(const std::string& exe, const fs::path& dir, int threads) {
  return run::spawn_logged({exe, "point", dir.string(), "--threads", std::to_string(threads)}, dir / "log.txt");
}

int run_local(const run::Study& study, const fs::path& out, const SweepOptions& o) {
  run::place_points(study, out);
  const std::string exe = run::self_executable();
  const int jobs = o.jobs > 0 ? o.jobs : std::max(1, run::usable_cpus().cpus / study.threads_per_run);
  int done = 0, failed = 0;
  std::vector<const run::StudyPoint*> queue = points_to_run(study, out, o, done, failed);
  std::printf("ovaldem sweep %s: %zu points, %d done, %zu to run, %d at a time (%d thread%s each) -> %s\n",
              study.name.c_str(), study.points.size(), done, queue.size(), jobs, study.threads_per_run,
              study.threads_per_run > 1 ? "s" : "", out.string().c_str());
  std::fflush(stdout);
  run::write_manifest(study, out);
  const bool tty = isatty(STDOUT_FILENO) == 1;
  std::map<pid_t, std::pair<const run::StudyPoint*, Clock::time_point>> running;
  // Each queued point's shared specimen: a point whose specimen another
  // running point is still making waits for it, so the next to start is
  // one that can work now, if there is one.
  std::map<const run::StudyPoint*, fs::path> specimen_of;
  for (const run::StudyPoint* p : queue)
    specimen_of[p] = run::shared_specimen_dir(out, run::parse_case(p->case_text, p->name));
  auto can_work = [&](const run::StudyPoint* p) {
    if (fs::exists(specimen_of[p] / "specimen.state")) return true;
    for (const auto& [pid, r] : running)
      if (specimen_of[r.first] == specimen_of[p]) return false;
    return true;
  };
  std::size_t next = 0;
  double done_wall = 0.0;
  int done_here = 0;
  const auto start = Clock::now();
  auto progress = [&] {
    const std::size_t left = queue.size() - next + running.size();
    const double mean = done_here ? done_wall / done_here : 0.0;
    std::string eta = done_here ? clock_text(mean * static_cast<double>(left) / jobs) : "?";
    if (left == 0) eta = "0:00:00";
    std::printf("%s  %d/%zu done, %zu running, %d failed, elapsed %s, ETA %s%s", tty ? "\r" : "", done,
                study.points.size(), running.size(), failed,
                clock_text(std::chrono::duration<double>(Clock::now() - start).count()).c_str(), eta.c_str(),
                tty ? "   " : "\n");
    std::fflush(stdout);
  };
  auto say = [&](const std::string& line) {
    std::printf("%s  %s\n", tty ? "\r\033[K" : "", line.c_str());
    std::fflush(stdout);
  };
  int interrupted = 0;
  while ((!interrupted && next < queue.size()) || !running.empty()) {
    if (const int signal = run::stop_signal(); signal && !interrupted) {
      interrupted = signal;
      say(run::signal_name(signal) + ": stopping the running points (each writes its checkpoint)");
      for (const auto& [pid, what] : running) kill(pid, SIGTERM);
    }
    while (!interrupted && next < queue.size() && static_cast<int>(running.size()) < jobs) {
      const auto ready = std::find_if(queue.begin() + static_cast<long>(next), queue.end(), can_work);
      if (ready != queue.end()) std::rotate(queue.begin() + static_cast<long>(next), ready, ready + 1);
      const run::StudyPoint* p = queue[next++];
      running[spawn_point(exe, out / p->name, study.threads_per_run)] = {p, Clock::now()};
      run::write_manifest(study, out);
      if (tty) progress();
    }
    int wstatus = 0;
    const pid_t pid = waitpid(-1, &wstatus, WNOHANG);
    if (pid <= 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      continue;
    }
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    const run::StudyPoint& p = *it->second.first;
    const double seconds = std::chrono::duration<double>(Clock::now() - it->second.second).count();
    running.erase(it);
    const int code = WIFEXITED(wstatus) ? WEXITSTATUS(wstatus) : 128 + WTERMSIG(wstatus);
    const run::PointStatus s = run::point_status(out / p.name);
    if (s.state == State::kDone) {
      ++done;
      ++done_here;
      done_wall += seconds;
      say(p.name + ": done (" + clock_text(seconds) + ")");
    } else if (code == run::kInterruptedExit) {
      say(p.name + ": stopped with its checkpoint; running the sweep again resumes it");
    } else {
      ++failed;
      say(p.name + ": failed: " + (s.error.empty() ? "exit status " + std::to_string(code) : s.error) +
          " (log: " + (out / p.name / "log.txt").string() + ")");
    }
    run::write_manifest(study, out);
    progress();
  }
  if (tty) std::printf("\n");
  run::collect_sweep(study, out);
  run::write_manifest(study, out);
  std::printf("  wrote %s/{sweep.csv,sweep.md,manifest.json}\n", out.string().c_str());
  if (interrupted)
    throw run::Interrupted(run::signal_name(interrupted) + ": the sweep stopped; run it again to resume its points");
  if (failed) {
    std::fprintf(stderr, "ovaldem: error: sweep %s: %d of %zu points failed (see %s/sweep.md)\n", study.name.c_str(),
                 failed, study.points.size(), out.string().c_str());
    return 1;
  }
  return 0;
}

// The job array's batch script: one task per point to run. The signal
// ahead of the time limit reaches the run (an srun step), which
// checkpoints and exits with run::kInterruptedExit; the script then requeues
// its own task, which resumes.
std::string slurm_script(const run::Study& study, const fs::path& out,
                         const std::vector<const run::StudyPoint*>& points, const SweepOptions& o) {
  const int cpus = o.cpus_per_task > 0 ? o.cpus_per_task : study.threads_per_run;
  std::ostringstream s;
  s << "#!/bin/bash\n"
    << "# Written by `ovaldem sweep " << study.path << " --slurm`: one array task per point of the study\n"
    << "# " << study.name << "; each runs `ovaldem point DIR` (it resumes what a killed task left).\n"
    << "#SBATCH --job-name=ovaldem-" << study.name << "\n"
    << "#SBATCH --array=0-" << points.size() - 1 << "\n"
    << "#SBATCH --ntasks=1\n"
    << "#SBATCH --cpus-per-task=" << cpus << "\n"
    << "#SBATCH --output=" << fs::absolute(out / "slurm" / "%A_%a.log").string() << "\n"
    << "#SBATCH --open-mode=append\n"
    << "#SBATCH --requeue\n"
    << "#SBATCH --signal=TERM@120\n";
  if (!o.partition.empty()) s << "#SBATCH --partition=" << o.partition << "\n";
  if (!o.time.empty()) s << "#SBATCH --time=" << o.time << "\n";
  for (const std::string& a : o.sbatch_args) s << "#SBATCH " << a << "\n";
  s << "points=(";
  for (const run::StudyPoint* p : points) s << " '" << fs::absolute(out / p->name).string() << "'";
  s << " )\n"
    << "point=${points[$SLURM_ARRAY_TASK_ID]}\n"
    << "echo \"ovaldem sweep: task ${SLURM_ARRAY_JOB_ID}_${SLURM_ARRAY_TASK_ID} on $(hostname): point $point"
       " (restart ${SLURM_RESTART_COUNT:-0})\"\n"
    << "srun --ntasks=1 --cpus-per-task=" << cpus << " '" << run::self_executable() << "' point \"$point\" --threads "
    << study.threads_per_run << "\n"
    << "status=$?\n"
    << "if [ $status -eq " << run::kInterruptedExit << " ]; then\n"
    << "  echo \"ovaldem sweep: $point stopped with its checkpoint: requeued\"\n"
    << "  scontrol requeue \"${SLURM_ARRAY_JOB_ID}_${SLURM_ARRAY_TASK_ID}\"\n"
    << "fi\n"
    << "exit $status\n";
  return s.str();
}

int submit_slurm(const run::Study& study, const fs::path& out, const SweepOptions& o) {
  run::place_points(study, out);
  int done = 0, failed = 0;
  const std::vector<const run::StudyPoint*> points = points_to_run(study, out, o, done, failed);
  if (points.empty()) {
    std::printf("ovaldem sweep %s: nothing to submit (%d done, %d failed)\n", study.name.c_str(), done, failed);
    run::collect_sweep(study, out);
    run::write_manifest(study, out);
    return failed ? 1 : 0;
  }
  fs::create_directories(out / "slurm");
  const fs::path script = out / "slurm" / "sweep.sbatch";
  {
    std::ofstream f(script);
    f << slurm_script(study, out, points, o);
    if (!f) throw std::runtime_error("cannot write " + script.string());
  }
  {  // the options of this submission, for the viewer's "run the pending points" to submit again alike
    std::ofstream f(out / "slurm" / "options.txt");
    if (!o.partition.empty()) f << "--partition\n" << o.partition << "\n";
    if (!o.time.empty()) f << "--time\n" << o.time << "\n";
    if (o.cpus_per_task > 0) f << "--cpus-per-task\n" << o.cpus_per_task << "\n";
    for (const std::string& a : o.sbatch_args) f << "--sbatch-arg\n" << a << "\n";
  }
  run::write_manifest(study, out);
  const std::string command = "sbatch --parsable '" + script.string() + "' 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) throw std::runtime_error("cannot run sbatch (is Slurm installed?)");
  std::string reply;
  char buf[256];
  while (std::fgets(buf, sizeof buf, pipe)) reply += buf;
  const int rc = pclose(pipe);
  while (!reply.empty() && (reply.back() == '\n' || reply.back() == '\r')) reply.pop_back();
  if (rc != 0) throw std::runtime_error("sbatch refused " + script.string() + ": " + reply);
  const std::string job = reply.substr(0, reply.find(';'));
  std::ofstream(out / "slurm" / "jobs.txt", std::ios::app) << job << " " << points.size() << "\n";
  std::printf(
      "ovaldem sweep %s: submitted job array %s (%zu tasks, script %s)\n"
      "  follow it with: ovaldem sweep %s --out %s --status\n",
      study.name.c_str(), job.c_str(), points.size(), script.string().c_str(), study.path.c_str(),
      out.string().c_str());
  return 0;
}

// A shear strain as a percentage ("4.21%").
std::string gamma_text(double gamma) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f%%", 100.0 * gamma);
  return buf;
}

int print_status(const run::Study& study, const fs::path& out, bool json) {
  if (json) {  // what manifest.json holds, on stdout alone
    std::printf("%s\n", run::study_manifest(study, out).dump(2).c_str());
    run::write_manifest(study, out);
    return 0;
  }
  std::map<State, int> count;
  std::printf("study %s (%s): %zu points in %s\n", study.name.c_str(), study.path.c_str(), study.points.size(),
              out.string().c_str());
  for (const run::StudyPoint& p : study.points) {
    const run::PointStatus s = run::point_status(out / p.name);
    ++count[s.state];
    std::string detail = s.state == State::kFailed ? s.error
                         : s.state == State::kRunning
                             ? s.where + (std::isnan(s.gamma) ? "" : ", gamma " + gamma_text(s.gamma))
                         : s.state == State::kDone ? clock_text(s.wall_s)
                         : s.partial               ? "resumable"
                                                   : "";
    std::printf("  %-40s %-8s %s\n", p.name.c_str(), run::state_name(s.state), detail.c_str());
  }
  std::printf("  %d done, %d running, %d failed, %d pending\n", count[State::kDone], count[State::kRunning],
              count[State::kFailed], count[State::kPending]);
  run::write_manifest(study, out);
  return 0;
}

}  // namespace

int run_study_point(const std::string& dir, int threads) {
  run::run_point(dir, threads);
  return 0;
}

int run_sweep(const SweepOptions& o) {
  const run::Study study = run::load_study(o.study);
  const fs::path out = o.out.empty() ? fs::path("out") / study.name : fs::path(o.out);
  if (o.status) return print_status(study, out, o.json);
  if (!o.compare.empty()) {
    if (o.compare == "study" && study.compare.empty())
      throw std::runtime_error(study.path + ": --compare without KEY=A,B, and the study states no `compare`");
    run::compare_sweep(study, out, o.compare == "study" ? study.compare : o.compare);
    return 0;
  }
  if (o.collect) {
    const int done = run::collect_sweep(study, out);
    run::write_manifest(study, out);
    std::printf("wrote %s/{sweep.csv,sweep.md,manifest.json}: %d of %zu points done\n", out.string().c_str(), done,
                study.points.size());
    return 0;
  }
  if (o.slurm) return submit_slurm(study, out, o);
  return run_local(study, out, o);
}

Command sweep_command() {
  return {"sweep", "A study of many runs (STUDY.toml: a base case and axes of case keys), here or on Slurm",
          [](CLI::App& cmd) {
            auto o = std::make_shared<SweepOptions>();
            cmd.add_option("study", o->study, "study file (TOML), e.g. apps/studies/shape.toml")
                ->required()
                ->check(CLI::ExistingFile);
            cmd.add_option("-o,--out", o->out, "the study's directory (default out/<study name>)");
            cmd.add_option("--jobs", o->jobs, "runs at a time here (default: the cores / threads_per_run)")
                ->check(CLI::Range(1, 256));
            auto* status = cmd.add_flag("--status", o->status, "show each point's state (and write manifest.json)");
            cmd.add_flag("--json", o->json,
                         "with --status: print manifest.json's JSON (each point's state, the counts)")
                ->needs(status);
            auto* collect = cmd.add_flag("--collect", o->collect, "gather the done points into sweep.csv and sweep.md");
            auto* compare = cmd.add_option("--compare", o->compare,
                                           "KEY=A,B: each value's difference of the means over the seeds between KEY = "
                                           "A and B, with its 95% interval (without KEY=A,B: the study's own "
                                           "`compare`)")
                                ->expected(0, 1);
            cmd.add_flag("--retry-failed", o->retry_failed, "run the failed points again too");
            auto* points = cmd.add_option("--points", o->points,
                                          "run only these points (names as --status lists them, comma-separated)")
                               ->delimiter(',');
            auto* slurm = cmd.add_flag("--slurm", o->slurm, "submit the points as a Slurm job array (sbatch)");
            for (auto* extra :
                 {cmd.add_option("--partition", o->partition, "Slurm partition"),
                  cmd.add_option("--time", o->time, "Slurm time limit per point (e.g. 1:00:00)"),
                  cmd.add_option("--cpus-per-task", o->cpus_per_task, "Slurm CPUs per point (default threads_per_run)")
                      ->check(CLI::Range(1, 256)),
                  cmd.add_option("--sbatch-arg", o->sbatch_args, "an extra #SBATCH line (repeatable)")})
              extra->needs(slurm);
            status->excludes(collect)->excludes(slurm);
            points->excludes(status)->excludes(collect);
            compare->excludes(status)->excludes(collect)->excludes(slurm);
            return [o, compare] {
              if (compare->count() > 0 && o->compare.empty()) o->compare = "study";
              return run_sweep(*o);
            };
          }};
}

Command point_command() {
  return {"point", "Run (or resume) one point of a study in its directory: what the sweep's executors start",
          [](CLI::App& cmd) {
            auto dir = std::make_shared<std::string>();
            auto threads = std::make_shared<int>(0);
            cmd.add_option("dir", *dir, "the point's directory (out/<study>/<point>, with its case.toml)")
                ->required()
                ->check(CLI::ExistingDirectory);
            options::add_threads_option(cmd, *threads);
            return [dir, threads] { return run_study_point(*dir, *threads); };
          }};
}

}  // namespace ovaldem::cli
