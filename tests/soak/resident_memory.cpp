#include "resident_memory.hpp"

#include <malloc.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "tp/diagnostics.hpp"

#if defined(__SANITIZE_ADDRESS__)
#define TP_SOAK_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define TP_SOAK_ASAN 1
#endif
#endif

#ifdef TP_SOAK_ASAN
// From sanitizer/allocator_interface.h, which GCC 12 does not install; libasan exports it.
extern "C" std::size_t __sanitizer_get_current_allocated_bytes();
#endif

namespace tp::soak {

bool underAddressSanitizer() {
#ifdef TP_SOAK_ASAN
  return true;
#else
  return false;
#endif
}

long quarantineKib() {
  if (!underAddressSanitizer()) return 0;
  long mb = 256;  // ASan's default on 64-bit Linux
  if (const char* options = std::getenv("ASAN_OPTIONS"))
    if (const char* q = std::strstr(options, "quarantine_size_mb="))
      if (const long n = std::strtol(q + std::strlen("quarantine_size_mb="), nullptr, 10); n >= 0)
        mb = n;
  return mb * 1024;
}

long residentKib() {
  // statm: size resident shared text lib data dt, in pages.
  std::FILE* f = std::fopen("/proc/self/statm", "r");
  if (!f) return -1;
  long size = 0, resident = -1;
  if (std::fscanf(f, "%ld %ld", &size, &resident) != 2) resident = -1;
  std::fclose(f);
  return resident < 0 ? -1 : resident * (::sysconf(_SC_PAGESIZE) / 1024);
}

long peakResidentKib() {
  rusage u{};
  ::getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss;  // KiB on Linux
}

long heapInUseKib() {
#ifdef TP_SOAK_ASAN
  return long(__sanitizer_get_current_allocated_bytes() / 1024);
#else
  const struct mallinfo2 m = ::mallinfo2();
  return long((m.uordblks + m.hblkhd) / 1024);  // arena chunks in use + mmapped chunks
#endif
}

void ResidentMemoryLog::sample(long tick) {
  if (samples_.size() < samples_.capacity())
    samples_.push_back({tick, residentKib(), heapInUseKib()});
}

ResidentMemoryLog::Figures ResidentMemoryLog::figures(long warmup_tick, long Sample::*kib) const {
  Figures f;
  if (samples_.empty()) return f;
  f.start_kib = samples_.front().*kib;
  f.end_kib = samples_.back().*kib;
  const auto first = std::find_if(samples_.begin(), samples_.end(),
                                  [&](const Sample& s) { return s.tick >= warmup_tick; });
  if (first == samples_.end()) {
    f.after_warmup_kib = f.max_kib = f.end_kib;
    return f;
  }
  f.after_warmup_kib = (*first).*kib;
  double n = 0, mean_t = 0, mean_k = 0;
  for (auto s = first; s != samples_.end(); ++s) {
    f.max_kib = std::max(f.max_kib, (*s).*kib);
    n += 1, mean_t += double(s->tick), mean_k += double((*s).*kib);
  }
  mean_t /= n, mean_k /= n;
  double stt = 0, stk = 0;  // centred, so that 1e6 ticks squared lose nothing
  for (auto s = first; s != samples_.end(); ++s) {
    const double t = double(s->tick) - mean_t;
    stt += t * t, stk += t * (double((*s).*kib) - mean_k);
  }
  if (stt > 0) f.slope_kib_per_1e5 = 1e5 * stk / stt;
  return f;
}

void ResidentMemoryLog::writeCsv(const std::string& path) const {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw InputError("cannot write the memory samples to " + path);
  std::fprintf(f, "tick,rss_kib,heap_kib\n");
  for (const Sample& s : samples_) std::fprintf(f, "%ld,%ld,%ld\n", s.tick, s.rss_kib, s.heap_kib);
  if (std::fclose(f) != 0) throw InputError("cannot write the memory samples to " + path);
}

}  // namespace tp::soak
