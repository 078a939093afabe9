#include "app/sweep_runner.hpp"

#include "workbench/base/error.hpp"
#include "workbench/geometry/mesh_cache.hpp"
#include "workbench/output/atomic_file.hpp"
#include "workbench/output/gauge_record.hpp"
#include "workbench/run/interrupt.hpp"

#include <cerrno>
#include <chrono>
#include <csignal>
#include <fmt/format.h>
#include <fstream>
#include <map>
#include <sstream>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

namespace sb::cli {
namespace fs = std::filesystem;

std::pair<std::string, std::vector<std::string>> parse_vary(const std::string& vary) {
  const auto eq = vary.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == vary.size())
    throw InputError(fmt::format("--vary '{}': expected KEY=V1,V2,...", vary));
  std::vector<std::string> values;
  std::string rest = vary.substr(eq + 1), v;
  size_t pos = 0;
  while (pos <= rest.size()) {
    const size_t comma = rest.find(',', pos);
    v = rest.substr(pos, comma == std::string::npos ? std::string::npos : comma - pos);
    if (v.empty()) throw InputError(fmt::format("--vary '{}': empty value", vary));
    values.push_back(v);
    if (comma == std::string::npos) break;
    pos = comma + 1;
  }
  return {vary.substr(0, eq), values}; // "K1+K2" keys are expanded by linked_keys()
}

std::vector<std::string> linked_keys(const std::string& key) {
  std::vector<std::string> keys;
  size_t pos = 0;
  while (true) {
    const size_t plus = key.find('+', pos);
    keys.push_back(key.substr(pos, plus == std::string::npos ? std::string::npos : plus - pos));
    if (plus == std::string::npos) break;
    pos = plus + 1;
  }
  return keys;
}

