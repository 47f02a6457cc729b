// minigl-bench-launch: runs a program and reports its wall time and peak resident
// memory, as GNU time's "%e %M" does but with millisecond resolution (a first frame of
// miniGL is far below time's 10 ms steps), and its CPU time (user + system), which a
// loaded machine inflates much less than wall time. Writes
// "WALL_SECONDS MAXRSS_KIB STATUS CPU_SECONDS" to stderr, or to FILE with -o FILE so that
// it stays apart from the program's own output.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <ctime>

int main(int argc, char** argv) {
  const char* out_path = nullptr;
  int first = 1;
  if (argc > 2 && std::strcmp(argv[1], "-o") == 0) {
    out_path = argv[2];
    first = 3;
  }
  if (argc <= first) {
    std::fprintf(stderr, "usage: minigl-bench-launch [-o FILE] PROGRAM [ARGS...]\n");
    return 2;
  }
  timespec t0{}, t1{};
  clock_gettime(CLOCK_MONOTONIC, &t0);
  const pid_t pid = fork();
  if (pid < 0) {
    std::perror("fork");
    return 1;
  }
  if (pid == 0) {
    execvp(argv[first], argv + first);
    std::perror(argv[first]);
    _exit(127);
  }
  int status = 0;
  rusage usage{};
  if (wait4(pid, &status, 0, &usage) < 0) {
    std::perror("wait4");
    return 1;
  }
  clock_gettime(CLOCK_MONOTONIC, &t1);
  const double wall = static_cast<double>(t1.tv_sec - t0.tv_sec) + 1e-9 * static_cast<double>(t1.tv_nsec - t0.tv_nsec);
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  std::FILE* out = out_path ? std::fopen(out_path, "w") : stderr;
  if (!out) {
    std::perror(out_path);
    return 1;
  }
  const auto seconds = [](const timeval& t) {
    return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec);
  };
  std::fprintf(out, "%.4f %ld %d %.4f\n", wall, usage.ru_maxrss, code,
               seconds(usage.ru_utime) + seconds(usage.ru_stime));
  if (out != stderr) std::fclose(out);
  return code;
}
