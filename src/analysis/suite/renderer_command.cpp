#include "src/analysis/suite/renderer_command.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/syscall.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <thread>

#include "src/core/util/error.h"

extern char** environ;

namespace shadelab::suite {

namespace fs = std::filesystem;

std::vector<std::string> splitCommandTemplate(const std::string& text, const std::string& option) {
  std::vector<std::string> words;
  std::string word;
  bool inWord = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == ' ' || c == '\t' || c == '\n') {
      if (inWord) words.push_back(word);
      word.clear();
      inWord = false;
    } else if (c == '\'' || c == '"') {
      inWord = true;
      const std::size_t open = i;
      for (++i; i < text.size() && text[i] != c; ++i) {
        if (c == '"' && text[i] == '\\' && i + 1 < text.size() && (text[i + 1] == '"' || text[i + 1] == '\\'))
          ++i;
        word += text[i];
      }
      if (i >= text.size())
        throw InputError("", option,
                         std::string("the quote ") + c + " at character " + std::to_string(open + 1) +
                             " is never closed: close it, e.g. '" + c + "a path with spaces" + c + "'");
    } else {
      inWord = true;
      word += c;
    }
  }
  if (inWord) words.push_back(word);
  if (words.empty())
    throw InputError("", option,
                     "the command is empty; give a program and its arguments, e.g. "
                     "'my-renderer {scene} -o {out} --size {width}x{height} --method {method}'");
  return words;
}

std::vector<std::string> expandTemplate(const std::vector<std::string>& words, const SuiteCase& c,
                                        const std::string& out) {
  std::vector<std::string> argv;
  for (const std::string& w : words) {
    std::string s;
    for (std::size_t i = 0; i < w.size(); ++i) {
      if (w[i] != '{') {
        s += w[i];
        continue;
      }
      const std::size_t close = w.find('}', i);
      const std::string name = close == std::string::npos ? "" : w.substr(i + 1, close - i - 1);
      if (name == "scene")
        s += c.scenePath;
      else if (name == "out")
        s += out;
      else if (name == "width")
        s += std::to_string(c.width);
      else if (name == "height")
        s += std::to_string(c.height);
      else if (name == "method")
        s += c.method;
      else
        throw InputError("", "--renderer",
                         "'" + w +
                             "': unknown placeholder; the placeholders are {scene} {out} {width} {height} "
                             "{method}");
      i = close;
    }
    argv.push_back(s);
  }
  return argv;
}

namespace {

bool executable(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec) && ::access(p.c_str(), X_OK) == 0;
}

std::string onPath(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::string rest = path ? path : "";
  while (!rest.empty()) {
    const std::size_t colon = rest.find(':');
    const std::string dir = rest.substr(0, colon);
    rest = colon == std::string::npos ? "" : rest.substr(colon + 1);
    if (!dir.empty() && executable(fs::path(dir) / name)) return (fs::path(dir) / name).string();
  }
  return "";
}

// The program `name`: `given` (must exist), else the first of `near` (relative to the folder of
// the running shadelab) that exists, else PATH.
std::string findProgram(const std::string& name, const std::string& given, const std::string& option,
                        const std::string& self, const std::vector<std::string>& near) {
  if (!given.empty()) {
    if (!executable(given)) throw InputError(given, option, "is not an executable file");
    return given;
  }
  std::string looked;
  const fs::path selfDir = fs::path(self).parent_path();
  for (const std::string& rel : near) {
    const fs::path p = (selfDir / rel / name).lexically_normal();
    if (executable(p)) return p.string();
    if (looked.find(p.string() + ", ") == std::string::npos) looked += p.string() + ", ";
  }
  if (std::string p = onPath(name); !p.empty()) return p;
  throw InputError("", "--renderer",
                   name + " was not found (looked at " + looked +
                       "and on PATH); build it, or give its path with " + option + " PATH");
}

}  // namespace

Renderer parseRenderer(const std::string& spec, const RendererPaths& paths, int threadsPerCase) {
  Renderer r;
  r.spec = spec;
  const std::vector<std::string> words = splitCommandTemplate(spec);
  if (words.size() == 1 && words[0] == "gl") {
    const std::string gl =
        findProgram("shadelab-gl", paths.gl, "--gl", paths.selfPath, {".", "../gl", "../../src/gl"});
    r.single = {gl, "{scene}", "-o", "{out}", "--size", "{width}x{height}", "--method", "{method}"};
    r.batch = {gl, "--caselist", "{caselist}", "-o", "{outdir}"};
  } else if (words.size() == 1 && words[0] == "mesa") {
    const std::string mesa = findProgram("shadelab-mesa", paths.mesa, "--mesa", paths.selfPath,
                                         {".", "../tests/oracle", "../../tests/oracle"});
    r.single = {mesa, "{scene}", "-o", "{out}", "--method", "{method}", "--size", "{width}x{height}"};
  } else if (words[0].rfind("shadelab:", 0) == 0) {
    const std::string method = words[0].substr(9);
    if (method != "flat" && method != "gouraud")
      throw InputError(
          "", "--renderer",
          "'" + words[0] + "': shadelab's renderer takes the method flat or gouraud, e.g. shadelab:gouraud");
    r.method = method;
    r.single = {paths.selfPath,
                "render",
                "{scene}",
                "-o",
                "{out}",
                "--size",
                "{width}x{height}",
                "--method",
                method,
                "--threads",
                std::to_string(threadsPerCase > 0 ? threadsPerCase : 1)};
    r.single.insert(r.single.end(), words.begin() + 1, words.end());
  } else {
    const bool found =
        words[0].find('/') != std::string::npos ? executable(words[0]) : !onPath(words[0]).empty();
    if (!found)
      throw InputError("", "--renderer",
                       "'" + words[0] + "' " +
                           (words[0].find('/') != std::string::npos ? "is not an executable file"
                                                                    : "is not a program on PATH") +
                           "; give the renderer's path (or gl, mesa, shadelab:METHOD)");
    bool hasOut = false;
    for (const std::string& w : words) hasOut = hasOut || w.find("{out}") != std::string::npos;
    if (!hasOut)
      throw InputError(
          "", "--renderer",
          "'" + spec +
              "' is neither gl, mesa, shadelab:METHOD nor a command with {out} (where the "
              "renderer writes the image), e.g. 'my-gl {scene} {out} {width} {height} {method}'");
    SuiteCase probe;
    expandTemplate(words, probe, "");  // an unknown placeholder is refused now, not per case
    r.single = words;
  }
  return r;
}

