# SPDX-License-Identifier: GPL-3.0-or-later
"""Batch parameterization of a folder of meshes in pvpython, with a CSV of the statistics.

For every mesh in INPUT_DIR (by default *.vtp; see --pattern) the pipeline

    reader -> Ricci Flow Circle Domain -> OMT Area Preserving

runs, the result (3-D surface with TCoords, ConformalTCoords, AreaDistortion, ...
and the field statistics) is written as OUTPUT_DIR/NAME_omt.vtp, and one CSV row
per mesh goes to OUTPUT_DIR/statistics.csv: mesh, points, cells, status, message,
seconds and the field arrays of both stages (OMTIterations, AreaRatioStd,
InvertedFaces, RicciFlowSeconds, ...; empty when a mesh does not have one). A mesh
that fails is recorded with its status and one-line message and the batch goes
on. No rendering: this runs headless.

usage: pvpython batch.py --plugin BUILD/lib/paraview-plugins/OMTParam/OMTParam.so
           INPUT_DIR OUTPUT_DIR [--pattern '*.vtp'] [--csv statistics.csv]
The plugin path can also come from the OMTPARAM_PLUGIN environment variable.
Exit code 0 when every mesh was mapped, 1 when at least one failed.
"""
import argparse
import csv
import glob
import os
import sys
import time

from paraview.simple import Delete, LoadPlugin, OpenDataFile, SaveData

# Scalar field arrays written by the two filters, in CSV column order.
STATISTICS = [
    "RicciFlowScheme", "RicciFlowIterations", "RicciFlowOuterIterations", "RicciFlowEdgeFlips",
    "RicciFlowCurvatureError", "RicciFlowRoundness", "RicciFlowInvertedFaces",
    "RicciFlowCollapsedFaces", "RicciFlowSeconds",
    "OMTIterations", "OMTReferenceIterations", "OMTRefinementSteps", "OMTMaxRelativeAreaError",
    "OMTStartCollapsedFaces", "OMTBiasCorrectionSkipped", "OMTSeconds",
    "AreaRatioMean", "AreaRatioStd", "AreaRatioMax", "AreaRatioWithin10Percent",
    "InvertedFaces",
]
COLUMNS = ["mesh", "points", "cells", "status", "message", "seconds"] + STATISTICS


def status_of(proxy):
    proxy.UpdatePropertyInformation()
    return (proxy.GetProperty("StatusInfo").GetData(),
            proxy.GetProperty("StatusMessageInfo").GetData())


def parameterize(path, output_dir):
    """Maps one mesh; returns its CSV row."""
    name = os.path.splitext(os.path.basename(path))[0]
    row = {"mesh": os.path.basename(path)}
    start = time.time()
    reader = OpenDataFile(path)
    if reader is None:
        row.update(status=-1, message="no ParaView reader for this file")
        return row
    conformal = RicciFlowCircleDomain(Input=reader)  # noqa: F821 (made by LoadPlugin)
    area = OMTAreaPreserving(Input=conformal)  # noqa: F821
    try:
        area.UpdatePipeline()
        status, message = status_of(area)
        row.update(status=status, message=message, seconds=f"{time.time() - start:.3f}")
        information = area.GetDataInformation()
        row.update(points=information.GetNumberOfPoints(), cells=information.GetNumberOfCells())
        field = area.FieldData
        for statistic in STATISTICS:
            array = field[statistic]
            if array is None or array.GetNumberOfTuples() < 1:
                continue
            if array.GetNumberOfStringValues() > 0:  # a string array (RicciFlowScheme)
                row[statistic] = array.GetStringValue(0)
            else:
                row[statistic] = f"{array.GetRange(0)[0]:.10g}"
        if status == 0:
            SaveData(os.path.join(output_dir, name + "_omt.vtp"), proxy=area)
    finally:
        for proxy in (area, conformal, reader):
            Delete(proxy)
    return row


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("input_dir")
    parser.add_argument("output_dir")
    parser.add_argument("--plugin", default=os.environ.get("OMTPARAM_PLUGIN"),
                        help="path of OMTParam.so (default: $OMTPARAM_PLUGIN)")
    parser.add_argument("--pattern", default="*.vtp", help="file pattern (default *.vtp)")
    parser.add_argument("--csv", default="statistics.csv", help="CSV name in OUTPUT_DIR")
    arguments = parser.parse_args()
    if not arguments.plugin:
        parser.error("give --plugin PATH/OMTParam.so or set OMTPARAM_PLUGIN")
    LoadPlugin(arguments.plugin, remote=False, ns=globals())
    meshes = sorted(glob.glob(os.path.join(arguments.input_dir, arguments.pattern)))
    if not meshes:
        sys.exit(f"no {arguments.pattern} in {arguments.input_dir}")
    os.makedirs(arguments.output_dir, exist_ok=True)
    csv_path = os.path.join(arguments.output_dir, arguments.csv)
    failed = 0
    with open(csv_path, "w", newline="") as table:
        writer = csv.DictWriter(table, fieldnames=COLUMNS)
        writer.writeheader()
        for path in meshes:
            row = parameterize(path, arguments.output_dir)
            writer.writerow(row)
            table.flush()
            failed += row.get("status") != 0
            print(f"{row['mesh']}: status {row.get('status')} {row.get('message', '')} "
                  f"({row.get('seconds', '?')} s, area ratio std {row.get('AreaRatioStd', '-')})",
                  flush=True)
    print(f"{len(meshes) - failed} of {len(meshes)} meshes mapped; wrote {csv_path}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
