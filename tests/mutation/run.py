#!/usr/bin/env python3
# osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
"""Mutation runner: proves the test suite by planting plausible bugs one at a time.

For each mutant in tests/mutation/mutants.txt (an exact text replacement in one file) it applies the
change in a scratch copy of the source tree, rebuilds incrementally, runs the suite without the golden
image comparisons (unit, then render; the package test and the check of this list are left out), and,
only when those all pass, the golden comparisons. It prints one row per mutant:

    killed          a test that is not a golden comparison failed (or the mutant crashed or hung a test)
    golden only     only a golden image comparison noticed
    survived        nothing noticed
    not built       the mutant does not compile (a mistake in the list, not a result)

    tests/mutation/run.py [--scratch DIR] [--only ID[,ID...]] [--revision COMMIT] [--timeout S] [--list]

The scratch copy (default build-mutation/ in the repository, ignored by git) is kept between runs, so
a second run rebuilds only what the mutants touch. Needs python3, cmake, ninja and what the project
itself needs; tens of minutes for the whole list on two cores.
"""

import argparse
import os
import resource
import shutil
import subprocess
import sys
import time
import xml.etree.ElementTree as ElementTree

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
MUTANTS = os.path.join(ROOT, "tests", "mutation", "mutants.txt")
TARGETS = ["osgShaderFXUnitTests", "osgShaderFXRenderTests", "osgdb_serializers_osgshaderfx", "osgshaderfx_render"]
KEYS = ("id", "file", "find", "replace", "why")


class Mutant:
    def __init__(self, fields, line):
        self.id = fields["id"]
        self.file = fields["file"]
        self.find = fields["find"]
        self.replace = fields["replace"]
        self.why = fields.get("why", "")
        self.line = line


def parse_mutants(path):
    """Blocks of `key: value` lines, each opened by `id:`; `#` lines and blank lines separate them."""
    mutants, fields, start, errors = [], None, 0, []

    def close():
        if fields is None:
            return
        missing = [k for k in ("id", "file", "find", "replace") if k not in fields]
        if missing:
            errors.append("%s:%d: mutant lacks %s" % (path, start, ", ".join(missing)))
        else:
            mutants.append(Mutant(fields, start))

    with open(path, encoding="utf-8") as f:
        for number, raw in enumerate(f, 1):
            line = raw.rstrip("\n")
            if not line.strip() or line.lstrip().startswith("#"):
                continue
            key, colon, value = line.partition(":")
            key = key.strip()
            if not colon or key not in KEYS:
                errors.append("%s:%d: expected one of %s, got %r" % (path, number, ", ".join(KEYS), line))
                continue
            if key == "id":
                close()
                fields, start = {}, number
            elif fields is None:
                errors.append("%s:%d: %s before the first id" % (path, number, key))
                continue
            fields[key] = value.strip()
    close()
    return mutants, errors


def validate(mutants, root):
    """The same rules as tests/unit/MutantListTest.cpp: unique ids, each find exactly once, a real change."""
    errors, seen = [], set()
    for m in mutants:
        if m.id in seen:
            errors.append("%s: id used twice" % m.id)
        seen.add(m.id)
        path = os.path.join(root, m.file)
        if not os.path.isfile(path):
            errors.append("%s: no file %s" % (m.id, m.file))
            continue
        with open(path, encoding="utf-8") as f:
            count = f.read().count(m.find)
        if count != 1:
            errors.append("%s: the find text occurs %d times in %s (must be once)" % (m.id, count, m.file))
        if m.find == m.replace:
            errors.append("%s: replace equals find" % m.id)
    return errors


def git(*arguments):
    return subprocess.run(["git"] + list(arguments), cwd=ROOT, check=True, stdout=subprocess.PIPE).stdout


def source_files(revision):
    """The files of the working tree (tracked and untracked, not ignored), or of a commit."""
    if revision:
        listed = git("ls-tree", "-r", "-z", "--name-only", revision).decode().split("\0")
        return {p: None for p in listed if p}
    listed = git("ls-files", "--cached", "--others", "--exclude-standard", "-z").decode().split("\0")
    return {p: os.path.join(ROOT, p) for p in listed if p and os.path.isfile(os.path.join(ROOT, p))}


