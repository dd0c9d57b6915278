/**
 * @file   SDFBenchmarkClock.h
 * @brief  The benchmarks' clocks, in ms: wall (steady), CPU of the whole process (every
 *         thread, llvmpipe's rasterizer threads included) and CPU of the calling thread.
 */
#ifndef SDFBenchmarkClock_h
#define SDFBenchmarkClock_h

#include <chrono>

#include <sys/resource.h>
#include <time.h>

namespace sdfbench
{
inline double Now()
{
  return std::chrono::duration<double, std::milli>(
    std::chrono::steady_clock::now().time_since_epoch())
    .count();
}

inline double CpuNow()
{
  rusage u;
  getrusage(RUSAGE_SELF, &u);
  auto ms = [](const timeval& t) { return t.tv_sec * 1e3 + t.tv_usec * 1e-3; };
  return ms(u.ru_utime) + ms(u.ru_stime);
}

inline double ThreadCpuNow()
{
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}
}

#endif
