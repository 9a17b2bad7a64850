// vkmorph_peak_rss FILE PROGRAM [ARGS...]: runs PROGRAM with ARGS, writes its peak resident memory in KiB to FILE
// and exits with its exit status (127 if it could not be run, 128 + the signal if one ended it).
//
// For the tests that bound a command's memory. A process's peak counts the memory of the process it was started
// from when that one was large (the test executable, after the tests before): this small program starts the
// measured one itself, so its figure is the command's own.
#include <cstdio>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

int main(int argc, char** argv) {
    if (argc < 3) {
        std::fprintf(stderr, "usage: vkmorph_peak_rss FILE PROGRAM [ARGS...]\n");
        return 2;
    }
    const pid_t pid = fork();
    if (pid < 0) return 127;
    if (pid == 0) {
        execvp(argv[2], argv + 2);
        _exit(127);
    }
    int status = 0;
    rusage usage{};
    if (wait4(pid, &status, 0, &usage) != pid) return 127;
    if (FILE* out = std::fopen(argv[1], "w")) {
        std::fprintf(out, "%ld\n", usage.ru_maxrss);
        std::fclose(out);
    }
    if (WIFEXITED(status)) return WEXITSTATUS(status);
    return WIFSIGNALED(status) ? 128 + WTERMSIG(status) : 127;
}
