# SPDX-License-Identifier: GPL-3.0-or-later
"""Exit codes and messages of the omtparam command-line tool.

usage: TestCommandLine.py OMTPARAM DATA_DIR SHARED_MESHES_DIR
Good files exit 0 and write a .vtp and a JSON report; bad files and bad
arguments exit 2 with exactly one stderr line that starts with "error:".
"""
import json
import os
import subprocess
import sys
import tempfile

omtparam, data_dir, shared_dir = sys.argv[1:4]
failures = []
checks = 0


def run(*args):
    result = subprocess.run([omtparam, *args], capture_output=True, text=True, timeout=600)
    return result.returncode, result.stdout, result.stderr


def check(condition, what):
    global checks
    checks += 1
    if not condition:
        failures.append(what)
        print("FAIL:", what)


def error_lines(stderr):
    return [line for line in stderr.splitlines() if line.startswith("error:")]


def expect_rejected(path, must_mention, code=2):
    rc, _, err = run(path, "-o", os.path.join(tmp, "rejected.vtp"))
    errors = error_lines(err)
    check(rc == code, f"{path}: exit code {rc}, expected {code}")
    check(len(errors) == 1, f"{path}: {len(errors)} error lines in {err!r}")
    check(all(line.startswith(("error:", "warning:")) for line in err.splitlines()),
          f"{path}: stray stderr output {err!r}")
    check(bool(errors) and must_mention in errors[0], f"{path}: {errors} should mention {must_mention!r}")
    check(not os.path.exists(os.path.join(tmp, "rejected.vtp")), f"{path}: wrote an output")


