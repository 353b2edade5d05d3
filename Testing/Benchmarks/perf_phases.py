# SPDX-License-Identifier: GPL-3.0-or-later
"""Per-phase share of the CPU samples of one pipeline run (Documentation/benchmarks/scaling.md).

Record the run with call graphs (the build needs frame pointers:
-DCMAKE_CXX_FLAGS=-fno-omit-frame-pointer), then read the samples:

    perf record -F 250 -g -o run.data \\
        build-bench/bin/BenchmarkParameterization --scaling-run MESH.vtp
    perf script -i run.data | python3 Testing/Benchmarks/perf_phases.py

Each sample goes to the innermost phase on its stack (the phases below) and,
inside it, to the innermost kernel it is in (sparse factorization, power
diagram, ...). Samples of the power diagram's worker threads have no phase on
their stack and are counted apart. Prints a Markdown table of the shares of
all samples (inclusive CPU time, both threads).
"""

import collections
import sys

# (label, substring of the symbol); the first match from the leaf of the stack wins,
# so the generic ComputeAreaPreservingMap only takes what its parts do not.
PHASES = [
    ("read", "ReadSurface"),
    ("validation", "PrepareParameterizationInput"),
    ("stage 1: Ricci flow", "ComputeCircleDomainMap"),
    ("bijective start", "ComputeBijectiveDiskMap"),
    ("stage 2: OMT solves", "SolveSemiDiscreteOMTOnDisk"),
    ("stage 2: face-area refinement", "RefineFaceAreas"),
    ("stage 2: untangling", "UntangleInvertedFaces"),
    ("stage 2: placement and statistics", "ComputeAreaPreservingMap"),
    ("output", "AttachParameterization"),
    ("output", "WriteSurface"),
    ("distortion statistics", "ComputeDistortion"),
]
# Kernels inside a phase; the first match from the leaf of the stack wins.
KERNELS = [
    ("sparse LDL^T: symbolic analysis (ordering)", "::ordering"),
    ("sparse LDL^T: symbolic analysis (ordering)", "analyzePattern"),
    ("sparse LDL^T: numeric factorization", "factorize_preordered"),
    ("sparse LDL^T: numeric factorization", "SparseCholeskySolver::Factorize"),
    ("sparse LDL^T: solves", "SparseCholeskySolver::Solve"),
    ("power diagram: CGAL regular triangulation", "Regular_triangulation_2"),
    ("power diagram: CGAL regular triangulation", "Hilbert_sort"),
    ("power diagram: cells clipped by the disk", "ComputeDiskPowerDiagram"),
    ("Hessian / system assembly", "AssembleHessian"),
    ("Hessian / system assembly", "setFromTriplets"),
    ("Hessian / system assembly", "set_from_triplets"),
    ("Ricci flow: edge flips", "FlipToDelaunay"),
    ("Ricci flow: layout", "Layout"),
]


def classify(frames):
    """frames: symbols from leaf to root."""
    phase = "other (start-up, libraries)"
    if any("ComputeDiskPowerDiagram" in frame for frame in frames) and not any(
        "RunPipeline" in frame or "main" == frame.split("(")[0].strip() for frame in frames
    ):
        phase = "power-diagram worker threads (OMT solves, placement)"
    for frame in frames:
        match = next((label for label, key in PHASES if key in frame), None)
        if match:
            phase = match
            break
    kernel = "rest of the phase"
    for frame in frames:
        match = next((label for label, key in KERNELS if key in frame), None)
        if match:
            kernel = match
            break
    return phase, kernel


def main():
    totals = collections.Counter()
    kernels = collections.Counter()
    frames = []
    samples = 0

    def flush():
        nonlocal samples
        if frames:
            phase, kernel = classify(frames)
            totals[phase] += 1
            kernels[(phase, kernel)] += 1
            samples += 1

    for line in sys.stdin:
        if not line.strip():
            flush()
            frames = []
        elif line.startswith(("\t", " ")):
            parts = line.strip().split(" ", 1)
            if len(parts) == 2:
                frames.append(parts[1])
        else:
            flush()
            frames = []
    flush()
    if not samples:
        sys.exit("no samples on stdin (pipe `perf script` output in)")
    print(f"{samples} samples\n")
    print("| phase | share of CPU samples | kernel inside the phase | share |")
    print("|---|---:|---|---:|")
    for phase, count in totals.most_common():
        first = True
        for (p, kernel), k in sorted(kernels.items(), key=lambda item: -item[1]):
            if p != phase or 100.0 * k / samples < 0.5:
                continue
            label = f"{phase} | {100.0 * count / samples:.1f} %" if first else " | "
            print(f"| {label} | {kernel} | {100.0 * k / samples:.1f} % |")
            first = False
        if first:
            print(f"| {phase} | {100.0 * count / samples:.1f} % | | |")


if __name__ == "__main__":
    main()
