#include "sweep_run.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <unistd.h>

namespace tethersim {

namespace fs = std::filesystem;

std::vector<std::string> SweepRunArguments(const SweepSpec& spec, const SweepRunSpec& run, const std::string& base,
                                           const std::string& user_base, const fs::path& out_dir,
                                           const std::vector<std::string>& extra) {
  std::vector<std::string> args = {"run"};
  if (!base.empty()) args.insert(args.end(), {base, "--as", user_base});
  args.insert(args.end(), {"--quiet", "--out", fs::absolute(out_dir).string()});
  for (const std::string& o : spec.Overrides(run)) args.insert(args.end(), {"--set", o});
  for (const std::string& o : extra) args.insert(args.end(), {"--set", o});
  return args;
}

pid_t SpawnRun(const std::string& exe, const std::vector<std::string>& args, const fs::path& stderr_file) {
  std::vector<char*> argv;
  argv.push_back(const_cast<char*>(exe.c_str()));
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const std::string err = stderr_file.string();
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() == 1) ::_exit(127);
    const int devnull = ::open("/dev/null", O_WRONLY);
    // A new file, not through a symbolic link left in the run folder.
    ::unlink(err.c_str());
    const int efd = ::open(err.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW, 0644);
    if (devnull >= 0) ::dup2(devnull, STDOUT_FILENO);
    if (efd >= 0) ::dup2(efd, STDERR_FILENO);
    ::execv(exe.c_str(), argv.data());
    ::_exit(127);
  }
  return pid;
}

std::string ShellQuoted(const std::string& a) {
  std::string q = "'";
  for (char c : a) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace tethersim
