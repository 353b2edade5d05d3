# SPDX-License-Identifier: GPL-3.0-or-later
"""Runs the documented pvpython workflows and the ParaView GUI and checks what they write.

usage: python3 TestExamples.py one_mesh PVPYTHON PLUGIN.so MESH WORK_DIR
       python3 TestExamples.py batch    PVPYTHON PLUGIN.so DATA_DIR WORK_DIR
       python3 TestExamples.py gui      PARAVIEW PLUGIN.so MESH WORK_DIR
       python3 TestExamples.py batch_mpi PVBATCH PLUGIN.so DATA_DIR WORK_DIR MPIEXEC
       python3 TestExamples.py batch_mpi_split PVBATCH PLUGIN.so DATA_DIR WORK_DIR MPIEXEC

one_mesh: Documentation/examples/one_mesh.py writes the mapped .vtp and two
  screenshots of the right size that are not blank.
batch: Documentation/examples/batch.py over a folder with the five generated
  meshes writes five _omt.vtp files and a CSV with one row per mesh, status 0,
  and the statistics columns filled (OMTIterations, AreaRatioStd, ...).
batch_mpi: the same batch under `MPIEXEC -n 2 PVBATCH --symmetric`: the same
  files and rows, and the meshes spread over the ranks (mesh k mapped by rank
  k mod 2, as the CSV's rank column says).
batch_mpi_split: the same batch under `MPIEXEC -n 2 PVBATCH` (not symmetric):
  rank 0 runs the script and every mesh goes through the distributed pipeline
  (the reader gives rank 0 the file, rank 1 an empty piece) and the filters'
  gather; the same files and rows (all by rank 0).
gui: the real `paraview` executable, with the plugin found through
  PV_PLUGIN_PATH, runs Filters/Testing/Python/ParaViewGUIScript.py, which
  applies both filters and saves a screenshot; the screenshot is checked.
Rendering runs need a display (the suite runs under xvfb-run); a start that
cannot open it is retried (see RunRendering.py). PYTHONPATH must hold the
build's dist-packages (for omtparam.paraview_helpers).
"""
import csv
import os
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
REPOSITORY = os.path.normpath(os.path.join(HERE, "..", "..", ".."))
EXAMPLES = os.path.join(REPOSITORY, "Documentation", "examples")
BATCH_MESHES = ["annulus", "circle_domain_3holes", "colon_tube", "cylinder", "disk"]
# Columns every mapped multiply connected mesh must fill (the disk has no
# field statistics yet, see the report).
REQUIRED_STATISTICS = ["OMTIterations", "AreaRatioStd", "InvertedFaces", "RicciFlowSeconds",
                       "RicciFlowIterations", "OMTSeconds"]

failures = []


def check(condition, what):
    print(("ok   " if condition else "FAIL ") + what, flush=True)
    if not condition:
        failures.append(what)


def run(command, timeout, environment=None):
    """Runs a rendering command through RunRendering.py (display retries)."""
    full = [sys.executable, os.path.join(HERE, "RunRendering.py"), "--"] + command
    print("running:", " ".join(command), flush=True)
    completed = subprocess.run(full, timeout=timeout, env=environment)
    return completed.returncode


