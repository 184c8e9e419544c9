// `sprout batch slurm`: the job array and merge job of a manifest for Slurm
// (batch_slurm_command.hpp).
#include "batch_slurm_command.hpp"

#include <fcntl.h>
#include <poll.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#include "batch_task.hpp"
#include "sprout/base/input_error.hpp"
#include "sprout/batch/manifest.hpp"
#include "sprout/batch/result_store.hpp"
#include "sprout/batch/slurm_script.hpp"

extern char** environ;

namespace sprout::cli {
namespace {

namespace fs = std::filesystem;

// Exit codes (docs/cli.md): 0 written (and submitted), 1 the scripts were written but sbatch
// refused or failed, 2 bad input (nothing written).
constexpr int kSubmitFailed = 1;

struct SlurmOptions {
  std::string manifest;
  std::string out;
  std::size_t chunk = 1;
  std::size_t max_running = 0;
  bool submit = false;
  std::string sprout;
  std::vector<std::string> sbatch_options;
};

// The tasks of the manifest, checked as `sprout batch run` checks them before it runs any (JSON,
// fields, scenarios, seeders, refiners, options): a manifest the array would refuse is refused
// now. A folder that holds another manifest's results is refused too (batch run would).
std::size_t checked_tasks(const std::string& file, const fs::path& out) {
  Manifest manifest = read_manifest(file);
  if (manifest.entries.empty()) throw InputError("manifest", "'" + file + "' holds no task");
  ScenarioCache scenarios;
  load_task_scenarios(manifest, scenarios);
  check_task_plans(manifest, scenarios);
  if (const ManifestEntry* bad = first_invalid(manifest)) {
    throw InputError(file + " line " + std::to_string(bad->line) + ": " + bad->error->field,
                     bad->error->problem);
  }
  std::error_code ec;
  const fs::path copy = batch_manifest_file(out);
  if (fs::exists(copy, ec) && read_manifest(copy).text != manifest.text) {
    throw InputError("--out", "'" + copy.string() +
                                  "' holds another manifest: its results are not this one's "
                                  "(give another --out)");
  }
  return manifest.entries.size();
}

// The running program, for the jobs to run when --sprout is not given.
fs::path this_program() {
  std::error_code ec;
  fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot find the sprout program: " + ec.message());
  return self;
}

fs::path absolute_path(const std::string& path, const char* option) {
  std::error_code ec;
  fs::path absolute = fs::absolute(path, ec);
  if (ec) throw InputError(option, "cannot make '" + path + "' absolute: " + ec.message());
  return absolute.lexically_normal();
}

struct Ran {
  int status = -1;  // the exit code, or -1 when it did not start or was killed by a signal
  std::string out;
  std::string err;
};

// Runs argv[0] from PATH with stdin from /dev/null, and collects its stdout and stderr.
Ran run_program(const std::vector<std::string>& args) {
  Ran ran;
  int out_pipe[2];
  int err_pipe[2];
  if (pipe2(out_pipe, O_CLOEXEC) != 0)
    throw std::runtime_error("pipe: " + std::string(strerror(errno)));
  if (pipe2(err_pipe, O_CLOEXEC) != 0) {
    close(out_pipe[0]);
    close(out_pipe[1]);
    throw std::runtime_error("pipe: " + std::string(strerror(errno)));
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, out_pipe[1], 1);
  posix_spawn_file_actions_adddup2(&actions, err_pipe[1], 2);
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int spawned = posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(out_pipe[1]);
  close(err_pipe[1]);
  if (spawned != 0) {
    close(out_pipe[0]);
    close(err_pipe[0]);
    ran.err = "cannot run '" + args[0] + "': " + strerror(spawned);
    return ran;
  }
  pollfd fds[2] = {{out_pipe[0], POLLIN, 0}, {err_pipe[0], POLLIN, 0}};
  std::string* texts[2] = {&ran.out, &ran.err};
  int open_pipes = 2;
  while (open_pipes > 0) {
    if (poll(fds, 2, -1) < 0) {
      if (errno == EINTR) continue;
      break;
    }
    for (int k = 0; k < 2; ++k) {
      if (fds[k].fd < 0 || fds[k].revents == 0) continue;
      char buffer[4096];
      const ssize_t n = read(fds[k].fd, buffer, sizeof buffer);
      if (n > 0) {
        texts[k]->append(buffer, static_cast<std::size_t>(n));
      } else if (n == 0 || errno != EINTR) {
        close(fds[k].fd);
        fds[k].fd = -1;
        --open_pipes;
      }
    }
  }
  for (auto& fd : fds) {
    if (fd.fd >= 0) close(fd.fd);
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  ran.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  if (WIFSIGNALED(status))
    ran.err += std::string("killed by signal ") + strsignal(WTERMSIG(status));
  return ran;
}

std::string trimmed(std::string text) {
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return {};
  const auto last = text.find_last_not_of(" \t\r\n");
  return text.substr(first, last - first + 1);
}

// `sbatch --parsable ARGS...`: the job id, or nullopt after one line on stderr saying why not.
std::optional<std::string> submit(const std::vector<std::string>& args, const fs::path& script) {
  std::vector<std::string> command = {"sbatch", "--parsable"};
  command.insert(command.end(), args.begin(), args.end());
  command.push_back(script.string());
  const Ran ran = run_program(command);
  // --parsable: "JOBID" or "JOBID;CLUSTER".
  std::string id = trimmed(ran.out.substr(0, ran.out.find(';')));
  const bool numeric = !id.empty() && id.find_first_not_of("0123456789") == std::string::npos;
  if (ran.status == 0 && numeric) return id;
  std::string why = trimmed(ran.err);
  if (why.empty()) why = trimmed(ran.out);
  if (ran.status > 0)
    why = "exit code " + std::to_string(ran.status) + (why.empty() ? "" : ": " + why);
  if (ran.status == 0) why = "no job id in its output '" + trimmed(ran.out) + "'";
  std::cerr << "sprout: error: sbatch did not submit " << script.string() << " (" << one_line(why)
            << ")\n";
  return std::nullopt;
}

void write_file(const fs::path& path, const std::string& text, bool executable) {
  const fs::path temporary = path.string() + ".tmp";
  {
    std::ofstream out(temporary, std::ios::trunc);
    out << text;
    out.close();
    if (!out) throw std::runtime_error("cannot write '" + temporary.string() + "'");
  }
  if (executable) {
    fs::permissions(temporary,
                    fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec,
                    fs::perm_options::add);
  }
  fs::rename(temporary, path);
}

int run(const SlurmOptions& o) {
  // Everything is checked before anything is written.
  if (o.out.empty()) throw InputError("--out", "is required: the batch folder");
  if (o.chunk == 0) throw InputError("--chunk", "must be at least 1");
  if (!o.sbatch_options.empty() && o.sbatch_options.front().rfind('-', 0) != 0) {
    throw InputError("sbatch options",
                     "'" + o.sbatch_options.front() +
                         "' is not an option; sbatch options go after '--' (sprout batch slurm "
                         "MANIFEST --out DIR -- --partition=P ...)");
  }
  for (const auto& option : o.sbatch_options) {
    if (sprout::is_reserved_sbatch_option(option)) {
      throw InputError("sbatch options", "'" + option +
                                             "' is set by sprout itself (--array from --chunk "
                                             "and --max-running, --output under DIR/slurm/logs)");
    }
    if (option.find_first_of("\"\n\r") != std::string::npos) {
      throw InputError("sbatch options", "'" + option +
                                             "' has a double quote or a line break, which a "
                                             "#SBATCH line cannot hold");
    }
  }
  sprout::SlurmScriptOptions script;
  script.manifest = absolute_path(o.manifest, "manifest");
  script.out = absolute_path(o.out, "--out");
  script.tasks = checked_tasks(o.manifest, script.out);
  script.chunk = o.chunk;
  script.max_running = o.max_running;
  script.sbatch_options = o.sbatch_options;
  if (o.sprout.empty()) {
    script.sprout = this_program();
  } else {
    script.sprout = absolute_path(o.sprout, "--sprout");
    std::error_code ec;
    if (!fs::is_regular_file(script.sprout, ec) || access(script.sprout.c_str(), X_OK) != 0) {
      throw InputError("--sprout", "'" + o.sprout + "' is not an executable file");
    }
  }
  for (const fs::path& path : {script.manifest, script.out, script.sprout}) {
    if (path.string().find_first_of("\"\n\r") != std::string::npos) {
      throw InputError(path == script.out      ? "--out"
                       : path == script.sprout ? "--sprout"
                                               : "manifest",
                       "'" + path.string() +
                           "' has a double quote or a line break, which a #SBATCH line "
                           "cannot hold");
    }
  }
  std::string array_text;
  std::string merge_text;
  try {
    array_text = sprout::slurm_array_script(script);
    merge_text = sprout::slurm_merge_script(script);
  } catch (const std::invalid_argument& e) {
    throw InputError("", e.what());
  }

  std::error_code ec;
  fs::create_directories(sprout::slurm_log_folder(script.out), ec);
  if (ec) {
    throw InputError("--out", "cannot create folder '" +
                                  sprout::slurm_log_folder(script.out).string() +
                                  "': " + ec.message());
  }
  const fs::path array_path = sprout::slurm_array_script_path(script.out);
  const fs::path merge_path = sprout::slurm_merge_script_path(script.out);
  write_file(array_path, array_text, true);
  write_file(merge_path, merge_text, true);
  const std::size_t elements = sprout::slurm_array_size(script.tasks, script.chunk);
  std::cout << "wrote " << array_path.string() << ": " << script.tasks << " tasks in " << elements
            << " array elements of at most " << script.chunk << "\n"
            << "wrote " << merge_path.string() << ": merges into "
            << sprout::slurm_table_path(script.out).string() << "\n";
  if (!o.submit) {
    std::cout << "submit: jid=$(sbatch --parsable " << sprout::shell_word(array_path.string())
              << ") && sbatch --dependency=afterok:${jid%%;*} "
              << sprout::shell_word(merge_path.string()) << "\n";
    return 0;
  }
  const auto array_job = submit({}, array_path);
  if (!array_job) return kSubmitFailed;
  std::cout << "array job " << *array_job << "\n" << std::flush;
  const auto merge_job = submit({"--dependency=afterok:" + *array_job}, merge_path);
  if (!merge_job) {
    std::cerr << "sprout: the array job " << *array_job
              << " is submitted; submit the merge job yourself: sbatch --dependency=afterok:"
              << *array_job << " " << sprout::shell_word(merge_path.string()) << "\n";
    return kSubmitFailed;
  }
  std::cout << "merge job " << *merge_job << "\n";
  return 0;
}

}  // namespace

Command add_batch_slurm_command(CLI::App& batch) {
  auto o = std::make_shared<SlurmOptions>();
  auto* command = batch.add_subcommand("slurm",
                                       "Write a Slurm job array over the manifest's tasks and a "
                                       "merge job after it (--submit: submit)");
  command->add_option("manifest", o->manifest, "The manifest (JSON lines, one task a line)")
      ->required();
  command->add_option("--out", o->out, "The batch folder: results, and the scripts in DIR/slurm/")
      ->required();
  command
      ->add_option("--chunk", o->chunk,
                   "Tasks per array element, at most (the array has ceil(tasks / C) elements)")
      ->capture_default_str();
  command
      ->add_option("--max-running", o->max_running,
                   "Array elements running at once, at most (sbatch --array=...%K; 0: no "
                   "limit)")
      ->capture_default_str();
  command->add_flag("--submit", o->submit,
                    "Submit both: sbatch the array, then the merge job with "
                    "--dependency=afterok; print their job ids");
  command->add_option("--sprout", o->sprout,
                      "The sprout program the jobs run (default: this one), as seen on the nodes");
  command->add_option("sbatch", o->sbatch_options,
                      "More sbatch options for both scripts, after '--' (-- --partition=P "
                      "--time=1:00:00)");
  return {command, [o] { return run(*o); }};
}

}  // namespace sprout::cli
