#pragma once
/// @file
/// Commands from outside (a segmentation network, a whole method; docs/your-method.md): an argv
/// template with placeholders, run without a shell in a process group of its own, with a
/// timeout, its output captured; and the text a stage key hashes for it (the command line and
/// the bytes of the files it names). The segmentation backend `command`
/// (pipeline/segmentation/segmentation_command.h) and the method backend `command`
/// (pipeline/method/outside_method.h) run through here.
///
/// Placeholders: `$NAME` in any argument is replaced by the value the caller gives for NAME
/// (upper-case letters, digits and underscores: `$IN`, `$OUT`, `$SPACING_X_MM`); `$$` is a
/// literal `$`, and so is a `$` before no such name (`$!`). Nothing else is expanded: no shell,
/// no environment variables, no globs (a `sh -c` script's own `$1` is written `$$1`).

#include <atomic>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace bifurc {

/// Thrown by RunCommand when its `cancel` flag was set while the command ran (the command's
/// process group has been killed). The runner turns it into RunCancelled.
class CommandCancelled : public std::runtime_error {
 public:
  CommandCancelled() : std::runtime_error("the command was cancelled") {}
};

/// Checks an argv template before anything runs: not empty, every `$NAME` one of `known`, each
/// of `required` present, and the program (the first argument) found: a path to an executable
/// file, or a name found on PATH. Throws InputError naming `key`, the command and what is wrong.
void CheckCommandTemplate(const std::vector<std::string>& argv, const std::string& key,
                          const std::vector<std::string>& known, const std::vector<std::string>& required);

/// The template with every `$NAME` replaced by values.at(NAME) and `$$` by `$` (CheckCommandTemplate
/// first: an unknown name is an always-on check failure here).
std::vector<std::string> ExpandCommand(const std::vector<std::string>& argv,
                                       const std::map<std::string, std::string>& values);

/// The command as one line for messages: `[prog arg1 "arg with space"]`, control characters
/// escaped, long commands cut.
std::string CommandText(const std::vector<std::string>& argv);

/// The executable `program` names: itself when it contains a '/', else the first executable
/// file of that name on PATH; empty when there is none.
std::string FindExecutable(const std::string& program);

/// What a stage key hashes for a command template (docs/your-method.md, "Caching"): the
/// arguments as written, and for each argument (and the part after the first '=' of an
/// `--option=value` argument) that names an existing regular file, relative to the current
/// directory, a hash of the file's bytes; the program found on PATH is hashed too. A changed
/// script, model or weights file named in the command is another command. Hashes are kept per
/// (path, size, modification time) in the process, so a sweep's thousands of keys read each
/// file once.
std::string CommandInputsText(const std::vector<std::string>& argv);

/// How a command ended.
struct CommandResult {
  int exit_status = -1;      ///< its exit status when it exited, else -1
  int signal = 0;            ///< the signal that ended it (0: it exited)
  bool timed_out = false;    ///< it outlived the timeout and was killed with its process group
  std::string stderr_tail;   ///< the last lines of what it wrote on stderr
  double seconds = 0;        ///< wall-clock time
  bool ok() const { return !timed_out && signal == 0 && exit_status == 0; }
};

/// Runs `argv` (expanded) without a shell: stdin from /dev/null, stdout and stderr into
/// `log_dir`/stdout.txt and stderr.txt (the folder must exist), in a new process group that
/// dies with the calling thread (PR_SET_PDEATHSIG) and is killed with SIGKILL when the command
/// outlives `timeout_s` or `cancel` is set; what is left of the group when the command ends is
/// killed too. Throws InputError when the program cannot be started ("KEY: cannot run
/// PROGRAM: REASON"), CommandCancelled when `cancel` was set.
CommandResult RunCommand(const std::vector<std::string>& argv, double timeout_s, const std::string& log_dir,
                         const std::string& key, const std::atomic<bool>* cancel = nullptr);

/// RunCommand on the template expanded with `values`, and a command that did not end well as an
/// InputError naming the template (not the expanded folders, which differ at every run): "KEY:
/// [prog $IN $OUT] exited with status 3 (stderr ends: ...)", "... was killed by signal 9 ...",
/// "... outlived its timeout of 5 s (KEY_timeout_s) and was killed with its process group ...".
CommandResult RunCommandOrThrow(const std::vector<std::string>& argv_template,
                                const std::map<std::string, std::string>& values, double timeout_s,
                                const std::string& log_dir, const std::string& key,
                                const std::atomic<bool>* cancel = nullptr);

/// A fresh folder under the system's temporary folder (`$TMPDIR` or /tmp), named
/// bifurc-PREFIX-XXXXXX, removed with everything in it when the object goes, however the work in
/// it ended. Throws InputError when it cannot be made.
class TempFolder {
 public:
  explicit TempFolder(const std::string& prefix);
  ~TempFolder();
  TempFolder(const TempFolder&) = delete;
  TempFolder& operator=(const TempFolder&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

}  // namespace bifurc
