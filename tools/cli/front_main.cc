/// @file
/// `bifurc`, the command users type: a small static program that answers what depends only on
/// the build (`--help`, `-h`, `--version`, `COMMAND --help`, `keys [SECTION]`) from text the
/// real command line printed at build time (tools/cli/static_text_gen.cc), and hands every other
/// command line, unchanged, to bifurc-full next to it (execv: same argv, same process), which
/// loads OpenCV, MuJoCo and CGAL. Start-up of the first kind is a few milliseconds instead of
/// the ~25 ms those libraries take to load (README, "Benchmarks"); the output is byte for byte
/// what bifurc-full prints (tests/tools/cli/front_test.cc).

#include <errno.h>
#include <limits.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include <string_view>

namespace {

struct StaticOutput {
  const char* arg1;
  const char* arg2;
  int argc;  // arguments after the program name
  int code;
  const char* out;
  const char* err;
};

struct KeyRow {
  const char* key;
  const char* line;
};

#include "bifurc_static_text.inc"

void WriteAll(FILE* f, std::string_view s) {
  if (!s.empty()) fwrite(s.data(), 1, s.size(), f);
}

/// Text with the program-name placeholder replaced by argv[0].
void Print(FILE* f, std::string_view text, std::string_view argv0) {
  const std::string_view ph = kArgv0Placeholder;
  for (size_t at; (at = text.find(ph)) != std::string_view::npos;) {
    WriteAll(f, text.substr(0, at));
    WriteAll(f, argv0);
    text.remove_prefix(at + ph.size());
  }
  WriteAll(f, text);
}

bool IsCommand(std::string_view s) {
  for (const char* c : kCommands)
    if (s == c) return true;
  return false;
}

/// The answer from the build when the command line is one of the static forms.
bool AnswerStatically(int argc, char** argv) {
  const int n = argc - 1;
  for (const StaticOutput& o : kOutputs) {
    if (o.argc != n || std::string_view(argv[1]) != o.arg1 || (n == 2 && std::string_view(argv[2]) != o.arg2))
      continue;
    Print(stdout, o.out, argv[0]);
    Print(stderr, o.err, argv[0]);
    fflush(stdout);
    _exit(o.code);
  }
  // keys [SECTION]: the rows whose key starts with SECTION (tools/cli/cmd_keys.cc). A section that
  // looks like an option or a command, or matches nothing, goes to bifurc-full (its parse, its
  // error).
  if ((n == 1 || n == 2) && std::string_view(argv[1]) == "keys") {
    const std::string_view section = n == 2 ? argv[2] : "";
    if (!section.empty() && (section[0] == '-' || IsCommand(section))) return false;
    bool any = false;
    for (const KeyRow& r : kKeyRows) any |= std::string_view(r.key).substr(0, section.size()) == section;
    if (!any) return false;
    WriteAll(stdout, kKeysHeader);
    for (const KeyRow& r : kKeyRows)
      if (std::string_view(r.key).substr(0, section.size()) == section) WriteAll(stdout, r.line);
    fflush(stdout);
    _exit(0);
  }
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc >= 2 && AnswerStatically(argc, argv)) return 0;
  char self[PATH_MAX];
  const ssize_t len = readlink("/proc/self/exe", self, sizeof(self) - 1);
  if (len <= 0) {
    fprintf(stderr, "bifurc: internal error: cannot find the running executable (/proc/self/exe: %s)\n",
            strerror(errno));
    return 3;
  }
  self[len] = '\0';
  char* slash = strrchr(self, '/');
  const char* name = "bifurc-full";
  if (slash == nullptr || static_cast<size_t>(slash - self) + 1 + strlen(name) >= sizeof(self)) {
    fprintf(stderr, "bifurc: internal error: cannot find bifurc-full beside %s\n", self);
    return 3;
  }
  strcpy(slash + 1, name);
  execv(self, argv);
  fprintf(stderr, "bifurc: internal error: cannot run %s (%s); it is built and installed beside bifurc\n", self,
          strerror(errno));
  return 3;
}