def sync_tree(destination, revision):
    """Copies the working tree, or the tree of `revision`, to `destination`, touching only files whose
    content changed, so that the scratch build stays incremental between runs."""
    wanted = source_files(revision)
    for relative, source in wanted.items():
        target = os.path.join(destination, relative)
        if source:
            with open(source, "rb") as f:
                data = f.read()
        else:
            data = git("show", "%s:%s" % (revision, relative))
        if os.path.isfile(target):
            with open(target, "rb") as f:
                if f.read() == data:
                    continue
        os.makedirs(os.path.dirname(target), exist_ok=True)
        with open(target, "wb") as f:
            f.write(data)
        if source:
            shutil.copymode(source, target)
    for folder, _, files in os.walk(destination):
        for name in files:
            relative = os.path.relpath(os.path.join(folder, name), destination)
            if relative not in wanted:
                os.remove(os.path.join(folder, name))


# A test run's address space: a mutant that allocates without end (an unchecked count, a string read past
# the end of its input) meets bad_alloc here instead of the machine's memory.
TEST_ADDRESS_SPACE = 8 << 30


def cap_memory():
    resource.setrlimit(resource.RLIMIT_AS, (TEST_ADDRESS_SPACE, TEST_ADDRESS_SPACE))


def run(command, cwd, timeout, env=None, capped=False):
    try:
        done = subprocess.run(command, cwd=cwd, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                              timeout=timeout, preexec_fn=cap_memory if capped else None)
        return done.returncode, done.stdout.decode(errors="replace")
    except subprocess.TimeoutExpired as e:
        return None, (e.stdout or b"").decode(errors="replace")


def build(build_dir, timeout):
    return run(["cmake", "--build", build_dir, "--target"] + TARGETS, ROOT, timeout)


def failed_cases(report):
    """Names of the failed test cases in a Catch XML report (empty when unreadable)."""
    try:
        tree = ElementTree.parse(report)
    except (ElementTree.ParseError, OSError):
        return []
    return [case.get("name") for case in tree.iter("TestCase")
            if case.find("OverallResult") is not None and case.find("OverallResult").get("success") == "false"]


