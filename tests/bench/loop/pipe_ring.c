/* The floor of the tick protocol: a ring of processes relaying one frame over pipes, timed.
 *
 *   pipe_ring FRAME_FILE ROUNDS HOPS                  relays are this program (read, write)
 *   pipe_ring FRAME_FILE ROUNDS HOPS -- CMD [ARG...]  relays are CMD (e.g. frames cat)
 *
 * This process is one member of the ring: it writes the frame (the bytes of FRAME_FILE), HOPS - 1
 * relays pass it on, and it reads it back, ROUNDS times after 100 rounds of warm-up. It prints
 * one line "hop_us WALL cpu_us CPU": wall-clock and CPU time (user + system of every process of
 * the ring, sampled from /proc at the start and end of the timed rounds, so that the relays'
 * start-up is not counted) per frame per hop. Plain C and read(2)/write(2) only, so that it
 * measures the pipes and the scheduler, not a library: tests/bench/loop/protocol_cost.sh compares
 * stride's tools with it. */
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/time.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

static void die(const char* what) {
  perror(what);
  exit(1);
}

static void read_exactly(int fd, char* buf, size_t n) {
  while (n > 0) {
    ssize_t r = read(fd, buf, n);
    if (r <= 0) {
      if (r == 0) exit(0); /* the ring closed: the end */
      die("read");
    }
    buf += r;
    n -= (size_t)r;
  }
}

static void write_all(int fd, const char* buf, size_t n) {
  while (n > 0) {
    ssize_t w = write(fd, buf, n);
    if (w < 0) die("write");
    buf += w;
    n -= (size_t)w;
  }
}

static double seconds(const struct timeval* t) {
  return (double)t->tv_sec + 1e-6 * (double)t->tv_usec;
}

/* CPU seconds of this process and of the relays so far. */
static double ring_cpu(const pid_t* pids, int n) {
  struct rusage self;
  getrusage(RUSAGE_SELF, &self);
  double cpu = seconds(&self.ru_utime) + seconds(&self.ru_stime);
  const double tick = (double)sysconf(_SC_CLK_TCK);
  for (int i = 0; i < n; ++i) {
    char path[64], line[1024];
    snprintf(path, sizeof path, "/proc/%d/stat", (int)pids[i]);
    FILE* f = fopen(path, "r");
    if (!f) continue;
    const size_t len = fread(line, 1, sizeof line - 1, f);
    fclose(f);
    line[len] = 0;
    const char* p = strrchr(line, ')'); /* fields after the command name: state is field 3 */
    unsigned long utime = 0, stime = 0;
    if (p &&
        sscanf(p + 2, "%*c %*d %*d %*d %*d %*d %*u %*u %*u %*u %*u %lu %lu", &utime, &stime) == 2)
      cpu += (double)(utime + stime) / tick;
  }
  return cpu;
}

int main(int argc, char** argv) {
  if (argc < 4) {
    fprintf(stderr, "usage: pipe_ring FRAME_FILE ROUNDS HOPS [-- CMD [ARG...]]\n");
    return 64;
  }
  const long rounds = atol(argv[2]);
  const int hops = atoi(argv[3]);
  char** cmd = (argc > 5 && strcmp(argv[4], "--") == 0) ? argv + 5 : NULL;
  if (rounds <= 0 || hops < 2) {
    fprintf(stderr, "pipe_ring: ROUNDS > 0 and HOPS >= 2\n");
    return 64;
  }
  FILE* f = fopen(argv[1], "rb");
  if (!f) die(argv[1]);
  static char frame[1 << 20], back[1 << 20];
  const size_t size = fread(frame, 1, sizeof frame, f);
  fclose(f);
  if (size == 0) {
    fprintf(stderr, "pipe_ring: empty frame file\n");
    return 64;
  }

  /* pipes[i] carries member i's output to member i + 1; member 0 is this process. */
  int first_write = -1, prev_read = -1;
  pid_t pids[64];
  int relays = 0;
  if (hops > 64) {
    fprintf(stderr, "pipe_ring: HOPS <= 64\n");
    return 64;
  }
  for (int i = 0; i < hops; ++i) {
    int p[2];
    if (pipe(p) != 0) die("pipe");
    if (i == 0) {
      first_write = p[1];
    } else {
      pid_t pid = fork();
      if (pid < 0) die("fork");
      if (pid == 0) {
        dup2(prev_read, 0);
        dup2(p[1], 1);
        for (int fd = 3; fd < 256; ++fd) close(fd);
        if (cmd) {
          execvp(cmd[0], cmd);
          die(cmd[0]);
        }
        for (;;) {
          read_exactly(0, back, size);
          write_all(1, back, size);
        }
      }
      pids[relays++] = pid;
      close(prev_read);
      close(p[1]);
    }
    prev_read = p[0];
  }
  const int from_ring = prev_read, to_ring = first_write;

  struct timespec t0, t1;
  double cpu0 = 0.0;
  for (long k = 0; k < 100 + rounds; ++k) {
    if (k == 100) {
      cpu0 = ring_cpu(pids, relays);
      clock_gettime(CLOCK_MONOTONIC, &t0);
    }
    write_all(to_ring, frame, size);
    read_exactly(from_ring, back, size);
  }
  clock_gettime(CLOCK_MONOTONIC, &t1);
  const double cpu = ring_cpu(pids, relays) - cpu0;
  if (memcmp(frame, back, size) != 0) {
    fprintf(stderr, "pipe_ring: the frame came back changed\n");
    return 1;
  }
  close(to_ring);
  while (wait(NULL) > 0) {
  }
  const double wall = (double)(t1.tv_sec - t0.tv_sec) + 1e-9 * (double)(t1.tv_nsec - t0.tv_nsec);
  printf("hop_us %.3f cpu_us %.3f\n", 1e6 * wall / ((double)rounds * hops),
         1e6 * cpu / ((double)rounds * hops));
  return 0;
}
