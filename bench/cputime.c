/* cputime.c: runs a command and writes what it cost, for the benchmark
 * scripts that time whole renderer processes (bench/peers/run.sh,
 * bench/ao_cache.sh).
 *
 *     cputime OUT COMMAND [ARG...]
 *
 * runs COMMAND (its standard streams the caller's), waits for it with
 * wait4() and writes one line to the file OUT:
 *
 *     CPU WALL RSS
 *
 * CPU the seconds of user plus system time of the command and of the
 * children it waited for, to the microsecond; WALL the seconds from the
 * fork to the end of the wait on the monotonic clock; RSS its peak
 * resident set in KiB. The kernel keeps a task's run time in nanoseconds
 * and splits it into user and system by the ticks it sampled, so each of
 * the two comes in ticks' worth of precision but their sum does not
 * (/usr/bin/time reads the same figures and prints hundredths). The exit
 * status is the command's (128 + the signal that ended it; 127 when it
 * could not be run), and OUT is written only when it exited 0. */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

static double mono(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

int main(int argc, char **argv)
{
    if (argc < 3) {
        fprintf(stderr, "usage: cputime OUT COMMAND [ARG...]\n");
        return 2;
    }
    double t0 = mono();
    pid_t pid = fork();
    if (pid < 0) {
        fprintf(stderr, "cputime: fork: %s\n", strerror(errno));
        return 127;
    }
    if (pid == 0) {
        execvp(argv[2], &argv[2]);
        fprintf(stderr, "cputime: cannot run %s: %s\n", argv[2], strerror(errno));
        _exit(127);
    }
    int status;
    struct rusage ru;
    while (wait4(pid, &status, 0, &ru) < 0)
        if (errno != EINTR) {
            fprintf(stderr, "cputime: wait4: %s\n", strerror(errno));
            return 127;
        }
    double wall = mono() - t0;
    int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    if (code != 0)
        return code;
    double cpu = (double)ru.ru_utime.tv_sec + (double)ru.ru_stime.tv_sec +
                 1e-6 * (double)(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
    FILE *f = fopen(argv[1], "w");
    if (!f) {
        fprintf(stderr, "cputime: cannot write %s: %s\n", argv[1], strerror(errno));
        return 2;
    }
    fprintf(f, "%.6f %.6f %ld\n", cpu, wall, ru.ru_maxrss);
    if (fclose(f) != 0) {
        fprintf(stderr, "cputime: cannot write %s: %s\n", argv[1], strerror(errno));
        return 2;
    }
    return 0;
}