namespace {

pid_t spawn(const SweepJob& job, const fs::path& case_file, const fs::path& cache_dir) {
  const fs::path self = fs::read_symlink("/proc/self/exe");
  std::vector<std::string> args = {self.string(), "run",   case_file.string(), "--method",
                                   job.method,    "--out", job.dir.string(),   "--quiet",
                                   "--threads",   "1",     "--cache",          cache_dir.string()};
  for (const auto& o : job.overrides) {
    args.push_back("--set");
    args.push_back(o);
  }
  if (job.realizations > 1) {
    args.push_back("--realizations");
    args.push_back(std::to_string(job.realizations));
  }
  const pid_t pid = fork();
  if (pid < 0) throw RunError("sweep: fork failed");
  if (pid == 0) {
    // Its own process group: a Ctrl-C on the terminal reaches the sweep alone, which forwards
    // it once to each child (two signals would end a child before it writes its summary).
    setpgid(0, 0);
    const fs::path log = job.dir / "run.log";
    FILE* f = std::freopen(log.c_str(), "w", stdout);
    if (f) dup2(fileno(stdout), fileno(stderr));
    std::vector<char*> argv;
    for (auto& a : args)
      argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  return pid;
}

// The build that runs the sweep's children: this executable, byte for byte. A rebuilt shockbench
// (another commit, another compiler flag) never reuses a run of the old one.
const std::string& build_fingerprint() {
  static const std::string id =
      fnv1a_hex(read_file_text(fs::read_symlink("/proc/self/exe"), "executable"));
  return id;
}

// The resolved scene without its "[default]" marks: a key set to its default value on the
// command line is the same scene as the key left out.
std::string resolved_values(const std::string& resolved_toml) {
  static const std::string mark = " [default]";
  std::string out, line;
  std::istringstream in(resolved_toml);
  while (std::getline(in, line)) {
    if (line.size() >= mark.size() &&
        line.compare(line.size() - mark.size(), mark.size(), mark) == 0)
      line.resize(line.size() - mark.size());
    out += line + "\n";
  }
  return out;
}

} // namespace

// What a finished run depends on: the resolved scene, the text of every file it was read from
// (case, .geo, cards, experiment: an edited card changes the key even when the case does not),
// the method, the ensemble size and the build.
std::string reuse_key(const Scene& s, const std::string& method, long realizations) {
  std::string key = resolved_values(s.resolved_toml) + "\nmethod=" + method +
                    "\nrealizations=" + std::to_string(realizations) +
                    "\nbuild=" + build_fingerprint() + "\n";
  for (const auto& f : s.input_files)
    key += f.string() + "\n" + read_file_text(f, "input of the scene") + "\n";
  return fnv1a_hex(key);
}

namespace {

nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

} // namespace

std::vector<nlohmann::json> run_sweep_jobs(const std::vector<SweepJob>& jobs,
                                           const fs::path& case_file, const fs::path& cache_dir,
                                           int parallel, bool failures_are_results) {
  const auto t0 = std::chrono::steady_clock::now();
  std::map<pid_t, size_t> running;
  size_t next = 0, finished = 0;
  auto report = [&](size_t i, const char* what) {
    ++finished;
    const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double eta = el / finished * (jobs.size() - finished);
    std::string desc;
    for (const auto& [k, v] : jobs[i].point)
      desc += fmt::format(" {}={}", k, v);
    fmt::print(stderr, "[sweep] run {} of {} {}: {}{} (elapsed {:.0f} s, ETA {:.0f} s)\n", finished,
               jobs.size(), what, jobs[i].method, desc, el, eta);
  };
  while (next < jobs.size() || !running.empty()) {
    while (next < jobs.size() && static_cast<int>(running.size()) < parallel) {
      const SweepJob& job = jobs[next];
      fs::create_directories(job.dir);
      if (fs::exists(job.dir / "done") &&
          (fs::exists(job.dir / "summary.json") || fs::exists(job.dir / "exit.json"))) {
        report(next++, "reused");
        continue;
      }
      fs::remove(job.dir / "done");
      fs::remove(job.dir / "exit.json");
      running[spawn(job, case_file, cache_dir)] = next++;
    }
    if (running.empty()) break;
    int status = 0;
    rusage use{};
    const pid_t pid = interrupt_requested() ? -1 : wait4(-1, &status, 0, &use);
    if (pid < 0 && interrupt_requested()) {
      // Forward the signal: each child stops at the end of its step and writes its summary;
      // wait for all of them, so none runs on orphaned.
      for (const auto& [p, k] : running)
        kill(p, interrupt_signal());
      while (!running.empty()) {
        const pid_t q = wait4(-1, &status, 0, nullptr);
        if (q > 0)
          running.erase(q);
        else if (errno != EINTR)
          break;
      }
      throw Interrupted(fmt::format("sweep: {} of {} runs finished (kept in {}; the same sweep "
                                    "again resumes them)",
                                    finished, jobs.size(),
                                    jobs.front().dir.parent_path().string()));
    }
    if (pid < 0 && errno == EINTR) continue;
    if (pid < 0) throw RunError("sweep: wait failed");
    const size_t i = running.at(pid);
    running.erase(pid);
    const SweepJob& job = jobs[i];
    const int exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    if (exit_code != 0 && failures_are_results) {
      write_file_atomically(job.dir / "exit.json",
                            nlohmann::json{{"exit_code", exit_code}}.dump() + "\n");
      write_file_atomically(job.dir / "done", "exit " + std::to_string(exit_code) + "\n");
      report(i, exit_code == 3 ? "stopped" : "failed");
      continue;
    }
    if (exit_code != 0) {
      for (const auto& [p, k] : running)
        kill(p, SIGTERM);
      throw RunError(fmt::format("sweep: run in {} failed (see {})", job.dir.string(),
                                 (job.dir / "run.log").string()));
    }
    const double max_rss_mib = use.ru_maxrss / 1024.0; // Linux reports KiB
    write_file_atomically(job.dir / "resources.json",
                          nlohmann::json{{"max_rss_MiB", max_rss_mib}}.dump() + "\n");
    write_file_atomically(job.dir / "done", "ok\n");
    report(i, "done");
  }
  std::vector<nlohmann::json> out;
  for (const auto& job : jobs) {
    if (fs::exists(job.dir / "exit.json")) {
      out.push_back(read_json(job.dir / "exit.json"));
      continue;
    }
    nlohmann::json s = read_json(job.dir / "summary.json");
    nlohmann::json m = s["methods"][job.method];
    if (fs::exists(job.dir / "resources.json"))
      m["max_rss_MiB"] = read_json(job.dir / "resources.json")["max_rss_MiB"];
    m["exit_code"] = 0;
    out.push_back(m);
  }
  return out;
}

} // namespace sb::cli