def run_suite(build_dir, spec, timeout, golden):
    """Runs both test executables with the Catch test spec; returns None when all pass, else what failed.
    The golden comparisons are render tests only: a spec that selects none of an executable's tests
    passes there, while the rest of the suite must select some."""
    env = dict(os.environ, OSG_LIBRARY_PATH=os.path.join(build_dir, "lib"), OSG_FILE_PATH="",
               OSG_NOTIFY_LEVEL="WARN")
    env.pop("OSGSHADERFX_UPDATE_GOLDEN", None)
    for executable in ("osgShaderFXUnitTests", "osgShaderFXRenderTests"):
        report = os.path.join(build_dir, "mutation-report.xml")
        if os.path.exists(report):
            os.remove(report)
        command = [os.path.join(build_dir, "bin", executable), spec, "--abort", "-r", "xml", "-o", report]
        if not golden:
            command += ["-w", "NoTests"]
        code, output = run(command, build_dir, timeout, env, capped=True)
        if code is None:
            return "%s hung (over %d s)" % (executable, timeout)
        if code != 0:
            names = failed_cases(report)
            if names:
                return "%s: %s" % (executable.replace("osgShaderFX", "").replace("Tests", ""), names[0])
            return "%s exited %d (crash?)" % (executable, code)
    return None


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--scratch", default=os.path.join(ROOT, "build-mutation"),
                        help="folder for the scratch source copy and its build (default: build-mutation/)")
    parser.add_argument("--only", help="comma-separated mutant ids to run")
    parser.add_argument("--timeout", type=int, default=600, help="seconds a build or a test run may take")
    parser.add_argument("--revision", help="test the tree of this commit instead of the working tree")
    parser.add_argument("--list", action="store_true", help="validate and list the mutants, run nothing")
    args = parser.parse_args()

    mutants, errors = parse_mutants(MUTANTS)
    if not args.revision:
        errors += validate(mutants, ROOT)
    if errors:
        print("\n".join(errors), file=sys.stderr)
        return 2
    if args.only:
        wanted = set(args.only.split(","))
        unknown = wanted - {m.id for m in mutants}
        if unknown:
            print("unknown mutant ids: " + ", ".join(sorted(unknown)), file=sys.stderr)
            return 2
        mutants = [m for m in mutants if m.id in wanted]
    if args.list:
        for m in mutants:
            print("%-40s %s" % (m.id, m.file))
        print("%d mutants" % len(mutants))
        return 0

    started = time.time()
    source, build_dir = os.path.join(args.scratch, "src"), os.path.join(args.scratch, "build")
    os.makedirs(source, exist_ok=True)
    sync_tree(source, args.revision)
    if args.revision:
        errors = validate(mutants, source)
        if errors:
            print("\n".join(errors), file=sys.stderr)
            return 2
    code, output = run(["cmake", "-S", source, "-B", build_dir, "-G", "Ninja", "-DCMAKE_BUILD_TYPE=RelWithDebInfo"],
                       ROOT, args.timeout)
    if code != 0:
        print(output, file=sys.stderr)
        print("mutation: configuring the scratch copy failed", file=sys.stderr)
        return 2
    code, output = build(build_dir, args.timeout)
    if code != 0:
        print(output, file=sys.stderr)
        print("mutation: the unmutated tree does not build", file=sys.stderr)
        return 2
    # Not "*": it selects the hidden cases ([.name]) too, tools that other cases run with their environment.
    baseline = run_suite(build_dir, "~[.]", args.timeout, False)
    if baseline:
        print("mutation: the unmutated suite fails (%s); fix that first" % baseline, file=sys.stderr)
        return 2
    print("baseline: builds and passes (%.0f s)" % (time.time() - started), flush=True)

    rows, counts = [], {}
    width = max(len(m.id) for m in mutants)
    print("%-*s  %-42s  %-11s  %5s  %s" % (width, "mutant", "file", "result", "s", "by"), flush=True)
    for m in mutants:
        t0 = time.time()
        path = os.path.join(source, m.file)
        with open(path, encoding="utf-8") as f:
            original = f.read()
        try:
            with open(path, "w", encoding="utf-8") as f:
                f.write(original.replace(m.find, m.replace, 1))
            code, output = build(build_dir, args.timeout)
            if code != 0:
                result, by = "not built", (output.strip().splitlines() or ["?"])[-1][:80]
            else:
                # Without the goldens, and without the check of this list itself (which fails on any
                # applied mutant, since the mutated file no longer holds the mutant's text).
                by = run_suite(build_dir, "~[golden]~[mutation]~[.]", args.timeout, False)
                if by:
                    result = "killed"
                else:
                    by = run_suite(build_dir, "[golden]", args.timeout, True)
                    result = "golden only" if by else "survived"
        finally:
            with open(path, "w", encoding="utf-8") as f:
                f.write(original)
        counts[result] = counts.get(result, 0) + 1
        rows.append((m, result, by))
        print("%-*s  %-42s  %-11s  %5.0f  %s" % (width, m.id, m.file, result, time.time() - t0, by or ""),
              flush=True)
    # Leave the scratch build matching the source again.
    build(build_dir, args.timeout)

    total = len(rows)
    killed = counts.get("killed", 0)
    print()
    print("%d mutants: %d killed by non-golden tests, %d killed only by a golden, %d survived, %d not built"
          % (total, killed, counts.get("golden only", 0), counts.get("survived", 0), counts.get("not built", 0)))
    print("wall time %.1f min" % ((time.time() - started) / 60.0))
    return 0 if killed == total else 1


if __name__ == "__main__":
    sys.exit(main())
