// What every peer program shares: the command line (MODE N), the clock, and the result line that
// bench/peers/run.sh reads. A program whose chart did not count to N fails instead of printing a
// time, so that a loop the compiler optimised away (or an event a state dropped) cannot pass as
// fast.
#pragma once

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <initializer_list>

namespace peers {

using Clock = std::chrono::steady_clock;

struct Args {
  int mode = 0;  // index of MODE in the list the program offers
  int n = 0;     // loops (chart 1 and 3) or events (chart 2)
};

inline Args parseArgs(int argc, char** argv, std::initializer_list<const char*> modes) {
  Args a;
  a.mode = -1;
  if (argc == 3) {
    int i = 0;
    for (const char* m : modes) {
      if (std::strcmp(argv[1], m) == 0) a.mode = i;
      ++i;
    }
    char* end = nullptr;
    long n = std::strtol(argv[2], &end, 10);
    // The charts count in int, as scc's Counter does.
    if (*end == '\0' && n > 0 && n <= 2000000000L) a.n = static_cast<int>(n);
  }
  if (a.mode < 0 || a.n == 0) {
    std::fprintf(stderr, "usage: %s MODE N   (MODE:", argv[0]);
    for (const char* m : modes)
      std::fprintf(stderr, " %s", m);
    std::fprintf(stderr, "; N > 0)\n");
    std::exit(2);
  }
  return a;
}

// Prints ns_per_loop=<x>, or an error when the chart's counter did not end at n.
inline int report(int n, long long counted, Clock::duration elapsed) {
  if (counted != n) {
    std::fprintf(stderr, "error: the chart counted %lld, expected %d\n", counted, n);
    return 1;
  }
  double ns = std::chrono::duration<double, std::nano>(elapsed).count() / n;
  std::printf("ns_per_loop=%.3f\n", ns);
  return 0;
}

}  // namespace peers
