#!/usr/bin/env bash
# Runs the libFuzzer harness for a bounded time and sorts what it found (tests/fuzz/README.md).
#   tests/fuzz/run.sh [SECONDS] [BUILD_DIR] [HARNESS]     defaults: 60, build-fuzz, plugin
# HARNESS: plugin (.osgt/.osgb documents, PluginFuzzer.cpp) or pseudoloader (the pseudo-loaders' option
# strings, PseudoLoaderFuzzer.cpp). Starts from the saved corpus (tests/fuzz/corpus/HARNESS, never
# written to: new inputs go to BUILD_DIR/fuzz-corpus-HARNESS) with the dictionary of our names. A single allocation over 512 MB counts as
# out of memory at once (OSG's reader takes string and array sizes from the file, OSG-4): otherwise such
# an input spends seconds filling gigabytes and the run stalls on it. Crashes, hangs and memory blow-ups are
# kept going past (-fork) and saved under BUILD_DIR/fuzz-artifacts; each is replayed once and sorted
# by its top stack frames: in our code (src/osgShaderFX, src/osgPlugins) the run fails; in OSG's own
# reader it is listed for tests/fuzz/KNOWN_OSG_ISSUES.md and the run passes.
set -uo pipefail
cd "$(dirname "$0")/../.."
seconds=${1:-60}
build=${2:-build-fuzz}
harness=${3:-plugin}
fuzzer="$build/bin/osgshaderfx_fuzz_$harness"
[ -x "$fuzzer" ] || { echo "fuzz: $fuzzer is not built (cmake --preset fuzz && cmake --build --preset fuzz)" >&2; exit 2; }
corpus="$build/fuzz-corpus-$harness"
artifacts="$build/fuzz-artifacts-$harness"
mkdir -p "$corpus" "$artifacts"
export OSG_NOTIFY_LEVEL=FATAL OSG_FILE_PATH=
export ASAN_OPTIONS="detect_leaks=0:allocator_may_return_null=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"

"$fuzzer" -fork=1 -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1 -max_total_time="$seconds" \
    -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=512 -max_len=65536 -print_final_stats=1 \
    -dict=tests/fuzz/osgshaderfx.dict -artifact_prefix="$artifacts/" "$corpus" "tests/fuzz/corpus/$harness" \
    > "$build/fuzz-$harness.log" 2>&1
status=$?
# Fork mode prints "#N: cov: ..." status lines, N the executions so far.
executions=$(grep -aoE '^#[0-9]+: cov' "$build/fuzz-$harness.log" | tail -1 | grep -oE '[0-9]+')
echo "fuzz: $harness, ${seconds} s, ${executions:-?} executions, corpus $(ls "$corpus" | wc -l) inputs, libFuzzer exit $status"

ours=0
for artifact in "$artifacts"/*; do
    [ -e "$artifact" ] || continue
    # The top frames of the fault, past libFuzzer's and the sanitizers' own (a timeout's handler).
    trace=$("$fuzzer" -timeout=10 -rss_limit_mb=2048 "$artifact" 2>&1 | grep -E '^ +#[0-9]+ ' |
        grep -vE 'fuzzer::|__sanitizer|__interceptor|libc\.so|libstdc\+\+|nptl/|raise|abort|asan_|ubsan_' | head -4)
    if echo "$trace" | grep -qE 'src/osgShaderFX/|src/osgPlugins/'; then
        echo "fuzz: OURS $(basename "$artifact")"
        ours=$((ours + 1))
    else
        echo "fuzz: OSG  $(basename "$artifact")"
    fi
    echo "$trace" | sed 's/^/      /'
done
[ "$ours" -eq 0 ] || { echo "fuzz: $ours input(s) crash our code: fix them, then keep each in tests/fuzz/crashes/$harness" >&2; exit 1; }
exit 0