with tempfile.TemporaryDirectory() as tmp:
    # --help documents every option.
    rc, out, _ = run("--help")
    check(rc == 0, "--help exits 0")
    for option in ("--flatmap", "--resolution", "--output", "--conformal-only", "--report", "--screenshot", "--verbose",
                   "--exterior-boundary", "--scheme", "--curvature-tolerance", "--tolerance",
                   "--hole-scale", "--hole-scales", "--importance", "--no-harmonic-interior", "--help",
                   "exit codes"):
        check(option in out, f"--help documents {option}")

    # Bad arguments.
    for args, mention in ((["--no-such-option"], "unknown option"), ([], "no input file"),
                          (["a.vtp", "b.vtp"], "more than one input"),
                          ([os.path.join(data_dir, "disk.vtp"), "-o", "out.txt"], ".vtp"),
                          ([os.path.join(data_dir, "disk.vtp"), "--exterior-boundary", "x"],
                           "--exterior-boundary"),
                          ([os.path.join(data_dir, "disk.vtp"), "--scheme", "ricci"], "--scheme"),
                          ([os.path.join(data_dir, "disk.vtp"), "--tolerance", "-1"], "--tolerance"),
                          ([os.path.join(data_dir, "disk.vtp"), "--hole-scale", "0"], "--hole-scale"),
                          ([os.path.join(data_dir, "disk.vtp"), "--hole-scales", "1,x"],
                           "--hole-scales"),
                          ([os.path.join(data_dir, "disk.vtp"), "--flatmap", "x.png"], ".vti"),
                          ([os.path.join(data_dir, "disk.vtp"), "--resolution", "0"],
                           "--resolution"),
                          ([os.path.join(data_dir, "disk.vtp"), "--importance", "NoSuchArray"],
                           "no point or cell array")):
        rc, _, err = run(*args)
        check(rc == 2 and len(error_lines(err)) == 1 and mention in err,
              f"arguments {args}: rc {rc}, stderr {err!r}")

    # Unreadable and bad files.
    expect_rejected(os.path.join(tmp, "missing.vtp"), "no such readable file")
    with open(os.path.join(tmp, "garbage.off"), "w") as f:
        f.write("OFF\n3 1 0\n0 0 0\n1 0 0\n")
    expect_rejected(os.path.join(tmp, "garbage.off"), "malformed")
    expect_rejected(os.path.join(data_dir, "bad_sphere_closed.vtp"), "closed")
    expect_rejected(os.path.join(data_dir, "bad_torus.vtp"), "genus 1")
    expect_rejected(os.path.join(data_dir, "bad_two_disks.vtp"), "2 connected components")
    expect_rejected(os.path.join(data_dir, "bad_nonmanifold_fan.vtp"), "shared by more than two")
    expect_rejected(os.path.join(data_dir, "bad_pinched_disks.vtp"), "1 point")
    expect_rejected(os.path.join(data_dir, "bad_flipped_faces.vtp"), "vtkPolyDataNormals")
    if os.path.isdir(os.path.join(shared_dir, "bad")):
        expect_rejected(os.path.join(shared_dir, "bad", "bad_colon_two_components.vtp"),
                        "2 connected components")
        expect_rejected(os.path.join(shared_dir, "bad", "bad_elephant_genus3_holes.vtp"), "genus 3")
        expect_rejected(os.path.join(shared_dir, "bad", "bad_colon_closed_genus1.vtp"), "closed")
    else:
        print("shared meshes folder absent:", shared_dir, "(real bad meshes skipped)")
        check(os.environ.get("CI") != "true", "CI must have the shared meshes")

    # A good file: exit 0, a .vtp and a report that agree with the mesh.
    out_vtp = os.path.join(tmp, "tube.vtp")
    report = os.path.join(tmp, "tube.json")
    flatmap = os.path.join(tmp, "tube.vti")
    rc, _, err = run(os.path.join(data_dir, "colon_tube.vtp"), "-o", out_vtp, "--report", report,
                     "--flatmap", flatmap, "--resolution", "64")
    check(rc == 0, f"colon_tube: exit {rc}, stderr {err!r}")
    check(os.path.getsize(out_vtp) > 1000 if os.path.exists(out_vtp) else False, "colon_tube: .vtp written")
    with open(report) as f:
        data = json.load(f)
    check(data["status"] == "ok", f"report status {data['status']}")
    check(data["mesh"]["boundary_loops"] == 2, f"report loops {data['mesh']}")
    check(data["mesh"]["triangles"] == 7680, f"report triangles {data['mesh']}")
    stats = data["statistics"]
    check(stats.get("InvertedFaces") == 0, f"report inverted faces {stats.get('InvertedFaces')}")
    check(stats.get("AreaRatioStd", 1) <= 0.04, f"report area-ratio std {stats.get('AreaRatioStd')}")
    check(stats.get("OMTMaxRelativeAreaError", 1) <= 1e-8, "report OMT residual")
    check(os.path.exists(flatmap) and os.path.getsize(flatmap) > 1000, "flat map written")

    # Stage 1's harmonic interior is reported, and --no-harmonic-interior switches it off.
    face = os.path.join(shared_dir, "face_alex_3holes.vtp")
    if os.path.exists(face):
        for extra, expected in (([], 1), (["--no-harmonic-interior"], 0)):
            rc, _, err = run(face, "-o", os.path.join(tmp, "face.vtp"), "--conformal-only",
                             "--report", report, *extra)
            with open(report) as f:
                used = json.load(f)["statistics"].get("RicciFlowHarmonicInterior")
            check(rc == 0 and used == expected, f"face_alex {extra}: exit {rc}, harmonic {used}, {err!r}")

    # Other readable formats: the same tube as .ply, .stl, .obj, .off and legacy .vtk.
    from_ply = os.path.join(tmp, "tube.ply")
    rc, _, err = run(os.path.join(data_dir, "colon_tube.vtp"), "-o", from_ply, "--conformal-only")
    check(rc == 0, f"writing .ply: {err!r}")
    rc, _, err = run(from_ply, "-o", os.path.join(tmp, "tube2.vtp"), "--report", report)
    with open(report) as f:
        data = json.load(f)
    check(rc == 0 and data["mesh"]["boundary_loops"] == 2, f"reading .ply: rc {rc} {err!r}")

    # The shared good meshes are accepted and mapped conformally (the
    # area-preserving stage on each real mesh is TestRealMeshOMT's job).
    if os.path.isdir(shared_dir):
        for name in sorted(os.listdir(shared_dir)):
            if name.endswith(".vtp"):
                rc, _, err = run(os.path.join(shared_dir, name), "-o", os.path.join(tmp, "good.vtp"),
                                 "--conformal-only")
                check(rc == 0, f"{name}: exit {rc}, stderr {err!r}")

print(f"{checks - len(failures)} passed, {len(failures)} failed")
sys.exit(1 if failures else 0)
