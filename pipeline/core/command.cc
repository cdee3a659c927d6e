#include "pipeline/core/command.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <mutex>
#include <sstream>
#include <thread>

#include "pipeline/core/check.h"
#include "pipeline/core/file_io.h"
#include "pipeline/core/hash.h"

namespace bifurc {

namespace {

namespace fs = std::filesystem;

bool NameChar(char c) { return (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_'; }

// The placeholders of one argument, in order ("$$" is not one).
std::vector<std::string> PlaceholdersOf(const std::string& arg) {
  std::vector<std::string> out;
  for (size_t i = 0; i < arg.size(); ++i) {
    if (arg[i] != '$') continue;
    if (i + 1 < arg.size() && arg[i + 1] == '$') {
      ++i;
      continue;
    }
    size_t j = i + 1;
    while (j < arg.size() && NameChar(arg[j])) ++j;
    if (j > i + 1) out.push_back(arg.substr(i + 1, j - i - 1));  // a '$' before no name is itself
    i = j - 1;
  }
  return out;
}

bool Executable(const std::string& path) {
  struct stat st{};
  return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(path.c_str(), X_OK) == 0;
}

// The hash of a file's bytes, kept per (path, size, modification time) in the process.
std::string FileHash(const std::string& path) {
  struct stat st{};
  if (::stat(path.c_str(), &st) != 0) return "";
  const std::string id = path + "|" + std::to_string(st.st_size) + "|" + std::to_string(st.st_mtim.tv_sec) + "." +
                         std::to_string(st.st_mtim.tv_nsec);
  static std::mutex mutex;
  static std::map<std::string, std::string> memo;
  {
    std::lock_guard<std::mutex> lock(mutex);
    auto it = memo.find(id);
    if (it != memo.end()) return it->second;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) return "";
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string hash = HashHex(HashText(bytes));
  std::lock_guard<std::mutex> lock(mutex);
  memo[id] = hash;
  return hash;
}

// The last `lines` non-empty lines of a text file's last 4 kB, joined by " | ".
std::string TailOf(const std::string& path, int lines) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "";
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  const std::streamoff start = size > 4096 ? size - 4096 : 0;
  in.seekg(start);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::vector<std::string> kept;
  std::stringstream ss(text);
  std::string line;
  while (std::getline(ss, line)) {
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
    if (!line.empty()) kept.push_back(line);
  }
  std::string out;
  const size_t first = kept.size() > static_cast<size_t>(lines) ? kept.size() - lines : 0;
  for (size_t i = first; i < kept.size(); ++i) out += (out.empty() ? "" : " | ") + kept[i];
  return out;
}

void KillGroup(pid_t pgid) {
  if (pgid > 0) ::kill(-pgid, SIGKILL);
}

}  // namespace

void CheckCommandTemplate(const std::vector<std::string>& argv, const std::string& key,
                          const std::vector<std::string>& known, const std::vector<std::string>& required) {
  std::string names;
  for (const std::string& k : known) names += (names.empty() ? "$" : ", $") + k;
  if (argv.empty())
    throw InputError(key + ": empty: give the command as a list of arguments, e.g. [my_program, $IN, $OUT] "
                           "(placeholders " + names + ")");
  std::vector<bool> seen(required.size(), false);
  for (const std::string& arg : argv)
    for (const std::string& p : PlaceholdersOf(arg)) {
      if (std::find(known.begin(), known.end(), p) == known.end())
        throw InputError(key + ": unknown placeholder $" + Printable(p, 40) + " in " + CommandText(argv) +
                         " (known: " + names + "; $$ is a literal $)");
      for (size_t i = 0; i < required.size(); ++i) seen[i] = seen[i] || p == required[i];
    }
  for (size_t i = 0; i < required.size(); ++i)
    if (!seen[i])
      throw InputError(key + ": " + CommandText(argv) + " does not name $" + required[i] +
                       " (the harness's folders are made for each run: the command must take them as arguments)");
  const std::string program = FindExecutable(argv[0]);
  if (program.empty())
    throw InputError(key + ": " + CommandText(argv) + ": cannot run " + Printable(argv[0], 120) +
                     (argv[0].find('/') != std::string::npos ? ": not an executable file"
                                                              : ": no executable of that name on PATH"));
}

std::vector<std::string> ExpandCommand(const std::vector<std::string>& argv,
                                       const std::map<std::string, std::string>& values) {
  std::vector<std::string> out;
  for (const std::string& arg : argv) {
    std::string e;
    for (size_t i = 0; i < arg.size(); ++i) {
      if (arg[i] != '$') {
        e += arg[i];
        continue;
      }
      if (i + 1 < arg.size() && arg[i + 1] == '$') {
        e += '$';
        ++i;
        continue;
      }
      size_t j = i + 1;
      while (j < arg.size() && NameChar(arg[j])) ++j;
      if (j == i + 1) {  // a '$' before no name is itself ("$!", "$?")
        e += '$';
        continue;
      }
      const std::string name = arg.substr(i + 1, j - i - 1);
      auto it = values.find(name);
      BIFURC_CHECK_MSG(it != values.end(), "ExpandCommand: no value for $" << name);
      e += it->second;
      i = j - 1;
    }
    out.push_back(e);
  }
  return out;
}

std::string CommandText(const std::vector<std::string>& argv) {
  std::string t = "[";
  for (size_t i = 0; i < argv.size(); ++i) {
    const std::string& a = argv[i];
    const bool quote = a.empty() || a.find_first_of(" \t\"'") != std::string::npos;
    t += (i ? " " : "") + (quote ? "\"" + a + "\"" : a);
  }
  return Printable(t, 160) + "]";
}

std::string FindExecutable(const std::string& program) {
  if (program.empty()) return "";
  if (program.find('/') != std::string::npos) return Executable(program) ? program : "";
  const char* path = std::getenv("PATH");
  std::stringstream ss(path ? path : "/usr/local/bin:/usr/bin:/bin");
  std::string dir;
  while (std::getline(ss, dir, ':')) {
    const std::string candidate = (dir.empty() ? std::string(".") : dir) + "/" + program;
    if (Executable(candidate)) return candidate;
  }
  return "";
}

std::string CommandInputsText(const std::vector<std::string>& argv) {
  std::string text = "argv:" + std::to_string(argv.size());
  for (const std::string& a : argv) text += "|" + std::to_string(a.size()) + ":" + a;
  auto add_file = [&text](const std::string& path) {
    if (path.empty() || CheckRegularFile(path)) return;
    const std::string hash = FileHash(path);
    if (!hash.empty()) text += "|file:" + path + "=" + hash;
  };
  for (size_t i = 0; i < argv.size(); ++i) {
    const std::string& a = argv[i];
    if (i == 0 && a.find('/') == std::string::npos) add_file(FindExecutable(a));
    else add_file(a);
    const size_t eq = a.find('=');
    if (eq != std::string::npos && a.rfind("-", 0) == 0) add_file(a.substr(eq + 1));
  }
  return text;
}

CommandResult RunCommand(const std::vector<std::string>& argv, double timeout_s, const std::string& log_dir,
                         const std::string& key, const std::atomic<bool>* cancel) {
  BIFURC_CHECK(!argv.empty());
  const std::string program = FindExecutable(argv[0]);
  if (program.empty())
    throw InputError(key + ": " + CommandText(argv) + ": cannot run " + Printable(argv[0], 120) +
                     ": no such executable");
  const std::string out_path = log_dir + "/stdout.txt", err_path = log_dir + "/stderr.txt";
  // Everything the child needs, made before fork (only async-signal-safe calls after it).
  std::vector<std::vector<char>> storage;
  std::vector<char*> args;
  for (const std::string& a : argv) storage.emplace_back(a.c_str(), a.c_str() + a.size() + 1);
  for (auto& s : storage) args.push_back(s.data());
  args.push_back(nullptr);
  const int in_fd = ::open("/dev/null", O_RDONLY | O_CLOEXEC);
  const int out_fd = ::open(out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  const int err_fd = ::open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  int report[2] = {-1, -1};  // the child writes errno here when exec fails
  if (in_fd < 0 || out_fd < 0 || err_fd < 0 || ::pipe2(report, O_CLOEXEC) != 0) {
    const std::string why = std::strerror(errno);
    for (int fd : {in_fd, out_fd, err_fd, report[0], report[1]})
      if (fd >= 0) ::close(fd);
    throw InputError(key + ": cannot set up the command's output in " + log_dir + ": " + why);
  }
  const pid_t parent = ::getpid();
  const auto t0 = std::chrono::steady_clock::now();
  const pid_t pid = ::fork();
  if (pid == 0) {
    // The child: its own process group, killed when the thread that started it ends, default
    // signal handling, stdin from /dev/null, stdout and stderr into the log files.
    ::setpgid(0, 0);
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(127);
    sigset_t none;
    sigemptyset(&none);
    ::sigprocmask(SIG_SETMASK, &none, nullptr);
    for (int sig : {SIGPIPE, SIGINT, SIGTERM, SIGQUIT, SIGHUP}) ::signal(sig, SIG_DFL);
#ifdef SYS_close_range
    ::syscall(SYS_close_range, 3u, ~0u, 4u /* CLOSE_RANGE_CLOEXEC: no other descriptor of ours leaks into it */);
#endif
    ::dup2(in_fd, 0);
    ::dup2(out_fd, 1);
    ::dup2(err_fd, 2);
    ::execv(program.c_str(), args.data());
    const int e = errno;
    ssize_t ignored = ::write(report[1], &e, sizeof(e));
    (void)ignored;
    ::_exit(127);
  }
  for (int fd : {in_fd, out_fd, err_fd, report[1]}) ::close(fd);
  if (pid < 0) {
    ::close(report[0]);
    throw InputError(key + ": cannot start " + CommandText(argv) + ": " + std::strerror(errno));
  }
  ::setpgid(pid, pid);  // also from here, so that the group exists before it could be killed
  int exec_errno = 0;
  const ssize_t got = ::read(report[0], &exec_errno, sizeof(exec_errno));
  ::close(report[0]);
  int status = 0;
  if (got == static_cast<ssize_t>(sizeof(exec_errno))) {
    ::waitpid(pid, &status, 0);
    throw InputError(key + ": cannot run " + Printable(program, 120) + ": " + std::strerror(exec_errno));
  }
  // Wait, polling the timeout and the cancel flag.
  CommandResult r;
  bool cancelled = false;
  while (true) {
    const pid_t w = ::waitpid(pid, &status, WNOHANG);
    if (w == pid) break;
    if (w < 0 && errno != EINTR) break;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (elapsed > timeout_s || (cancel && cancel->load())) {
      r.timed_out = !(cancel && cancel->load());
      cancelled = !r.timed_out;
      KillGroup(pid);
      while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
      }
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(elapsed < 1 ? 2 : 20));
  }
  KillGroup(pid);  // what the command left running in its group
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (cancelled) throw CommandCancelled();
  if (WIFEXITED(status)) r.exit_status = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) r.signal = WTERMSIG(status);
  r.stderr_tail = TailOf(err_path, 3);
  return r;
}

CommandResult RunCommandOrThrow(const std::vector<std::string>& argv, const std::map<std::string, std::string>& values,
                                double timeout_s, const std::string& log_dir, const std::string& key,
                                const std::atomic<bool>* cancel) {
  const CommandResult r = RunCommand(ExpandCommand(argv, values), timeout_s, log_dir, key, cancel);
  if (r.ok()) return r;
  std::ostringstream what;
  what << key << ": " << CommandText(argv);
  if (r.timed_out) {
    std::ostringstream t;
    t << timeout_s;
    what << " outlived its timeout of " << t.str() << " s (" << key << "_timeout_s) and was killed with its process group";
  } else if (r.signal != 0) {
    what << " was killed by signal " << r.signal << " (" << Printable(::strsignal(r.signal), 40) << ")";
  } else {
    what << " exited with status " << r.exit_status;
  }
  what << (r.stderr_tail.empty() ? std::string(" (nothing on stderr)")
                                 : " (stderr ends: " + Printable(r.stderr_tail, 400) + ")");
  throw InputError(what.str());
}

TempFolder::TempFolder(const std::string& prefix) {
  std::error_code ec;
  fs::path base = fs::temp_directory_path(ec);
  if (ec) base = "/tmp";
  std::string pattern = (base / ("bifurc-" + prefix + "-XXXXXX")).string();
  std::vector<char> buf(pattern.begin(), pattern.end());
  buf.push_back('\0');
  if (::mkdtemp(buf.data()) == nullptr)
    throw InputError(pattern + ": cannot make a temporary folder: " + std::strerror(errno));
  path_ = buf.data();
}

TempFolder::~TempFolder() {
  std::error_code ec;
  fs::remove_all(path_, ec);
}

}  // namespace bifurc
