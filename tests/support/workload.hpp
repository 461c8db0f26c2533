#pragma once
// How much of a statistical test's breadth to run. The sanitized build (TRACKCOVER_SANITIZE,
// docs/hardening.md) runs the same code paths at 10-30x the cost: there, a test that repeats one
// property over many seeds, scenarios or samples takes a representative slice (every code path
// still runs under the sanitizers), and the Release run asserts the whole property.
namespace trackcover::testing {

#ifdef TRACKCOVER_SANITIZED_BUILD
inline constexpr bool kSanitizedBuild = true;
#else
inline constexpr bool kSanitizedBuild = false;
#endif

// `full` in the Release run, `slice` under the sanitizers.
template <typename T>
T FullOrSlice(T full, T slice) {
  return kSanitizedBuild ? slice : full;
}

}  // namespace trackcover::testing
