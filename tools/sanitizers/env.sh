# shellcheck shell=bash
# Sourced before running anything from build-asan/ or build-fuzz/ (tools/setup.sh test,
# tools/fuzz.sh, docs/hardening.md): every sanitizer report is fatal and carries a stack, and
# LeakSanitizer skips only the system libraries named in lsan.supp.
_sanitizers_dir="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1:abort_on_error=0:strict_string_checks=1:check_initialization_order=1:strict_init_order=1:detect_stack_use_after_return=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export LSAN_OPTIONS="suppressions=$_sanitizers_dir/lsan.supp:print_suppressions=0"
unset _sanitizers_dir
export TRACKCOVER_SANITIZED=1  # lighter workloads where a test allows (tests/cli/montecarlo_common.sh)