def image_statistics(path):
    """(width, height, fraction of pixels that differ from the corner pixel)."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkIOImage import vtkPNGReader

    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    width, height, _ = image.GetDimensions()
    pixels = vtk_to_numpy(image.GetPointData().GetScalars()).reshape(width * height, -1)[:, :3]
    background = pixels[0]
    different = (abs(pixels.astype(int) - background.astype(int)).sum(axis=1) > 24).mean()
    return width, height, float(different)


def check_image(path, size, minimum_fraction):
    check(os.path.isfile(path), f"{os.path.basename(path)} written")
    if not os.path.isfile(path):
        return
    width, height, fraction = image_statistics(path)
    check((width, height) == tuple(size), f"{os.path.basename(path)} is {width}x{height}, "
          f"expected {size[0]}x{size[1]}")
    check(fraction >= minimum_fraction, f"{os.path.basename(path)}: {fraction:.1%} of the "
          f"pixels are not background (at least {minimum_fraction:.0%})")


def test_one_mesh(pvpython, plugin, mesh, work):
    prefix = os.path.join(work, "one_mesh")
    code = run([pvpython, os.path.join(EXAMPLES, "one_mesh.py"), "--plugin", plugin,
                "--mesh", mesh, "--output", prefix, "--size", "300"], timeout=120)
    check(code == 0, f"one_mesh.py exit code {code}")
    check(os.path.getsize(prefix + "_omt.vtp") > 1000 if os.path.isfile(prefix + "_omt.vtp")
          else False, "one_mesh_omt.vtp written")
    check_image(prefix + "_surface.png", (300, 300), 0.10)
    check_image(prefix + "_disk.png", (300, 300), 0.50)


def test_batch(pvpython, plugin, data_dir, work, mpiexec=None, symmetric=True):
    input_dir = os.path.join(work, "meshes")
    output_dir = os.path.join(work, "mapped")
    shutil.rmtree(output_dir, ignore_errors=True)
    os.makedirs(input_dir, exist_ok=True)
    for name in BATCH_MESHES:
        shutil.copyfile(os.path.join(data_dir, name + ".vtp"), os.path.join(input_dir, name + ".vtp"))
    launcher = [pvpython, "--force-offscreen-rendering"]
    if mpiexec:
        launcher = [mpiexec, "--allow-run-as-root", "--oversubscribe", "-n", "2", pvpython,
                    "--force-offscreen-rendering"] + (["--symmetric"] if symmetric else [])
    completed = subprocess.run(launcher + [os.path.join(EXAMPLES, "batch.py"), "--plugin", plugin,
                                           input_dir, output_dir], timeout=300)
    check(completed.returncode == 0, f"batch.py exit code {completed.returncode}")
    check(not any(name.startswith("statistics.csv.rank") for name in os.listdir(output_dir)),
          "no partial table left")
    table = os.path.join(output_dir, "statistics.csv")
    check(os.path.isfile(table), "statistics.csv written")
    if not os.path.isfile(table):
        return
    with open(table, newline="") as handle:
        reader = csv.DictReader(handle)
        rows = list(reader)
        columns = reader.fieldnames or []
    check([row["mesh"] for row in rows] == [name + ".vtp" for name in BATCH_MESHES],
          f"one CSV row per mesh, in order: {[row['mesh'] for row in rows]}")
    for column in ["mesh", "points", "cells", "status", "message", "seconds"] + REQUIRED_STATISTICS:
        check(column in columns, f"CSV column {column}")
    expected_ranks = [str(k % 2 if mpiexec and symmetric else 0) for k in range(len(BATCH_MESHES))]
    check([row.get("rank") for row in rows] == expected_ranks,
          f"meshes mapped by ranks {[row.get('rank') for row in rows]} (expected {expected_ranks})")
    for row in rows:
        name = row["mesh"][:-4]
        check(row["status"] == "0", f"{name}: status {row['status']} {row['message']}")
        check(int(row["cells"] or 0) > 0, f"{name}: {row['cells']} cells")
        check(os.path.isfile(os.path.join(output_dir, name + "_omt.vtp")), f"{name}_omt.vtp written")
        if name == "disk":
            continue
        for column in REQUIRED_STATISTICS:
            check(row.get(column, "") != "", f"{name}: {column} = {row.get(column)}")
        if row.get("InvertedFaces"):
            check(float(row["InvertedFaces"]) == 0, f"{name}: no inverted face")
        if row.get("AreaRatioStd"):
            check(float(row["AreaRatioStd"]) < 0.1, f"{name}: area ratio std "
                  f"{row['AreaRatioStd']} < 0.1")


def test_gui(paraview, plugin, mesh, work):
    screenshot = os.path.join(work, "gui_screenshot.png")
    if os.path.exists(screenshot):
        os.remove(screenshot)
    environment = dict(os.environ)
    environment["PV_PLUGIN_PATH"] = os.path.dirname(plugin)
    environment["OMTPARAM_GUI_MESH"] = mesh
    environment["OMTPARAM_GUI_SCREENSHOT"] = screenshot
    code = run([paraview, "--disable-registry",
                "--script=" + os.path.join(HERE, "ParaViewGUIScript.py"), "--exit"],
               timeout=240, environment=environment)
    check(code == 0, f"paraview exit code {code}")
    check_image(screenshot, (640, 480), 0.10)


def main():
    mode, program, plugin, data, work = sys.argv[1:6]
    os.makedirs(work, exist_ok=True)
    if mode in ("batch_mpi", "batch_mpi_split"):
        test_batch(program, plugin, data, work, mpiexec=sys.argv[6],
                   symmetric=mode == "batch_mpi")
    else:
        {"one_mesh": test_one_mesh, "batch": test_batch, "gui": test_gui}[mode](
            program, plugin, data, work)
    print(f"{len(failures)} failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
