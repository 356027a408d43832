#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace tp::soak {

// Whether this build runs under AddressSanitizer (TP_SANITIZE=ON).
bool underAddressSanitizer();
// The freed memory ASan holds back before reusing it (quarantine_size_mb, 256 MiB unless
// ASAN_OPTIONS says otherwise), in KiB; 0 without ASan. It becomes resident as it fills, so
// resident memory under ASan grows by up to this much with no leak at all.
long quarantineKib();

// Resident set size of this process now (/proc/self/statm, pages in RAM), in KiB.
long residentKib();
// The largest resident set size this process has had (getrusage ru_maxrss), in KiB.
long peakResidentKib();
// Heap the program holds (allocated, not yet freed), in KiB: glibc's mallinfo2, or ASan's
// allocator statistics under ASan (which leave its quarantine out).
long heapInUseKib();

// Resident memory and heap in use sampled every few ticks into storage reserved up front, so
// that the sampling itself does not grow the heap it measures.
class ResidentMemoryLog {
 public:
  explicit ResidentMemoryLog(std::size_t capacity) { samples_.reserve(capacity); }

  void sample(long tick);

  // One measure's figures, from the first sample at or after the warm-up on.
  struct Figures {
    long start_kib = 0;            // first sample
    long after_warmup_kib = 0;     // first sample at or after the warm-up
    long max_kib = 0;              // largest sample at or after the warm-up
    long end_kib = 0;              // last sample
    double slope_kib_per_1e5 = 0;  // least-squares trend after the warm-up, KiB per 1e5 ticks
    long growth() const { return max_kib - after_warmup_kib; }
  };
  Figures resident(long warmup_tick) const { return figures(warmup_tick, &Sample::rss_kib); }
  Figures heap(long warmup_tick) const { return figures(warmup_tick, &Sample::heap_kib); }
  std::size_t size() const { return samples_.size(); }
  // The samples as CSV: tick, rss_kib, heap_kib. Throws InputError when it cannot be written.
  void writeCsv(const std::string& path) const;

 private:
  struct Sample {
    long tick;
    long rss_kib;
    long heap_kib;
  };
  Figures figures(long warmup_tick, long Sample::*kib) const;
  std::vector<Sample> samples_;
};

}  // namespace tp::soak