std::string ChildResult::describe() const {
  switch (end) {
    case ChildEnd::Exited: return "exited with status " + std::to_string(code);
    case ChildEnd::Signalled:
      return "was killed by signal " + std::to_string(code) + " (" + ::strsignal(code) + ")";
    case ChildEnd::TimedOut:
      return "was still running after " + std::to_string(int(seconds + 0.5)) +
             " s (--timeout) and was killed";
    case ChildEnd::NotStarted: return std::string("could not be started: ") + std::strerror(code);
  }
  return "";
}

namespace {

// The process groups of the children running now, so that a runner stopped by a signal takes
// them with it (killRunningChildren). Slots are claimed and cleared with atomics only.
constexpr int kSlots = 1024;
std::atomic<pid_t> running[kSlots];

int claimSlot(pid_t pid) {
  for (int i = 0; i < kSlots; ++i) {
    pid_t none = 0;
    if (running[i].compare_exchange_strong(none, pid)) return i;
  }
  return -1;
}

void releaseSlot(int slot) {
  if (slot >= 0) running[slot].store(0);
}

}  // namespace

void killRunningChildren() {
  for (int i = 0; i < kSlots; ++i)
    if (const pid_t pid = running[i].load(); pid > 0) ::kill(-pid, SIGKILL);
}

ChildResult runChild(const std::vector<std::string>& argv, const std::string& stdoutPath,
                     const std::string& stderrPath, double timeoutSeconds) {
  ChildResult result;
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawnattr_t attr;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, stdoutPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                   0644);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, stderrPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                   0644);
  posix_spawnattr_init(&attr);
  // Its own process group, so that a timeout can kill the renderer and everything it started;
  // default signal handling, whatever the runner itself ignores.
  sigset_t defaults;
  sigemptyset(&defaults);
  sigaddset(&defaults, SIGPIPE);
  sigaddset(&defaults, SIGINT);
  sigaddset(&defaults, SIGTERM);
  posix_spawnattr_setsigdefault(&attr, &defaults);
  sigset_t none;
  sigemptyset(&none);
  posix_spawnattr_setsigmask(&attr, &none);
  posix_spawnattr_setpgroup(&attr, 0);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETSIGMASK);

  const auto start = std::chrono::steady_clock::now();
  pid_t pid = 0;
  const int rc = argv[0].find('/') == std::string::npos
                     ? posix_spawnp(&pid, args[0], &actions, &attr, args.data(), environ)
                     : posix_spawn(&pid, args[0], &actions, &attr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attr);
  if (rc != 0) {
    result.end = ChildEnd::NotStarted;
    result.code = rc;
    return result;
  }
  const int slot = claimSlot(pid);
  // Each worker thread waits for its own child, with no SIGCHLD handler the rest of the
  // process would have to share: poll() on a pidfd wakes the moment the child ends (or at the
  // timeout); without pidfds (kernels before 5.3), waitpid is polled with short sleeps.
  int status = 0;
  const int pidfd = int(::syscall(SYS_pidfd_open, pid, 0));
  auto pause = std::chrono::milliseconds(1);
  for (;;) {
    const pid_t got = ::waitpid(pid, &status, WNOHANG);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (got == pid) {
      result.seconds = seconds;
      break;
    }
    if (got < 0 && errno != EINTR) {
      if (pidfd >= 0) ::close(pidfd);
      releaseSlot(slot);
      result.end = ChildEnd::NotStarted;
      result.code = errno;
      return result;
    }
    if (timeoutSeconds > 0 && seconds > timeoutSeconds) {
      if (pidfd >= 0) ::close(pidfd);
      ::kill(-pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      releaseSlot(slot);
      result.end = ChildEnd::TimedOut;
      result.code = SIGKILL;
      result.seconds = seconds;
      return result;
    }
    if (pidfd >= 0) {
      pollfd p{pidfd, POLLIN, 0};
      const int ms = timeoutSeconds > 0 ? int((timeoutSeconds - seconds) * 1000.0) + 1 : -1;
      ::poll(&p, 1, ms);
    } else {
      std::this_thread::sleep_for(pause);
      pause = std::min(pause * 2, std::chrono::milliseconds(20));
    }
  }
  if (pidfd >= 0) ::close(pidfd);
  // Whatever the renderer left running in its group goes with it.
  ::kill(-pid, SIGKILL);
  releaseSlot(slot);
  if (WIFEXITED(status)) {
    result.end = ChildEnd::Exited;
    result.code = WEXITSTATUS(status);
  } else {
    result.end = ChildEnd::Signalled;
    result.code = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
  }
  return result;
}

}  // namespace shadelab::suite
