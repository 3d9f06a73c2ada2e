// AddressSanitizer defaults for every fuzz target (ASAN_OPTIONS still overrides them). ASan's
// defaults fill the first 4 KiB of every allocation and hold 256 MiB of freed memory in
// quarantine; scc allocates many short-lived strings and libxml2 nodes per input, so those two
// alone halve the executions per second (500 -> 1,000 on fuzz_read_validate). A 16 MiB
// quarantine still holds several inputs' worth of freed memory, so a use after free within one
// input is still caught.
extern "C" const char* __asan_default_options() {  // NOLINT(bugprone-reserved-identifier)
  return "max_malloc_fill_size=0:quarantine_size_mb=16";
}
