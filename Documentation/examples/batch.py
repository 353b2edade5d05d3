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

Under MPI the meshes are spread over the ranks:

    mpiexec -n 4 pvbatch --symmetric batch.py --plugin .../OMTParam.so IN OUT

Rank r maps meshes r, r + n, r + 2n, ... (in name order) on its own, each
mesh whole on one rank; every rank writes its rows to a partial CSV in
OUTPUT_DIR (which must be shared by the ranks) and rank 0 merges them, in
name order, into the CSV. The "rank" column says which rank mapped a mesh.
(Without --symmetric only rank 0 runs this script; every mesh then goes through
the distributed pipeline and the filters' gather, and rank 0 writes it.)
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
    "RicciFlowCurvatureError", "RicciFlowRoundness", "RicciFlowHarmonicInterior", "RicciFlowInvertedFaces",
    "RicciFlowCollapsedFaces", "RicciFlowSeconds",
    "OMTIterations", "OMTReferenceIterations", "OMTRefinementSteps", "OMTMaxRelativeAreaError",
    "OMTStartCollapsedFaces", "OMTBiasCorrectionSkipped", "OMTSeconds",
    "AreaRatioMean", "AreaRatioStd", "AreaRatioMax", "AreaRatioWithin10Percent",
    "InvertedFaces", "InvertedHoles", "HoleOutlineLargestTurn", "HoleOutlineSharpTurnFraction",
]
COLUMNS = ["mesh", "rank", "points", "cells", "status", "message", "seconds"] + STATISTICS


def mpi_layout():
    """(rank, number of ranks) of a symmetric pvbatch run under mpiexec, else (0, 1)."""
    from paraview import servermanager

    process_module = servermanager.vtkProcessModule.GetProcessModule()
    if process_module.GetSymmetricMPIMode() and process_module.GetNumberOfLocalPartitions() > 1:
        return process_module.GetPartitionId(), process_module.GetNumberOfLocalPartitions()
    return 0, 1


def field_value(array):
    """The first value of a VTK field array as a CSV cell ('' when there is none)."""
    if array is None or array.GetNumberOfTuples() < 1:
        return ""
    if array.IsA("vtkStringArray"):
        return array.GetValue(0)
    return f"{array.GetTuple1(0):.10g}"


def status_of(proxy):
    proxy.UpdatePropertyInformation()
    return (proxy.GetProperty("StatusInfo").GetData(),
            proxy.GetProperty("StatusMessageInfo").GetData())


def save(proxy, path):
    """Writes the output of `proxy` as one .vtp file.

    On a distributed pipeline (pvbatch under mpiexec without --symmetric)
    ParaView has no single-file .vtp writer: the pieces are fetched to this
    process and written here.
    """
    from paraview import servermanager

    if servermanager.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions() == 1:
        SaveData(path, proxy=proxy)
        return
    from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter

    writer = vtkXMLPolyDataWriter()
    writer.SetInputData(servermanager.Fetch(proxy))
    writer.SetFileName(path)
    writer.Write()


def parameterize_alone(area):
    """Runs the pipeline of `area` in this process only, on the whole mesh.

    Under symmetric MPI every proxy update is collective (each rank gets one
    piece); a rank mapping its own meshes updates the VTK objects itself, for
    piece 0 of 1, and writes the result with a plain VTK writer.
    """
    from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter

    algorithm = area.GetClientSideObject()
    algorithm.UpdatePiece(0, 1, 0)
    area.UpdatePropertyInformation()
    output = algorithm.GetOutputDataObject(0)
    row = {"points": output.GetNumberOfPoints(), "cells": output.GetNumberOfCells()}
    for statistic in STATISTICS:
        value = field_value(output.GetFieldData().GetAbstractArray(statistic))
        if value != "":
            row[statistic] = value
    writer = vtkXMLPolyDataWriter()
    writer.SetInputData(output)
    return row, writer


def parameterize(path, output_dir, alone=False):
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
        if alone:
            values, writer = parameterize_alone(area)
            status, message = status_of(area)
            row.update(values, status=status, message=message,
                       seconds=f"{time.time() - start:.3f}")
            if status == 0:
                writer.SetFileName(os.path.join(output_dir, name + "_omt.vtp"))
                writer.Write()
            return row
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
            save(area, os.path.join(output_dir, name + "_omt.vtp"))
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
    rank, ranks = mpi_layout()
    os.makedirs(arguments.output_dir, exist_ok=True)
    csv_path = os.path.join(arguments.output_dir, arguments.csv)
    # With several ranks each writes its rows to its own partial table first.
    table_path = csv_path if ranks == 1 else f"{csv_path}.rank{rank}"
    failed = 0
    with open(table_path, "w", newline="") as table:
        writer = csv.DictWriter(table, fieldnames=COLUMNS)
        writer.writeheader()
        for path in meshes[rank::ranks]:
            row = parameterize(path, arguments.output_dir, alone=ranks > 1)
            row["rank"] = rank
            writer.writerow(row)
            table.flush()
            failed += row.get("status") != 0
            print(f"{row['mesh']}: status {row.get('status')} {row.get('message', '')} "
                  f"({row.get('seconds', '?')} s, area ratio std {row.get('AreaRatioStd', '-')}"
                  + (f", rank {rank})" if ranks > 1 else ")"), flush=True)
    if ranks > 1:
        failed = merge_tables(csv_path, rank, ranks, failed)
    if rank == 0:
        print(f"{len(meshes) - failed} of {len(meshes)} meshes mapped; wrote {csv_path}")
    return 1 if failed else 0


def merge_tables(csv_path, rank, ranks, failed):
    """Rank 0 merges the ranks' partial tables into `csv_path`, in mesh order;
    returns the number of failed meshes on all ranks (on every rank)."""
    from vtkmodules.vtkCommonCore import vtkIntArray
    from vtkmodules.vtkParallelCore import vtkCommunicator, vtkMultiProcessController

    controller = vtkMultiProcessController.GetGlobalController()
    controller.Barrier()  # every partial table is complete
    if rank == 0:
        rows = []
        for other in range(ranks):
            part = f"{csv_path}.rank{other}"
            with open(part, newline="") as table:
                rows.extend(csv.DictReader(table))
            os.remove(part)
        rows.sort(key=lambda row: row["mesh"])
        with open(csv_path, "w", newline="") as table:
            writer = csv.DictWriter(table, fieldnames=COLUMNS)
            writer.writeheader()
            writer.writerows(rows)
    send, total = vtkIntArray(), vtkIntArray()
    send.InsertNextValue(failed)
    total.SetNumberOfValues(1)
    controller.AllReduce(send, total, vtkCommunicator.SUM_OP)
    return total.GetValue(0)


if __name__ == "__main__":
    code = main()
    # Under mpiexec a plain sys.exit(0) skips MPI_Finalize and mpiexec
    # reports a failure: leave normally on success.
    if code:
        sys.exit(code)
